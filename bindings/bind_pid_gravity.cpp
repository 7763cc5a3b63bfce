// PID + gravity compensation (pid_gravity.hpp, docs/baselines.md): a model-based controller
// bound with the helpers of model_based.hpp, as bind_baselines.cpp binds PD + gravity: one
// Python class for every joint count, the fixed-size PIDGravityControllerT<N> underneath for
// a fixed joint count (2, 6, 7; either.hpp). The worked example of docs/adding.md.
#include "model_based.hpp"
#include "neurocore/pid_gravity.hpp"

namespace neurocore::bind {

void bind_pid_gravity(py::module_& m) {
  value_type<PIDGravityConfigT<Dynamic>>(
      m, "PIDGravityConfig",
      "PID + gravity compensation (docs/baselines.md): kp, ki, kd, integral_limit (n,), safety.");
  using PIDG = AnyBaseline<PIDGravityControllerT>;
  bind_baseline<PIDGravityControllerT>(
      m, "PIDGravityController",
      "tau = -kp e - ki I - kd e' + g_hat(q), I = integral of e = q - q* dt (explicit Euler after "
      "each tick), clamped to +-integral_limit and not integrated on a torque-limited or fault "
      "tick (anti-windup); reset() sets I = 0. Depends on the model's gravity only.")
      .def_property_readonly(
          "integral",
          [](const PIDG& c) {
            ensure_not_in_use(static_cast<const AnyController*>(&c), "this controller");
            return c.visit_of([](const auto& x) { return Eigen::VectorXd(x.integral()); });
          },
          "I (n,), the integral of e = q - q* the next tick's torque uses [rad s] (a copy).");
}

}  // namespace neurocore::bind
