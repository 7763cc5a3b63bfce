// The baselines of issue 19 (baseline_controllers.hpp, docs/theory.md section 11): the nominal
// model with its stated errors, and PD + gravity, computed torque and Slotine-Li, each a
// neurocore.Controller that simulate() drives like PD and the hybrid. One Python family: the
// configs are the Dynamic ones (n_joints first); a controller given a two-joint config and the
// closed-form TwoLinkNominalModel holds the fixed-size C<2> (either.hpp), given any other model
// (a URDF robot's RobotNominalModel, bound in neurocore._robot) the Dynamic C<Dynamic>.
#include <memory>
#include <optional>
#include <string>

#include "either.hpp"
#include "fields.hpp"
#include "in_use.hpp"
#include "joints.hpp"
#include "neurocore/baseline_controllers.hpp"
#include "neurocore/config_error.hpp"

namespace neurocore::bind {

namespace {

// A baseline controller of either instantiation, built from a Dynamic config and a nominal
// model of the matching one.
template <template <int> class C>
class AnyBaseline final : public AnyController {
 public:
  using Config = typename C<Dynamic>::Config;
  AnyBaseline(const Config& config, const NominalModelT<2>& model) {
    if (config.joints() != 2)  // a fixed two-joint model: the config must be for two joints
      throw ConfigError("model: a two-joint model, but the config has n_joints = " +
                        std::to_string(config.joints()));
    typename C<2>::Config fixed;
    copy_fields(fixed, config);
    own_two_ = std::make_unique<C<2>>(fixed, model);
    two_ = own_two_.get();
  }
  // A Dynamic model of two joints (a two-link URDF robot's) gives the fixed-size controller
  // too, through TwoJointModel: simulate() runs every two-joint controller in the fixed-size
  // loop, which takes the controller's C<2> (it had none here once, and the run crashed).
  AnyBaseline(const Config& config, const NominalModelT<Dynamic>& model) {
    if (config.joints() == 2 && model.joints() == 2) {
      typename C<2>::Config fixed;
      copy_fields(fixed, config);
      own_two_ = std::make_unique<C<2>>(fixed, TwoJointModel(model));
      two_ = own_two_.get();
      return;
    }
    own_any_ = std::make_unique<C<Dynamic>>(config, model);
    any_ = own_any_.get();
  }
  // the config the controller runs with (either.hpp)
  Config config() const {
    return own_two_ ? dynamic_config<Config>(own_two_->config()) : own_any_->config();
  }
  C<2>* two_of() const noexcept { return own_two_.get(); }
  C<Dynamic>* any_of() const noexcept { return own_any_.get(); }
  // a copy of the controller's model, of its derived type (pybind11 downcasts the clone)
  py::object model() const {
    ensure_not_in_use(static_cast<const AnyController*>(this), "this controller");
    if (own_any_) return py::cast(own_any_->model().clone());
    if (const auto* wrapped = dynamic_cast<const TwoJointModel*>(&own_two_->model()))
      return py::cast(wrapped->wrapped().clone());  // the model as given, of its own type
    return py::cast(own_two_->model().clone());
  }

 private:
  std::unique_ptr<C<2>> own_two_;
  std::unique_ptr<C<Dynamic>> own_any_;
};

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

// The controller class: built from (config, model) for either kind of model.
template <template <int> class C>
py::class_<AnyBaseline<C>, AnyController> bind_baseline(py::module_& m, const char* name,
                                                        const char* doc) {
  using Any = AnyBaseline<C>;
  using Config = typename Any::Config;
  py::class_<Any, AnyController> controller(m, name, doc);
  controller
      .def(py::init<const Config&, const NominalModelT<2>&>(), py::arg("config"), py::arg("model"))
      .def(py::init<const Config&, const NominalModelT<Dynamic>&>(), py::arg("config"),
           py::arg("model"))
      // a copy: a write to a built controller's config would skip its validation (issue 20)
      .def_property_readonly(
          "config",
          [name = std::string(name)](const Any& c) {
            return FieldValue<Config>{read_only_copy(
                c.config(), "build a new " + name +
                                " from a changed copy: c = copy.copy(controller.config); ...; " +
                                name + "(c, model)")};
          },
          "A read-only copy of the configuration the controller was built with (a write raises "
          "AttributeError: build a new controller from copy.copy(controller.config)).")
      // the model is copied into the controller (clone()): later changes to the Python object
      // do not reach it
      .def_property_readonly("model", &Any::model, "A copy of the controller's nominal model.");
  return controller;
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
            return c.two_of() ? Eigen::VectorXd(c.two_of()->theta_hat())
                              : Eigen::VectorXd(c.any_of()->theta_hat());
          },
          "theta_hat (p,), the adapted parameters (a copy).")
      .def_property_readonly(
          "s",
          [](const SLC& c) {
            ensure_not_in_use(static_cast<const AnyController*>(&c), "this controller");
            return c.two_of() ? Eigen::VectorXd(c.two_of()->s()) : Eigen::VectorXd(c.any_of()->s());
          },
          "s = e' + Lambda e of the last valid tick, (n,) [rad/s] (a copy).");
}

}  // namespace neurocore::bind
