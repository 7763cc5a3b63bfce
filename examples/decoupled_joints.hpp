// The examples' stand-in robot when no URDF is at hand: N decoupled joints
//   m_i q_i'' + ν_i q_i' = τ_i
// (a motor and link per joint: inertia m_i [kg m²], viscous friction ν_i [N m s/rad], no
// gravity, no coupling). An AccelerationPlantT<N>: it gives q'' and the core's integrator steps
// it like TwoLinkArm and RobotArm, so simulate() and a real-time loop drive it like any arm.
#pragma once

#include "neurocore/integrator.hpp"

template <int N>
class DecoupledJoints final : public neurocore::AccelerationPlantT<N> {
 public:
  using Vec = neurocore::Vector<N>;
  DecoupledJoints(const Vec& inertia, const Vec& damping)
      : neurocore::AccelerationPlantT<N>(inertia.size()), m_(inertia), nu_(damping) {}

  Eigen::Index joints() const noexcept override { return m_.size(); }

  void accel_into(const Vec& /*q*/, const Vec& qd, const Vec& tau, Vec& qdd) noexcept override {
    for (Eigen::Index i = 0; i < m_.size(); ++i) qdd[i] = (tau[i] - nu_[i] * qd[i]) / m_[i];
  }

 private:
  Vec m_, nu_;
};
