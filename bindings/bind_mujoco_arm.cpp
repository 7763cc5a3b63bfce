// neurocore._mujoco: MujocoArm, MJCF/URDF robots simulated by MuJoCo. Its own extension module,
// built only with MuJoCo (NEUROCORE_HAVE_MUJOCO): neurocore._core never links libmujoco, so
// `import neurocore` neither needs it nor loads it; python/neurocore/mujoco.py imports this
// module on first use and says what to install when it is missing. The enums, Status and
// ConfigError come from _core, imported first so that pybind11 knows those types here.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "fields.hpp"
#include "in_use.hpp"
#include "joints.hpp"
#include "model_arm.hpp"
#include "neurocore/mujoco_arm.hpp"

namespace neurocore::bind {
namespace {

using Eigen::VectorXd;
using State = MujocoArm::State;

// config, then each keyword (a MujocoArmConfig field name) set on a copy of it, through the
// field's own setter, so that a bad value's error names the field.
MujocoArmConfig merged_config(const py::object& config, const py::kwargs& fields) {
  py::object c =
      py::cast(config.is_none() ? MujocoArmConfig{}
                                : detail::convert<MujocoArmConfig>(config, "MujocoArm: config"));
  for (auto item : fields) {
    const auto key = py::str(item.first).cast<std::string>();
    if (!py::hasattr(py::type::of(c), key.c_str()) || key == "validate")
      throw py::type_error("MujocoArm: unknown keyword '" + key +
                           "' (expected config or a MujocoArmConfig field: timestep, integrator, "
                           "contact, joint_limits, friction_loss, locked_joints)");
    c.attr(key.c_str()) = item.second;
  }
  return c.cast<MujocoArmConfig>();
}

const char* kFromFileDoc =
    "Builds the robot of an MJCF or URDF file (path: str or os.PathLike; MuJoCo tells them "
    "apart). config = a MujocoArmConfig; keywords set its fields (timestep=, integrator=, "
    "contact=, joint_limits=, friction_loss=, locked_joints=). The joint torque enters as "
    "qfrc_applied (the model's actuators are switched off); MuJoCo integrates at "
    "config.timestep with config.integrator (RK4 by default). Mesh geoms are dropped. Raises "
    "ConfigError (a ValueError) naming the cause.";

}  // namespace
}  // namespace neurocore::bind

PYBIND11_MODULE(_mujoco, m) {
  using namespace neurocore;
  using namespace neurocore::bind;
  m.doc() = "neurocore MujocoArm: MJCF/URDF robots simulated by MuJoCo (optional).";
  py::module_::import(
      "neurocore._core");  // also registers neurocore.Plant, MujocoArm's base, and ArmState
  m.attr("mujoco_version") = MujocoArm::mujoco_version();
  m.attr("mujoco_header_version") = MujocoArm::mujoco_header_version();

  py::enum_<MujocoIntegrator>(m, "MujocoIntegrator",
                              "MuJoCo's integrator for a MujocoArm (mjOption.integrator).")
      .value("model", MujocoIntegrator::model, "the model's <option integrator>")
      .value("euler", MujocoIntegrator::euler, "semi-implicit Euler, damping implicit")
      .value("rk4", MujocoIntegrator::rk4, "4th-order Runge-Kutta (default)")
      .value("implicit", MujocoIntegrator::implicit, "implicit in velocity")
      .value("implicitfast", MujocoIntegrator::implicitfast,
             "implicit in velocity, no RNE derivative");

  value_type<MujocoArmConfig>(
      m, "MujocoArmConfig",
      "MujocoArm options: timestep [s] (MuJoCo's; 0 keeps the model's), integrator, contact, "
      "joint_limits, friction_loss (False disables each in MuJoCo), locked_joints (names "
      "removed before compiling, their bodies welded).");

  // A robot remembers the file it was built from (None for text), for scenario files; its
  // model text is the C++ object's own (model_xml), read once by MuJoCo (mj_parseXML opens the
  // file itself, so that <include> and meshdir resolve against its folder): equality and
  // pickling use that, not the file, which may have changed or be elsewhere by then.
  const auto from_file = [](const py::object& path, const py::object& config,
                            const py::kwargs& fields) {
    const std::string file = arm::path_string(path);
    return arm::with_attributes(MujocoArm::from_file(file, merged_config(config, fields)),
                                {{"_xml_path", arm::absolute_path(file)}});
  };
  const auto from_string = [](const std::string& xml, const py::object& config,
                              const py::kwargs& fields) {
    return arm::with_attributes(MujocoArm::from_string(xml, merged_config(config, fields)),
                                {{"_xml_path", py::none()}});
  };
  const auto idle = [](const MujocoArm& a) { arm::ensure_idle(a, "this MujocoArm"); };

  py::class_<MujocoArm, PlantT<Dynamic>> mujoco_arm(
      m, "MujocoArm", py::dynamic_attr(),
      "A robot simulated by MuJoCo from an MJCF or URDF model: a neurocore.Plant, which "
      "neurocore._core.simulate() drives. The torque enters as generalized forces "
      "(qfrc_applied); the model's damping, armature, friction loss, joint limits and contact "
      "act as MuJoCo computes them. The compiled model is shared between copies (copy.copy), "
      "each has its own mjData. Robots compare equal when their model text and config are; "
      "they pickle as both.");
  mujoco_arm
      .def_static("from_file", from_file, py::arg("path"), py::kw_only(),
                  py::arg("config") = py::none(), kFromFileDoc)
      .def_static("from_string", from_string, py::arg("xml"), py::kw_only(),
                  py::arg("config") = py::none(), "Like from_file, from MJCF or URDF text.")
      .def_property_readonly("xml", &MujocoArm::model_xml,
                             "The model as self-contained MJCF, as MuJoCo parsed it (includes "
                             "expanded, a URDF converted): from_string(arm.xml, config=arm.config) "
                             "builds the same robot anywhere.")
      .def_property_readonly(
          "xml_path", [](const py::object& self) -> py::object { return self.attr("_xml_path"); },
          "The absolute path of the model file it was built from (from_file), or None.")
      .def_property_readonly("n_joints", &MujocoArm::n_joints,
                             "Hinge and slide joints, the size of q, q' and tau [count].")
      .def_property_readonly("joint_names", &MujocoArm::joint_names,
                             "The joints' names in the model, in the order of q.")
      // a copy: the robot was compiled with it, and a write could not change that
      .def_property_readonly(
          "config",
          [](const MujocoArm& a) {
            return FieldValue<MujocoArmConfig>{
                read_only_copy(a.config(),
                               "build a new arm with the change: MujocoArm.from_file(path, "
                               "config=copy.copy(arm.config), timestep=...)")};
          },
          "A read-only copy of the MujocoArmConfig the robot was built with (a write raises "
          "AttributeError: build a new arm from copy.copy(arm.config)).")
      .def_property_readonly(
          "warning_count", &MujocoArm::warning_count,
          "MuJoCo's warnings on this robot so far: the compiler's, and each "
          "instability mj_step found (a step that returned plant_fault) [count].")
      .def_property_readonly("last_warning", &MujocoArm::last_warning,
                             "The text of MuJoCo's last warning on this robot ('' if none).")
      .def("check_step", &MujocoArm::check_step, py::arg("dt"),
           "Raises ValueError naming SimConfig.dt unless dt is a whole multiple k timestep, "
           "1 <= k <= 10000 (what simulate() checks before a run).")
      .def_property_readonly("timestep", &MujocoArm::timestep,
                             "MuJoCo's opt.timestep h in use; step(dt) needs dt = k h [s].")
      .def_property_readonly(
          "integrator", &MujocoArm::integrator,
          "The Integrator this arm steps with, the SimConfig.integrator its runs take: rk4 for "
          "MuJoCo's RK4, semi_implicit_euler for its euler, implicit and implicitfast.")
      .def("check_integrator", &MujocoArm::check_integrator, py::arg("method"),
           "Raises ValueError naming SimConfig.integrator unless method is this arm's "
           "integrator (what simulate() checks before a run).")
      .def_property_readonly(
          "position_limits",
          [](const MujocoArm& a) {
            Eigen::MatrixXd l(a.n_joints(), 2);
            l.col(0) = a.position_lower_limit();
            l.col(1) = a.position_upper_limit();
            return l;
          },
          "(n, 2) array of [lower, upper] joint ranges, ±inf where unlimited [rad or m].")
      .def_property_readonly("damping", &MujocoArm::damping,
                             "(n,) the model's joint damping b [N m s/rad].")
      .def_property_readonly("effort_limits", &MujocoArm::effort_limit,
                             "(n,) the joints' force limits from the model (a URDF's <limit "
                             "effort>, an MJCF joint's actuatorfrcrange), inf where none "
                             "[N m or N]; Scenario.paper makes them the torque limits.")
      .def_property_readonly("armature", &MujocoArm::armature,
                             "(n,) the model's joint armature [kg m²].")
      .def_property_readonly("home", &MujocoArm::home,
                             "(n,) the model's reference configuration qpos0 [rad or m].")
      .def(
          "forward_dynamics",
          [idle](MujocoArm& a, const VectorXd& q, const VectorXd& qd, const VectorXd& tau) {
            idle(a);
            return a.forward_dynamics(q, qd, tau);
          },
          py::arg("q"), py::arg("qd"), py::arg("tau"),
          "q'' (n,) for torque tau (n,) from mj_forward, constraints (contact, limits) included.")
      .def(
          "mass_matrix",
          [idle](MujocoArm& a, const VectorXd& q) {
            idle(a);
            return a.mass_matrix(q);
          },
          py::arg("q"), "M(q), (n, n), armature included (mj_fullM).")
      .def(
          "bias",
          [idle](MujocoArm& a, const VectorXd& q, const VectorXd& qd) {
            idle(a);
            return a.bias(q, qd);
          },
          py::arg("q"), py::arg("qd"), "C(q, q') q' + G(q), (n,) (mjData.qfrc_bias).")
      .def(
          "step",
          [idle](MujocoArm& a, State& state, const VectorXd& tau, double dt,
                 std::optional<Integrator> method) {
            idle(a);
            // sizes from Python are a caller's mistake, refused naming the argument; the C++
            // per-tick step keeps reporting them as Status.plant_fault; so is a method other
            // than the arm's (ValueError from check_integrator)
            const auto n = a.n_joints();
            expect_size(state.q, n, "MujocoArm.step.state.q");  // ArmState keeps qd q's size
            expect_size(tau, n, "MujocoArm.step.tau");
            if (method) a.check_integrator(*method);
            return a.step(state, tau, dt, a.integrator());
          },
          py::arg("state"), py::arg("tau"), py::arg("dt"), py::arg("method") = py::none(),
          "Advances state (ArmState, in place) by dt [s], a whole multiple of timestep, "
          "with tau (n,) held, by MuJoCo's integrator; returns Status. method: None or the "
          "arm's integrator (another raises ValueError: MuJoCo's integrator is fixed when the "
          "arm is built). On a non-finite input or result, a MuJoCo instability warning or a "
          "bad dt the state is kept and Status.plant_fault returned; a state or tau of another "
          "size than n_joints raises ValueError naming it.");
  // equal robots: the same model text (model_xml) and config
  arm::def_copy_and_equality(mujoco_arm, "this MujocoArm", [](const py::object& self) {
    return py::object(py::bytes(self.cast<const MujocoArm&>().model_xml()));  // byte for byte
  });
  mujoco_arm
      // the state: the self-contained MJCF, the config and the Python attributes; what
      // unpickles is checked as any argument is (a bad state raises naming its part)
      .def(py::pickle(
          [](const py::object& self) -> py::tuple {
            const MujocoArm& a = self.cast<const MujocoArm&>();
            return py::make_tuple(a.model_xml(), a.config(), self.attr("__dict__"));
          },
          [](const py::tuple& s) {
            if (s.size() != 3)
              throw py::value_error("MujocoArm.__setstate__: expected (xml, config, dict), got " +
                                    bind::detail::describe(s));
            if (!py::isinstance<py::str>(s[0]))
              throw py::type_error("MujocoArm.__setstate__: xml: expected str, got " +
                                   bind::detail::describe(s[0]));
            if (!py::isinstance<py::dict>(s[2]))
              throw py::type_error("MujocoArm.__setstate__: dict: expected a dict, got " +
                                   bind::detail::describe(s[2]));
            const auto config =
                bind::detail::convert<MujocoArmConfig>(s[1], "MujocoArm.__setstate__: config");
            MujocoArm arm = MujocoArm::from_string(s[0].cast<std::string>(), config);
            return std::make_pair(std::move(arm), s[2].cast<py::dict>());
          }))
      .def("__repr__", [](const MujocoArm& a) {
        return "MujocoArm(n_joints=" + std::to_string(a.n_joints()) + ")";
      });

  // pickle.dumps(config, protocol=0) must not abort the process
  bind::reduce_as_protocol_2(m);
}
