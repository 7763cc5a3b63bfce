// The baselines of issue 19 (baseline_controllers.hpp, docs/theory.md section 10): the nominal
// model with its stated errors, and PD + gravity, computed torque and Slotine-Li, each a
// Controller that simulate() drives like PD and the hybrid. RobotNominalModel (Pinocchio) is
// bound in neurocore._robot (bind_robot_arm.cpp).
#include <memory>
#include <type_traits>

#include "fields.hpp"
#include "in_use.hpp"
#include "joints.hpp"
#include "neurocore/baseline_controllers.hpp"

namespace neurocore::bind {

template <int N>
void bind_baselines(py::module_& m) {
  using Model = NominalModelT<N>;
  using Vec = Vector<N>;
  using PDG = PDGravityConfigT<N>;
  using CT = ComputedTorqueConfigT<N>;
  using SL = SlotineLiConfigT<N>;
  if constexpr (N == 2) {  // not sized by the joint count: once, in neurocore._core
    value_type<ModelErrors>(
        m, "ModelErrors",
        "How a nominal model differs from the true plant: mass_scale (links' masses and "
        "inertias scaled), payload_known (False: the tip payload is left out), friction_scale "
        "(nu and kappa scaled; 0: friction unknown).",
        field("mass_scale", &ModelErrors::mass_scale),
        field("payload_known", &ModelErrors::payload_known),
        field("friction_scale", &ModelErrors::friction_scale));
  }

  // The model's per-tick calls, allocating their results here (analysis, not a loop): the
  // controllers call the _into forms on their own clone.
  py::class_<Model>(
      m, "NominalModel",
      "What a model-based controller believes about the arm (theory §10): gravity, inverse "
      "dynamics and the regressor Y with Y theta = M(q) qr'' + C(q, q') qr' + g(q) + F(q'), "
      "linear in the parameters theta. A controller keeps its own copy of the model it is given.")
      .def_property_readonly(
          "n_joints", [](const Model& model) { return static_cast<std::int64_t>(model.joints()); })
      .def_property_readonly(
          "parameter_count",
          [](const Model& model) { return static_cast<std::int64_t>(model.parameter_count()); },
          "p, the size of theta [count].")
      .def_property_readonly(
          "parameters", [](const Model& model) { return Eigen::VectorXd(model.parameters()); },
          "theta (p,): the model's parameters (a copy).")
      .def(
          "gravity",
          [](Model& model, const Vec& q) {
            expect_size(q, model.joints(), "q");
            Vec g = Vec::Zero(model.joints());
            model.gravity_into(q, g);
            return g;
          },
          py::arg("q"), sized_doc<N>("g(q) of the model, (2,) [N m].").c_str())
      .def(
          "inverse_dynamics",
          [](Model& model, const Vec& q, const Vec& qd, const Vec& qdd) {
            for (const auto& [v, name] :
                 {std::pair<const Vec*, const char*>{&q, "q"}, {&qd, "qd"}, {&qdd, "qdd"}})
              expect_size(*v, model.joints(), name);
            Vec tau = Vec::Zero(model.joints());
            model.inverse_dynamics_into(q, qd, qdd, tau);
            return tau;
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"),
          sized_doc<N>("M(q) qdd + C(q, qd) qd + g(q) + F(qd) of the model, (2,) [N m].").c_str())
      .def(
          "regressor",
          [](Model& model, const Vec& q, const Vec& qd, const Vec& qr_d, const Vec& qr_dd) {
            for (const auto& [v, name] : {std::pair<const Vec*, const char*>{&q, "q"},
                                          {&qd, "qd"},
                                          {&qr_d, "qr_d"},
                                          {&qr_dd, "qr_dd"}})
              expect_size(*v, model.joints(), name);
            typename Model::Regressor Y =
                Model::Regressor::Zero(model.joints(), model.parameter_count());
            model.regressor_into(q, qd, qr_d, qr_dd, Y);
            return Eigen::MatrixXd(Y);
          },
          py::arg("q"), py::arg("qd"), py::arg("qr_d"), py::arg("qr_dd"),
          sized_doc<N>("Y (2, p): Y theta = M(q) qr_dd + C(q, qd) qr_d + g(q) + F(qd) for every "
                       "theta, C the Christoffel Coriolis matrix.")
              .c_str());

  if constexpr (N == 2) {
    py::class_<TwoLinkNominalModel, Model>(
        m, "TwoLinkNominalModel",
        "The paper's two-link arm as a nominal model, in closed form: theta = (a, b, d, e, f, "
        "nu1, nu2, kappa1, kappa2) (theory §10), p = 9.")
        .def(py::init<const ArmParams&>(), py::arg("params"),
             "The model is the arm these parameters describe.")
        .def_static("with_errors", &TwoLinkNominalModel::with_errors, py::arg("truth"),
                    py::arg_v("errors", ModelErrors{}, "ModelErrors()"),
                    "The true arm's parameters with the stated errors applied.")
        .def_static("apply", &TwoLinkNominalModel::apply, py::arg("truth"), py::arg("errors"),
                    "The ArmParams a model with these errors has.")
        .def_property_readonly(
            "params", [](const TwoLinkNominalModel& model) { return model.arm().params(); },
            "The model's ArmParams.");
  }

  value_type<PDG>(
      m, "PDGravityConfig",
      sized_doc<N>("PD + gravity compensation (theory §10): kp, kd (2,), safety.").c_str(),
      field("kp", &PDG::kp), field("kd", &PDG::kd), field("safety", &PDG::safety));
  value_type<CT>(m, "ComputedTorqueConfig",
                 sized_doc<N>("Computed torque (theory §10): kp, kd (2,), safety.").c_str(),
                 field("kp", &CT::kp), field("kd", &CT::kd), field("safety", &CT::safety));
  value_type<SL>(m, "SlotineLiConfig",
                 sized_doc<N>("Slotine-Li adaptive control (theory §10): Lambda, k (2,), the "
                              "adaptation gain Gamma (p, p), the optional box theta_min, "
                              "theta_max (p,), safety. Checked against the model's p when the "
                              "controller is built (validate(parameters)).")
                     .c_str(),
                 field("Lambda", &SL::Lambda), field("k", &SL::k),
                 any_size_field("Gamma", &SL::Gamma), any_size_field("theta_min", &SL::theta_min),
                 any_size_field("theta_max", &SL::theta_max), field("safety", &SL::safety))
      .def("validate", &SL::validate, py::arg("parameters"),
           "Raises ValueError naming the first bad field, for a model of p = parameters.");

  // The model is copied into the controller (clone()): later changes to the Python object do
  // not reach it, and `model` gives a copy of the controller's.
  // (not while a simulate() runs the controller: they read its state)
  const auto idle = [](const ControllerT<N>& c) { ensure_not_in_use(&c, "this controller"); };
  // one getter per controller type (pybind11 needs its signature)
  const auto model_copy = [idle](auto* type) {
    using C = std::remove_pointer_t<decltype(type)>;
    return [idle](const C& controller) {
      idle(controller);
      return controller.model().clone();
    };
  };
  const char* model_doc = "A copy of the controller's nominal model.";
  using PDGC = PDGravityControllerT<N>;
  using CTC = ComputedTorqueControllerT<N>;
  using SLC = SlotineLiControllerT<N>;
  py::class_<PDGC, ControllerT<N>>(
      m, "PDGravityController",
      "tau = -kp (q - q*) - kd (q' - q*') + g_hat(q): depends on the model's gravity only.")
      .def(py::init<const PDG&, const Model&>(), py::arg("config"), py::arg("model"))
      .def_property_readonly("config", &PDGC::config)
      .def_property_readonly("model", model_copy(static_cast<PDGC*>(nullptr)), model_doc);
  py::class_<CTC, ControllerT<N>>(
      m, "ComputedTorqueController",
      "tau = M_hat(q) (q*'' - kd e' - kp e) + C_hat q' + g_hat + F_hat: depends on all of the "
      "model.")
      .def(py::init<const CT&, const Model&>(), py::arg("config"), py::arg("model"))
      .def_property_readonly("config", &CTC::config)
      .def_property_readonly("model", model_copy(static_cast<CTC*>(nullptr)), model_doc);
  py::class_<SLC, ControllerT<N>>(
      m, "SlotineLiController",
      "tau = Y(q, q', qr', qr'') theta_hat - k s, theta_hat' = -Gamma Y^T s (explicit Euler "
      "after each valid tick; frozen on fault ticks): depends on the model's structure and "
      "theta_hat(0) = its parameters.")
      .def(py::init<const SL&, const Model&>(), py::arg("config"), py::arg("model"))
      .def_property_readonly("config", &SLC::config)
      .def_property_readonly("model", model_copy(static_cast<SLC*>(nullptr)), model_doc)
      .def_property_readonly(
          "theta_hat",
          [idle](const SLC& c) {
            idle(c);
            return Eigen::VectorXd(c.theta_hat());
          },
          "theta_hat (p,), the adapted parameters (a copy).")
      .def_property_readonly(
          "s",
          [idle](const SLC& c) {
            idle(c);
            return Vec(c.s());
          },
          sized_doc<N>("s = e' + Lambda e of the last valid tick, (2,) [rad/s] (a copy).").c_str());
}

template void bind_baselines<2>(py::module_&);
template void bind_baselines<Dynamic>(py::module_&);

}  // namespace neurocore::bind
