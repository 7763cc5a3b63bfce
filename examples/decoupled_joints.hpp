// The examples' stand-in robot when no URDF is at hand: N decoupled joints
//   m_i q_i'' + ν_i q_i' = τ_i
// (a motor and link per joint: inertia m_i [kg m²], viscous friction ν_i [N m s/rad], no
// gravity, no coupling), advanced by the same fixed-step schemes as TwoLinkArm and RobotArm.
// A PlantT<N>, so simulate() and a real-time loop drive it like any other arm.
#pragma once

#include "neurocore/plant.hpp"

template <int N>
class DecoupledJoints final : public neurocore::PlantT<N> {
 public:
  using Vec = neurocore::Vector<N>;
  DecoupledJoints(const Vec& inertia, const Vec& damping)
      : m_(inertia), nu_(damping), next_{inertia, inertia} {}

  Eigen::Index joints() const noexcept override { return m_.size(); }

  neurocore::Status step(neurocore::PlantStateT<N>& x, const Vec& tau, double dt,
                         neurocore::Integrator method) noexcept override {
    const Eigen::Index n = m_.size();
    if (x.q.size() != n || x.qd.size() != n || tau.size() != n || !(dt > 0 && dt < 1e300))
      return neurocore::Status::plant_fault;  // state kept, as PlantT promises
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto accel = [&](double v) { return (tau[i] - nu_[i] * v) / m_[i]; };
      const double q = x.q[i], v = x.qd[i];
      if (method == neurocore::Integrator::semi_implicit_euler) {
        next_.qd[i] = v + dt * accel(v);
        next_.q[i] = q + dt * next_.qd[i];
      } else {  // RK4 with τ held
        const double k1 = accel(v), v2 = v + 0.5 * dt * k1, k2 = accel(v2);
        const double v3 = v + 0.5 * dt * k2, k3 = accel(v3), v4 = v + dt * k3, k4 = accel(v4);
        next_.q[i] = q + dt / 6 * (v + 2 * v2 + 2 * v3 + v4);
        next_.qd[i] = v + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
    }
    if (!(next_.q.allFinite() && next_.qd.allFinite())) return neurocore::Status::plant_fault;
    x.q = next_.q;  // same sizes: a copy, no allocation
    x.qd = next_.qd;
    return neurocore::Status::ok;
  }

 private:
  Vec m_, nu_;
  neurocore::PlantStateT<N> next_;  // the candidate state, sized at construction
};
