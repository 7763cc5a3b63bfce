// The baselines of issue 19 (baseline_controllers.hpp, docs/theory.md section 11): the nominal
// model with its stated errors, and PD + gravity, computed torque and Slotine-Li, each a
// neurocore.Controller that simulate() drives like PD and the hybrid. One Python family: the
// configs are the Dynamic ones (n_joints first); a controller given a two-joint config and the
// closed-form TwoLinkNominalModel holds the fixed-size C<2> (either.hpp), given a URDF robot's
// RobotNominalModel (bound in neurocore._robot) the fixed-size C<N> for a fixed joint count
// (2, 6, 7; through FixedSizeModel, model_based.hpp), the Dynamic C<Dynamic> for any other.
#include <memory>
#include <optional>
#include <string>

#include "either.hpp"
#include "fields.hpp"
#include "in_use.hpp"
#include "joints.hpp"
#include "model_based.hpp"
#include "neurocore/baseline_controllers.hpp"
#include "neurocore/config_error.hpp"

namespace neurocore::bind {

namespace {

// The model's per-tick calls, allocating their results here (analysis, not a loop): the
// controllers call the _into forms on their own clone.
template <int N>
py::class_<NominalModelT<N>> bind_model(py::module_& m, const char* name, const char* doc) {
  using Model = NominalModelT<N>;
  using Vec = Vector<N>;
  py::class_<Model> model(m, name, doc);
  model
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
          py::arg("q"), "g(q) of the model, (n,) [N m].")
      .def(
          "inverse_dynamics",
          [](Model& model, const Vec& q, const Vec& qd, const Vec& qdd,
             const std::optional<Vec>& v) {
            const Vec& at = v ? *v : qd;
            for (const auto& [x, name] : {std::pair<const Vec*, const char*>{&q, "q"},
                                          {&qd, "qd"},
                                          {&qdd, "qdd"},
                                          {&at, "v"}})
              expect_size(*x, model.joints(), name);
            Vec tau = Vec::Zero(model.joints());
            model.inverse_dynamics_into(q, qd, qdd, at, tau);
            return tau;
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"), py::arg("v") = py::none(),
          "M(q) qdd + C(q, qd) qd + g(q) + F(v) of the model, (n,) [N m]; v = qd when not "
          "given (the model's inverse dynamics). Computed torque passes v = q*'.")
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
          "Y (n, p): Y theta = M(q) qr_dd + C(q, qd) qr_d + g(q) + F(qr_d) for every theta, C "
          "the Christoffel Coriolis matrix, the friction at the reference velocity qr_d.");
  return model;
}

}  // namespace

void bind_baselines(py::module_& m) {
  constexpr int N = Dynamic;
  using PDG = PDGravityConfigT<N>;
  using CT = ComputedTorqueConfigT<N>;
  using SL = SlotineLiConfigT<N>;
  value_type<ModelErrors>(
      m, "ModelErrors",
      "How a nominal model differs from the true plant: mass_scale (links' masses and "
      "inertias scaled; a known payload is the truth's, not scaled), payload_known (False: the "
      "tip payload is left out), friction_scale "
      "(nu and kappa scaled; 0: friction unknown).");

  const char* model_doc =
      "What a model-based controller believes about the arm (theory §11): gravity, inverse "
      "dynamics and the regressor Y with Y theta = M(q) qr'' + C(q, q') qr' + g(q) + F(q'), "
      "linear in the parameters theta. A controller keeps its own copy of the model it is given.";
  bind_model<Dynamic>(m, "NominalModel", model_doc);
  // the closed-form two-link model is a fixed-size one, so that its controllers run the
  // fixed-size two-joint path; its base has the same methods as NominalModel
  bind_model<2>(m, "TwoJointNominalModel",
                "A nominal model of two joints in fixed size (the base of TwoLinkNominalModel), "
                "with NominalModel's methods.");
  py::class_<TwoLinkNominalModel, NominalModelT<2>>(
      m, "TwoLinkNominalModel",
      "The paper's two-link arm as a nominal model, in closed form: theta = (a, b, d, e, f, "
      "nu1, nu2, kappa1, kappa2) (theory §11), p = 9.")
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

  value_type<PDG>(m, "PDGravityConfig",
                  "PD + gravity compensation (theory §11): kp, kd (n,), safety.");
  value_type<CT>(m, "ComputedTorqueConfig", "Computed torque (theory §11): kp, kd (n,), safety.");
  value_type<SL>(m, "SlotineLiConfig",
                 "Slotine-Li adaptive control (theory §11): Lambda, k (n,), the adaptation gain "
                 "Gamma (p, p), the optional box theta_min, theta_max (p,), safety. Checked "
                 "against the model's p when the controller is built (validate(parameters)).")
      .def("validate", &SL::validate, py::arg("parameters"),
           "Raises ValueError naming the first bad field, for a model of p = parameters.");

  bind_baseline<PDGravityControllerT>(
      m, "PDGravityController",
      "tau = -kp (q - q*) - kd (q' - q*') + g_hat(q): depends on the model's gravity only.");
  bind_baseline<ComputedTorqueControllerT>(
      m, "ComputedTorqueController",
      "tau = M_hat(q) (q*'' - kd e' - kp e) + C_hat q' + g_hat + F_hat: depends on all of the "
      "model.");
  using SLC = AnyBaseline<SlotineLiControllerT>;
  bind_baseline<SlotineLiControllerT>(
      m, "SlotineLiController",
      "tau = Y(q, q', qr', qr'') theta_hat - k s, theta_hat' = -Gamma Y^T s (explicit Euler "
      "after each valid tick; frozen on fault ticks): depends on the model's structure and "
      "theta_hat(0) = its parameters.")
      .def_property_readonly(
          "theta_hat",
          [](const SLC& c) {
            ensure_not_in_use(static_cast<const AnyController*>(&c), "this controller");
            return c.visit_of([](const auto& x) { return Eigen::VectorXd(x.theta_hat()); });
          },
          "theta_hat (p,), the adapted parameters (a copy).")
      .def_property_readonly(
          "s",
          [](const SLC& c) {
            ensure_not_in_use(static_cast<const AnyController*>(&c), "this controller");
            return c.visit_of([](const auto& x) { return Eigen::VectorXd(x.s()); });
          },
          "s = e' + Lambda e of the last valid tick, (n,) [rad/s] (a copy).");
}

}  // namespace neurocore::bind
