// examples/simulate_6dof.cpp
#include <cstdio>

#include "neurocore/neurocore.hpp"

using namespace neurocore;

// Any arm is a PlantT<N>. The easy way to write one: give its joint count and its acceleration,
// noexcept and allocation-free, and the core integrates it (AccelerationPlantT; RobotArm is an
// AccelerationPlantT<Dynamic>). Here six decoupled joints q_i'' = τ_i - 0.4 q_i'.
class SixJoints final : public AccelerationPlantT<6> {
 public:
  SixJoints() : AccelerationPlantT<6>(6) {}
  Eigen::Index joints() const noexcept override { return 6; }
  void accel_into(const Vector<6>& /*q*/, const Vector<6>& qd, const Vector<6>& tau,
                  Vector<6>& qdd) noexcept override {
    qdd = tau - 0.4 * qd;
  }
};

int main() {
  SixJoints plant;
  HybridControllerT<6> controller;  // the paper's defaults for six joints
  const SinusoidReferenceT<6> reference(Vector<6>::Constant(0.3),               // amplitude [rad]
                                        Vector<6>::LinSpaced(6, 0.5, 1.5),      // [rad/s]
                                        Vector<6>::Zero(), Vector<6>::Zero());  // phase, offset
  SimConfigT<6> config;  // 20 s at 10 kHz from rest; Dynamic: SimConfigT<Dynamic>(n)
  config.log_every = 100;
  const SimLog log = simulate(config, plant, controller, reference);  // ConfigError on misfit
  const std::int64_t i = log.samples - 1;  // row-major: q[6 i + j] is joint j of sample i
  for (int j = 0; j < 6; ++j)
    std::printf("joint %d: q - q* = %+.1e rad\n", j, log.q[6 * i + j] - log.q_ref[6 * i + j]);
}
