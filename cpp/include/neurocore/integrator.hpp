// The fixed-step integrators of every plant, written once: classic RK4 and semi-implicit Euler
// with the torque held over the step (zero-order hold). A plant gives its acceleration
// q'' = f(q, q', τ); integrate() advances the state with it.
#pragma once

#include <cmath>

#include "neurocore/plant.hpp"

namespace neurocore {

// Where a stage evaluates the acceleration: q0 + c·dir (dir null: q0 itself, the start of the
// step). Given as base, step and direction rather than as a position, so that a plant can
// reuse work done at q0 (TwoLinkArm rotates the sines and cosines of q0 by c·dir instead of
// recomputing them).
template <int N>
struct StagePosition {
  const Vector<N>& q0;
  double c;              // the stage's step along dir: 0, dt/2 or dt
  const Vector<N>* dir;  // the velocity of the previous stage; null at q0

  // The position q0 + c·dir itself, formed in scratch (sized n) unless it is q0.
  const Vector<N>& position(Vector<N>& scratch) const noexcept {
    if (!dir) return q0;
    scratch = q0 + c * *dir;
    return scratch;
  }
};

// integrate()'s vectors, sized once (n joints), so that a step allocates nothing for Dynamic.
template <int N>
struct IntegratorWorkspaceT {
  // for fixed N the vectors stay uninitialized (integrate() writes each before reading it)
  explicit IntegratorWorkspaceT(Eigen::Index n) {
    for (Vector<N>* v : {&k1v, &k2v, &k3v, &k4v, &v2, &v3, &v4, &q_stage, &q_next, &v_next})
      v->resize(n);
  }
  Vector<N> k1v, k2v, k3v, k4v, v2, v3, v4;
  Vector<N> q_stage;  // scratch for StagePosition::position
  Vector<N> q_next, v_next;
};

// Advances x by dt with tau held, by method, calling accel(const StagePosition<N>&, const
// Vector<N>& v, Vector<N>& qdd) noexcept once (Euler) or four times (RK4). On a bad dt, sizes
// other than the workspace's or a non-finite result, x is left as it was and plant_fault is
// returned, as PlantT::step promises. The operation order is the one the paper's recorded
// trajectories were computed with (tests/cpp/test_simulator.cpp checks their fingerprints).
template <int N, class Accel>
[[gnu::always_inline]] inline Status integrate(Accel&& accel, ArmStateT<N>& x, const Vector<N>& tau,
                                               double dt, Integrator method,
                                               IntegratorWorkspaceT<N>& w) noexcept {
  if (!(std::isfinite(dt) && dt > 0)) return Status::plant_fault;  // state kept, like a NaN
  const Eigen::Index n = w.k1v.size();
  if (x.q.size() != n || x.qd.size() != n || tau.size() != n) return Status::plant_fault;
  if (method == Integrator::semi_implicit_euler) {
    accel(StagePosition<N>{x.q, 0.0, nullptr}, x.qd, w.k1v);
    w.v_next = x.qd + dt * w.k1v;
    w.q_next = x.q + dt * w.v_next;
  } else {
    // classic RK4: stage i at q0 + c_i v_(i-1), velocity v_i = q0' + c_i a_(i-1)
    const double h = 0.5 * dt;
    accel(StagePosition<N>{x.q, 0.0, nullptr}, x.qd, w.k1v);
    w.v2 = x.qd + h * w.k1v;
    accel(StagePosition<N>{x.q, h, &x.qd}, w.v2, w.k2v);
    w.v3 = x.qd + h * w.k2v;
    accel(StagePosition<N>{x.q, h, &w.v2}, w.v3, w.k3v);
    w.v4 = x.qd + dt * w.k3v;
    accel(StagePosition<N>{x.q, dt, &w.v3}, w.v4, w.k4v);
    w.q_next = x.q + (dt / 6) * (x.qd + 2 * w.v2 + 2 * w.v3 + w.v4);
    w.v_next = x.qd + (dt / 6) * (w.k1v + 2 * w.k2v + 2 * w.k3v + w.k4v);
  }
  if (!(w.q_next.allFinite() && w.v_next.allFinite())) return Status::plant_fault;
  x.q = w.q_next;  // same sizes: a copy, no allocation
  x.qd = w.v_next;
  return Status::ok;
}

// A plant given by its acceleration: implement joints() and accel_into(); step() is the core's
// integrate() over it. (TwoLinkArm, RobotArm and examples/decoupled_joints.hpp are these.)
template <int N>
class AccelerationPlantT : public PlantT<N> {
 public:
  using Vec = Vector<N>;
  // q'' = f(q, q', τ) into qdd; q, qd, tau and qdd have joints() entries (integrate() checks
  // them). noexcept and allocation-free: it runs four times per RK4 step.
  virtual void accel_into(const Vec& q, const Vec& qd, const Vec& tau, Vec& qdd) noexcept = 0;

  Status step(ArmStateT<N>& x, const Vec& tau, double dt,
              Integrator method = Integrator::rk4) noexcept override {
    return integrate<N>(
        [&](const StagePosition<N>& at, const Vec& v, Vec& qdd) noexcept {
          accel_into(at.position(w_.q_stage), v, tau, qdd);
        },
        x, tau, dt, method, w_);
  }

 protected:
  explicit AccelerationPlantT(Eigen::Index n) : w_(n) {}

 private:
  IntegratorWorkspaceT<N> w_;
};

}  // namespace neurocore
