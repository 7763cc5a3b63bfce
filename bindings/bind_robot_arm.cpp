// neurocore._robot: RobotArm, the URDF robots simulated by Pinocchio. Its own extension module,
// built only with Pinocchio (NEUROCORE_HAVE_PINOCCHIO): neurocore._core never links
// libpinocchio, so `import neurocore` neither needs it nor loads it, and neurocore.RobotArm
// imports this module on first use (python/neurocore/robots.py says what to install when it is
// missing). The enums, Status and ConfigError come from _core, which is imported first so
// that pybind11 knows those types here.
#include <pybind11/numpy.h>

#include "fields.hpp"
#include "in_use.hpp"
#include "joints.hpp"
#include "model_arm.hpp"
#include "neurocore/robot_arm.hpp"
#include "neurocore/robot_nominal_model.hpp"

namespace neurocore::bind {
namespace {

using Eigen::VectorXd;
using PyVector = FieldValue<VectorXd>;  // converted by argument(), which names it
using arm::path_string;

// A list of names (locked_joints): a str is refused, not read as its characters.
std::vector<std::string> to_names(const py::handle& v, const std::string& name) {
  const auto fail = [&] {
    return py::type_error(name + ": expected a list of joint names (str), got " +
                          detail::describe(v));
  };
  if (PyUnicode_Check(v.ptr()) || PyBytes_Check(v.ptr()) || !py::isinstance<py::iterable>(v))
    throw fail();
  std::vector<std::string> out;
  for (auto item : py::reinterpret_borrow<py::iterable>(v)) {
    if (!PyUnicode_Check(item.ptr())) throw fail();
    out.push_back(item.cast<std::string>());
  }
  return out;
}

std::string to_text(const py::handle& v, const std::string& name) {
  if (!PyUnicode_Check(v.ptr()))
    throw py::type_error(name + ": expected a str, got " + detail::describe(v));
  return v.cast<std::string>();
}

// dynamics=: a RobotDynamics or its name ("automatic", "pinocchio"), so that the reference
// path is one word away.
RobotDynamics to_dynamics(const py::handle& v, const std::string& name) {
  if (PyUnicode_Check(v.ptr())) {
    const std::string text = v.cast<std::string>();
    const py::dict members = detail::bound_type<RobotDynamics>().attr("__members__");
    if (!members.contains(text.c_str()))
      throw py::value_error(name +
                            ": expected 'automatic' or 'pinocchio' (or a RobotDynamics), "
                            "got " +
                            detail::describe(v));
    return members[text.c_str()].cast<RobotDynamics>();
  }
  return detail::convert<RobotDynamics>(v, name);
}

// The keyword arguments of from_urdf over a base config: friction=dict(nu=, kappa=, model=,
// epsilon=), payload=mass or dict(mass=, frame=, offset=), locked_joints=[names], dynamics=.
// Every value goes through the checked conversion of fields.hpp, so that a bad one is a
// TypeError or ValueError naming it (not pybind11's RuntimeError "Unable to cast").
RobotArmConfig merged_config(const py::object& config, const py::object& friction,
                             const py::object& payload, const py::object& locked_joints,
                             const py::object& dynamics) {
  const std::string where = "RobotArm.from_urdf: ";
  RobotArmConfig c = config.is_none() ? RobotArmConfig{}
                                      : detail::convert<RobotArmConfig>(config, where + "config");
  const auto table = [&](const py::object& d, const char* what,
                         std::initializer_list<const char*> keys) {
    if (!py::isinstance<py::dict>(d))
      throw py::type_error(where + what + ": expected a dict, got " + detail::describe(d));
    const py::dict out = py::reinterpret_borrow<py::dict>(d);
    for (auto item : out) {
      const auto key = py::str(item.first).cast<std::string>();
      bool known = false;
      for (const char* k : keys) known = known || key == k;
      if (!known) {
        std::string list;
        for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
        throw py::type_error(where + "unknown key '" + key + "' in " + what + " (expected " + list +
                             ")");
      }
    }
    return out;
  };
  if (!friction.is_none()) {
    const py::dict f = table(friction, "friction", {"nu", "kappa", "model", "epsilon"});
    const auto name = [&](const char* key) { return where + "friction['" + key + "']"; };
    if (f.contains("nu")) c.nu = detail::convert<VectorXd>(f["nu"], name("nu"));
    if (f.contains("kappa")) c.kappa = detail::convert<VectorXd>(f["kappa"], name("kappa"));
    if (f.contains("model"))
      c.friction_model = detail::convert<FrictionModel>(f["model"], name("model"));
    if (f.contains("epsilon"))
      c.friction_epsilon = detail::convert<double>(f["epsilon"], name("epsilon"));
  }
  if (!payload.is_none()) {
    if (py::isinstance<py::dict>(payload)) {
      const py::dict p = table(payload, "payload", {"mass", "frame", "offset"});
      const auto name = [&](const char* key) { return where + "payload['" + key + "']"; };
      if (p.contains("mass")) c.payload_mass = detail::convert<double>(p["mass"], name("mass"));
      if (p.contains("frame")) c.payload_frame = to_text(p["frame"], name("frame"));
      if (p.contains("offset"))
        c.payload_offset = detail::convert<Eigen::Vector3d>(p["offset"], name("offset"));
    } else {
      c.payload_mass = detail::convert<double>(payload, where + "payload");
    }
  }
  if (!locked_joints.is_none()) c.locked_joints = to_names(locked_joints, where + "locked_joints");
  if (!dynamics.is_none()) c.dynamics = to_dynamics(dynamics, where + "dynamics");
  return c;
}

const char* kFromUrdfDoc =
    "Builds the robot of a URDF file (path: str or os.PathLike). Keywords: friction = "
    "dict(nu=[...], kappa=[...], model=FrictionModel, epsilon=float), per-joint viscous "
    "[N m s/rad] and Coulomb [N m] friction (default zero); payload = a mass [kg] at the child "
    "link of the last joint, or dict(mass=, frame=link or frame name, offset=(3,) [m] in that "
    "frame); locked_joints = joint names held at 0 and removed (a gripper's fingers); dynamics "
    "= 'automatic' (default: the serial-chain articulated-body algorithm when the robot is a "
    "serial chain, else Pinocchio's) or 'pinocchio' (pinocchio.aba always, the reference), or "
    "a RobotDynamics; config = a RobotArmConfig the other keywords override. Meshes are never "
    "loaded. Raises ConfigError (a ValueError) naming the bad field.";

}  // namespace
}  // namespace neurocore::bind

PYBIND11_MODULE(_robot, m) {
  using namespace neurocore;
  using namespace neurocore::bind;
  m.doc() = "neurocore RobotArm: robots from URDF files simulated by Pinocchio (optional).";
  py::module_::import("neurocore._core");  // also registers neurocore.Plant, RobotArm's base
  m.attr("pinocchio_version") = RobotArm::pinocchio_version();

  py::enum_<RobotDynamics>(m, "RobotDynamics",
                           "The forward dynamics of RobotArm.step and forward_dynamics.")
      .value("automatic", RobotDynamics::automatic,
             "the serial-chain articulated-body algorithm when the robot is a serial chain of "
             "revolute and prismatic joints, else pinocchio.aba (default)")
      .value("pinocchio", RobotDynamics::pinocchio, "pinocchio.aba always: the reference");

  value_type<RobotArmConfig>(
      m, "RobotArmConfig",
      "RobotArm options: nu, kappa (n,) per-joint viscous [N m s/rad] and Coulomb [N m] "
      "friction (empty: zero), friction_model, friction_epsilon [rad/s], payload_mass [kg] at "
      "payload_offset (3,) [m] in payload_frame (empty: the last joint's child link), "
      "locked_joints (names), dynamics (RobotDynamics). Sizes and names are checked when the "
      "robot is built.");

  // A robot remembers the URDF it was built from (its text, and its file when there was one):
  // equality, pickling and scenario files need it, and Pinocchio's model cannot give it back.
  // The text is the arm's own (urdf_xml(): the file as read once and parsed), never the file
  // read again, which may have changed since.
  const auto with_source = [](RobotArm built, const py::object& path) {
    py::str xml(built.urdf_xml());
    return arm::with_attributes(std::move(built), {{"_urdf", xml}, {"_urdf_path", path}});
  };
  const auto from_file = [with_source](const py::object& path, const py::object& friction,
                                       const py::object& payload, const py::object& locked_joints,
                                       const py::object& dynamics, const py::object& config) {
    const std::string file = path_string(path);
    return with_source(RobotArm::from_urdf_file(
                           file, merged_config(config, friction, payload, locked_joints, dynamics)),
                       arm::absolute_path(file));
  };
  const auto from_string = [with_source](const std::string& xml, const py::object& friction,
                                         const py::object& payload, const py::object& locked_joints,
                                         const py::object& dynamics, const py::object& config) {
    return with_source(RobotArm::from_urdf_string(
                           xml, merged_config(config, friction, payload, locked_joints, dynamics)),
                       py::none());
  };
  const auto idle = [](const RobotArm& a) { arm::ensure_idle(a, "this RobotArm"); };

  py::class_<RobotArm, PlantT<Dynamic>> robot(
      m, "RobotArm", py::dynamic_attr(),
      "A fixed-base robot from a URDF, M(q) q'' + C(q, q') q' + G(q) + F(q') = tau, with "
      "Pinocchio's model and neurocore's friction F (forward dynamics: neurocore's serial-chain "
      "articulated-body algorithm on a serial chain, else pinocchio.aba; see dynamics): a "
      "neurocore.Plant, which neurocore.simulate() drives. Not for use by two threads at once "
      "(it owns one workspace); copy.copy gives another. Robots compare equal when their URDF "
      "text and config are; they pickle as both.");
  robot
      .def_static("from_urdf", from_file, py::arg("path"), py::kw_only(),
                  py::arg("friction") = py::none(), py::arg("payload") = py::none(),
                  py::arg("locked_joints") = py::none(), py::arg("dynamics") = py::none(),
                  py::arg("config") = py::none(), kFromUrdfDoc)
      .def_static("from_urdf_string", from_string, py::arg("urdf"), py::kw_only(),
                  py::arg("friction") = py::none(), py::arg("payload") = py::none(),
                  py::arg("locked_joints") = py::none(), py::arg("dynamics") = py::none(),
                  py::arg("config") = py::none(), "Like from_urdf, from the URDF's XML text.")
      .def_property_readonly(
          "urdf", [](const py::object& self) -> py::str { return self.attr("_urdf"); },
          "The URDF text the robot was built from.")
      .def_property_readonly(
          "urdf_path", [](const py::object& self) -> py::object { return self.attr("_urdf_path"); },
          "The absolute path of the URDF file it was built from (from_urdf), or None.")
      .def_property_readonly("n_joints", &RobotArm::n_joints,
                             "Unlocked 1-DoF joints, the size of q, q' and tau [count].")
      .def_property_readonly("joint_names", &RobotArm::joint_names,
                             "The unlocked joints' URDF names, in the order of q.")
      .def_property_readonly("name", &RobotArm::name, "The URDF's robot name.")
      .def_property_readonly(
          "dynamics", [](const RobotArm& a) { return std::string(a.dynamics()); },
          "The forward dynamics step and forward_dynamics run: 'serial_aba' (neurocore's "
          "articulated-body algorithm for serial chains) or 'pinocchio' (pinocchio.aba); "
          "config.dynamics chooses, dynamics_reason says why.")
      .def_property_readonly("dynamics_reason", &RobotArm::dynamics_reason,
                             "Why dynamics is what it is, in a sentence (a tree, say: which "
                             "joint does not hang from the one before it).")
      // a copy: resizing the live config's nu made friction() read past it (issue 20)
      .def_property_readonly(
          "config",
          [](const RobotArm& a) {
            return FieldValue<RobotArmConfig>{read_only_copy(
                a.config(),
                "build a new arm with the change: RobotArm.from_urdf(path, "
                "config=copy.copy(arm.config), nu=...) (or robots.load(name, nu=...))")};
          },
          "A read-only copy of the RobotArmConfig in use (nu and kappa of n_joints values; a "
          "write raises AttributeError: build a new arm from copy.copy(arm.config)).")
      .def_property_readonly(
          "position_limits",
          [](const RobotArm& a) {
            Eigen::MatrixXd l(a.n_joints(), 2);
            l.col(0) = a.position_lower_limit();
            l.col(1) = a.position_upper_limit();
            return l;
          },
          "(n, 2) array of [lower, upper] joint positions from the URDF [rad or m].")
      .def_property_readonly("velocity_limits", &RobotArm::velocity_limit,
                             "(n,) joint speed limits from the URDF [rad/s or m/s].")
      .def_property_readonly("effort_limits", &RobotArm::effort_limit,
                             "(n,) joint torque (force) limits from the URDF [N m or N].")
      .def(
          "friction",
          [](const RobotArm& a, const PyVector& qd) {
            return a.friction(argument(qd, "RobotArm.friction.qd", a.n_joints()));
          },
          py::arg("qd"), "F(q'), (n,).")
      .def(
          "forward_dynamics",
          [idle](RobotArm& a, const PyVector& q, const PyVector& qd, const PyVector& tau) {
            idle(a);
            const auto n = a.n_joints();
            return a.forward_dynamics(argument(q, "RobotArm.forward_dynamics.q", n),
                                      argument(qd, "RobotArm.forward_dynamics.qd", n),
                                      argument(tau, "RobotArm.forward_dynamics.tau", n));
          },
          py::arg("q"), py::arg("qd"), py::arg("tau"),
          "q'' (n,) for torque tau (n,), by the articulated-body algorithm.")
      .def(
          "inverse_dynamics",
          [idle](RobotArm& a, const PyVector& q, const PyVector& qd, const PyVector& qdd) {
            idle(a);
            const auto n = a.n_joints();
            return a.inverse_dynamics(argument(q, "RobotArm.inverse_dynamics.q", n),
                                      argument(qd, "RobotArm.inverse_dynamics.qd", n),
                                      argument(qdd, "RobotArm.inverse_dynamics.qdd", n));
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"),
          "tau (n,) that produces q'' (recursive Newton-Euler plus friction).")
      .def(
          "mass_matrix",
          [idle](RobotArm& a, const PyVector& q) {
            idle(a);
            return a.mass_matrix(argument(q, "RobotArm.mass_matrix.q", a.n_joints()));
          },
          py::arg("q"), "M(q), (n, n), symmetric.")
      .def(
          "gravity",
          [idle](RobotArm& a, const PyVector& q) {
            idle(a);
            return a.gravity(argument(q, "RobotArm.gravity.q", a.n_joints()));
          },
          py::arg("q"), "G(q), (n,).")
      .def(
          "coriolis_times_qd",
          [idle](RobotArm& a, const PyVector& q, const PyVector& qd) {
            idle(a);
            const auto n = a.n_joints();
            return a.coriolis_times_qd(argument(q, "RobotArm.coriolis_times_qd.q", n),
                                       argument(qd, "RobotArm.coriolis_times_qd.qd", n));
          },
          py::arg("q"), py::arg("qd"), "C(q, q') q', (n,), the Coriolis and centripetal torques.")
      .def(
          "step",
          [idle](RobotArm& a, ArmStateT<Dynamic>& state, const PyVector& tau,
                 const FieldValue<double>& dt, Integrator method) {
            idle(a);
            // sizes from Python are a caller's mistake, refused naming the argument; the C++
            // per-tick step keeps reporting them as Status.plant_fault
            const auto n = a.n_joints();
            expect_size(state.q, n, "RobotArm.step.state.q");  // ArmState keeps qd q's size
            return a.step(state, argument(tau, "RobotArm.step.tau", n),
                          argument(dt, "RobotArm.step.dt"), method);
          },
          py::arg("state"), py::arg("tau"), py::arg("dt"),
          py::arg_v("method", Integrator::rk4, "Integrator.rk4"),
          "Advances state (ArmState, in place) by dt [s] with tau (n,) held; returns Status. "
          "Raises ValueError naming the argument when tau or the state has another size than "
          "n_joints; on a non-finite result or a bad dt the state is kept and "
          "Status.plant_fault returned.");
  // equal robots: the same URDF text and config
  arm::def_copy_and_equality(robot, "this RobotArm", [](const py::object& self) -> py::object {
    return self.attr("_urdf");
  });
  robot
      .def(py::pickle(
          [](const py::object& self) -> py::tuple {
            return py::make_tuple(self.attr("_urdf"), self.attr("config"), self.attr("__dict__"));
          },
          // The robot is rebuilt from the state's URDF text; what the attributes claim about
          // it (its text, file and robot name) is checked against that text by
          // neurocore.robots._checked_attributes, which refuses a tampered claim.
          [](const py::tuple& s) {
            if (s.size() != 3)
              throw py::value_error("RobotArm pickle state: expected (urdf, config, attributes)");
            const std::string xml = to_text(s[0], "RobotArm pickle state: urdf");
            RobotArmConfig config =
                bind::detail::convert<RobotArmConfig>(s[1], "RobotArm pickle state: config");
            py::dict attributes =
                py::module_::import("neurocore.robots").attr("_checked_attributes")(s[0], s[2]);
            RobotArm arm = RobotArm::from_urdf_string(xml, config);
            return std::make_pair(std::move(arm), attributes);
          }))
      .def("__repr__", [](const RobotArm& a) {
        return "RobotArm('" + a.name() + "', n_joints=" + std::to_string(a.n_joints()) + ")";
      });

  // The baselines' nominal model of a URDF robot (theory §11); its base, NominalModel,
  // and ModelErrors are _core's.
  py::class_<RobotNominalModel, NominalModelT<Dynamic>>(
      m, "RobotNominalModel",
      "The nominal model of a URDF robot through Pinocchio: the model RobotArm builds from the "
      "same URDF and config (truth), with ModelErrors applied. theta = the 10 dynamic "
      "parameters of each body, then nu and kappa per joint: p = 12 n.")
      .def_static(
          "from_urdf",
          [](const py::object& path, const RobotArmConfig& truth, const ModelErrors& errors) {
            return RobotNominalModel::from_urdf_file(path_string(path), truth, errors);
          },
          py::arg("path"), py::arg_v("truth", RobotArmConfig{}, "RobotArmConfig()"),
          py::arg_v("errors", ModelErrors{}, "ModelErrors()"),
          "From a URDF file (str or os.PathLike) and the true robot's RobotArmConfig.")
      .def_static("from_urdf_string", &RobotNominalModel::from_urdf_string, py::arg("urdf"),
                  py::arg_v("truth", RobotArmConfig{}, "RobotArmConfig()"),
                  py::arg_v("errors", ModelErrors{}, "ModelErrors()"),
                  "Like from_urdf, from the URDF's XML text.")
      .def_static(
          "of",
          [](const py::object& robot, const ModelErrors& errors) {
            return RobotNominalModel::from_urdf_string(robot.attr("_urdf").cast<std::string>(),
                                                       robot.attr("config").cast<RobotArmConfig>(),
                                                       errors);
          },
          py::arg("robot"), py::arg_v("errors", ModelErrors{}, "ModelErrors()"),
          "The nominal model of a RobotArm (its URDF text and config) with these errors.")
      .def_property_readonly("config", &RobotNominalModel::config,
                             "The model's RobotArmConfig: the truth's with the errors applied.")
      .def(
          "mass_matrix",
          [](RobotNominalModel& model, const VectorXd& q) {
            expect_size(q, model.joints(), "q");
            return model.mass_matrix(q);
          },
          py::arg("q"), "M(q) of the model, (n, n).")
      .def(
          "coriolis_matrix",
          [](RobotNominalModel& model, const VectorXd& q, const VectorXd& qd) {
            expect_size(q, model.joints(), "q");
            expect_size(qd, model.joints(), "qd");
            return model.coriolis_matrix(q, qd);
          },
          py::arg("q"), py::arg("qd"), "C(q, q') of the model (Pinocchio's), (n, n).");

  reduce_as_protocol_2(m);  // pickle.dumps(robot, protocol=0) must not abort the process
}
