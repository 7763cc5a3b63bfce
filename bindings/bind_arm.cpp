#include "either.hpp"
#include "fields.hpp"
#include "joints.hpp"
#include "neurocore/two_link_arm.hpp"

namespace neurocore::bind {

void bind_arm(py::module_& m) {
  py::enum_<FrictionModel>(m, "FrictionModel", "Coulomb friction model of F(q').")
      .value("sign", FrictionModel::sign, "κ sign(q'), the paper's exact model")
      .value("smooth", FrictionModel::smooth, "κ tanh(q'/ε), for variable-step integrators");
  py::enum_<Integrator>(m, "Integrator", "Fixed-step integrator, torque held over the step.")
      .value("rk4", Integrator::rk4)
      .value("semi_implicit_euler", Integrator::semi_implicit_euler);

  value_type<ArmParams>(
      m, "ArmParams",
      "Two-link arm parameters (theory §2), paper defaults. Masses [kg], lengths and radii "
      "[m], g [m/s^2], nu (2,) viscous [N m s/rad], kappa (2,) Coulomb [N m].");

  // One state type for every plant of any joint count: ArmStateT<Dynamic>, which the two-link
  // arm's step copies into its fixed-size ArmState (the same arithmetic, the same bits).
  using State = ArmStateT<Dynamic>;
  value_type<State>(m, "ArmState",
                    "Arm state x = (q, q') of any plant: q (n,) [rad or m], qd (n,) [rad/s or "
                    "m/s]; ArmState(q=q, qd=qd) takes n from q.");
}

namespace {
// A const member function of TwoLinkArm as a method of the bound TwoLinkPlant.
template <class R, class... A>
auto on_arm(R (TwoLinkArm::*f)(A...) const noexcept) {
  return [f](const TwoLinkPlant& p, A... a) -> R { return (p.arm().*f)(a...); };
}
}  // namespace

// After bind_simulator, which binds its base neurocore.Plant.
void bind_two_link_arm(py::module_& m) {
  py::class_<TwoLinkPlant, PlantT<Dynamic>>(
      m, "TwoLinkArm",
      "Planar two-link arm M(q) q'' + V(q, q') q' + G(q) + F(q') = tau: a neurocore.Plant of "
      "two joints, which simulate() steps directly (the fixed-size loop).")
      .def(py::init<const ArmParams&>(), py::arg_v("params", ArmParams{}, "ArmParams()"))
      .def_property_readonly(
          "params",
          [](const TwoLinkPlant& a) {
            return FieldValue<ArmParams>{read_only_copy(
                a.arm().params(),
                "build a new TwoLinkArm from a changed copy: p = copy.copy(arm.params); "
                "p.m1 = ...; TwoLinkArm(p)")};
          },
          "A read-only copy of the parameters the arm was built with (a write raises "
          "AttributeError: build a new arm from copy.copy(arm.params)).")
      .def("mass_matrix", on_arm(&TwoLinkArm::mass_matrix), py::arg("q"), "M(q), (2, 2).")
      .def("coriolis_matrix", on_arm(&TwoLinkArm::coriolis_matrix), py::arg("q"), py::arg("qd"),
           "V(q, q'), (2, 2), the paper's centripetal-Coriolis matrix.")
      .def("gravity", on_arm(&TwoLinkArm::gravity), py::arg("q"), "G(q), (2,) [N m].")
      .def("friction", on_arm(&TwoLinkArm::friction), py::arg("qd"), "F(q'), (2,) [N m].")
      .def("forward_dynamics", on_arm(&TwoLinkArm::forward_dynamics), py::arg("q"), py::arg("qd"),
           py::arg("tau"), "q'' (2,) [rad/s^2] for torque tau (2,) [N m].")
      .def("inverse_dynamics", on_arm(&TwoLinkArm::inverse_dynamics), py::arg("q"), py::arg("qd"),
           py::arg("qdd"), "tau (2,) [N m] that produces q''.")
      .def("kinetic_energy", on_arm(&TwoLinkArm::kinetic_energy), py::arg("q"), py::arg("qd"))
      .def("potential_energy", on_arm(&TwoLinkArm::potential_energy), py::arg("q"))
      .def("energy", on_arm(&TwoLinkArm::energy), py::arg("q"), py::arg("qd"),
           "Kinetic plus potential energy [J].")
      .def(
          "step",
          [](const TwoLinkPlant& p, ArmStateT<Dynamic>& state, const Vector2& tau, double dt,
             Integrator method) {
            // a state of another size is a caller's mistake, refused naming it; the C++
            // per-tick step of a Dynamic plant keeps reporting it as Status.plant_fault
            expect_size(state.q, 2, "TwoLinkArm.step.state.q");  // ArmState keeps qd q's size
            ArmState x{state.q, state.qd};
            const Status status = p.arm().step(x, tau, dt, method);
            state.q = x.q, state.qd = x.qd;  // unchanged on a fault: the arm kept x
            return status;
          },
          py::arg("state"), py::arg("tau"), py::arg("dt"),
          py::arg_v("method", Integrator::rk4, "Integrator.rk4"),
          "Advances state (ArmState of 2 joints, in place) by dt [s] with tau (2,) held; "
          "returns Status. Raises ValueError when the state has another size than 2; on a "
          "non-finite result the state is kept and Status.plant_fault returned.")
      .def("__repr__", [](const py::object& self) {
        return "TwoLinkArm(" + py::repr(self.attr("params")).cast<std::string>() + ")";
      });
}

}  // namespace neurocore::bind
