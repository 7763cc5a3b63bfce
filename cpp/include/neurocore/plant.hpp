// What a simulated arm offers a closed loop: its joint count and a fixed-step advance of its
// state under a held torque. The simulator (simulator.hpp) and a user's own loop drive any arm
// through this interface: the paper's TwoLinkArm (N = 2), RobotArm from a URDF (Dynamic), or a
// plant of the user's.
//
// Two ways to write a plant:
//  - it gives its acceleration q'' = f(q, q', τ): derive AccelerationPlantT<N>
//    (integrator.hpp) and implement joints() and accel_into(); the core's RK4 and
//    semi-implicit Euler (integrate()) step it, the same code for every plant.
//  - it integrates itself (a simulator with its own integrator, e.g. MuJoCo's mj_step, or a
//    wrapper around another plant): derive PlantT<N> and implement joints() and step()
//    directly, keeping step()'s promises below.
#pragma once

#include <cstdint>

#include "neurocore/fields.hpp"
#include "neurocore/status.hpp"
#include "neurocore/types.hpp"

namespace neurocore {

enum class Integrator : std::uint8_t {
  rk4,                  // classic 4th-order Runge-Kutta, torque held over the step (default)
  semi_implicit_euler,  // q' first, then q with the new q': symplectic, 1st order
};

// Position and velocity, the state x = (q, q') of paper eq. (2), for N joints: the one state
// type of every arm (TwoLinkArm's ArmState = ArmStateT<2>, fixed-size on the hot path; RobotArm
// and MujocoArm take ArmStateT<Dynamic>, whose vectors the caller sizes). An aggregate, so
// `ArmState x{q, qd}` builds one.
template <int N>
struct ArmStateT {
  Vector<N> q = Vector<N>::Zero(N == Dynamic ? 0 : N);   // [rad] (or [m] for a prismatic joint)
  Vector<N> qd = Vector<N>::Zero(N == Dynamic ? 0 : N);  // [rad/s] (or [m/s])

  // The fields as Python sees them, with their docs (neurocore/fields.hpp).
  static constexpr auto fields() {
    return std::make_tuple(
        field("q", &ArmStateT::q,
              "q: joint positions, (n,) [rad] (or [m] for a prismatic joint); for the two-link arm "
              "q1 from the horizontal, q2 relative to link 1; for a robot in joint_names() order"),
        field("qd", &ArmStateT::qd, "q': joint velocities, (n,) [rad/s] (or [m/s])"));
  }
};
// The two-joint alias (NEUROCORE_DECLARE_TEMPLATES, types.hpp).
#define NEUROCORE_PLANT_TEMPLATES(X) X(alias, ArmStateT, ArmState)
NEUROCORE_DECLARE_TEMPLATES(NEUROCORE_PLANT_TEMPLATES)

template <int N>
class PlantT : detail::JointCountCheck<N> {
 public:
  using State = ArmStateT<N>;
  virtual ~PlantT() = default;
  virtual Eigen::Index joints() const noexcept = 0;
  // Advances x by dt with tau held (zero-order hold); allocation-free. On a non-finite
  // result, a bad dt or wrong sizes, x is left as it was and Status::plant_fault is returned,
  // so a caller never integrates from NaN. Non-const: a plant may keep a workspace.
  virtual Status step(ArmStateT<N>& x, const Vector<N>& tau, double dt,
                      Integrator method = Integrator::rk4) noexcept = 0;
  // Configuration time, before a loop steps the plant by dt: throws ConfigError naming
  // SimConfig.dt when this plant cannot take steps of dt (a MujocoArm takes whole multiples of
  // its timestep only), so that the run is refused saying why instead of faulting at its
  // first tick. Every dt that SimConfig accepts by default.
  virtual void check_step(double /*dt*/) const {}
  // Configuration time too: throws ConfigError naming SimConfig.integrator when this plant
  // cannot step by `method` (a MujocoArm steps with the integrator it was built with), so that
  // the run is refused instead of the method being ignored. Every method by default.
  virtual void check_integrator(Integrator /*method*/) const {}

 protected:
  // a plant is used through references; copies belong to the concrete types
  PlantT() = default;
  PlantT(const PlantT&) = default;
  PlantT& operator=(const PlantT&) = default;
};

// A Dynamic plant of N joints (a RobotArm, a MujocoArm, a plant written in Python) seen as a
// PlantT<N>, so that a run of N joints takes the fixed-size loop simulate<N> with the fixed-size
// controller, reference and observer (the Python bindings do this for every fixed count of
// NEUROCORE_FOR_EACH_JOINT_COUNT). step() copies the state and torque into a workspace sized
// at construction, steps the wrapped plant and copies the state back: it allocates nothing, and
// the result is the wrapped plant's own, bit for bit. The wrapped plant must outlive this view;
// its joints() must be N (checked at construction, ConfigError).
template <int N>
class FixedSizePlant final : public PlantT<N> {
  static_assert(N != Dynamic, "FixedSizePlant<N> is the fixed-size view of a Dynamic plant");

 public:
  explicit FixedSizePlant(PlantT<Dynamic>& plant)
      : plant_(plant),
        x_{Vector<Dynamic>::Zero(detail::constructed_joints("FixedSizePlant", N, plant.joints())),
           Vector<Dynamic>::Zero(N)},
        tau_(Vector<Dynamic>::Zero(N)) {}
  Eigen::Index joints() const noexcept override { return N; }
  void check_step(double dt) const override { plant_.check_step(dt); }
  void check_integrator(Integrator method) const override { plant_.check_integrator(method); }
  Status step(ArmStateT<N>& x, const Vector<N>& tau, double dt,
              Integrator method = Integrator::rk4) noexcept override {
    x_.q = x.q, x_.qd = x.qd, tau_ = tau;  // sized N already: no allocation
    const Status status = plant_.step(x_, tau_, dt, method);
    x.q = x_.q, x.qd = x_.qd;  // unchanged on a fault: the plant kept x_
    return status;
  }
  PlantT<Dynamic>& wrapped() const noexcept { return plant_; }

 private:
  PlantT<Dynamic>& plant_;
  ArmStateT<Dynamic> x_;
  Vector<Dynamic> tau_;
};

}  // namespace neurocore
