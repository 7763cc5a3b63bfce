// examples/simulate_6dof.cpp
#include <cstdio>

#include "neurocore/neurocore.hpp"

using namespace neurocore;

// Any arm is a PlantT<N>: its joint count and a noexcept, allocation-free step. Here six
// decoupled joints q_i'' = τ_i - 0.4 q_i' (semi-implicit Euler); RobotArm is a PlantT<Dynamic>.
class SixJoints final : public PlantT<6> {
 public:
  Eigen::Index joints() const noexcept override { return 6; }
  Status step(ArmStateT<6>& x, const Vector<6>& tau, double dt, Integrator) noexcept override {
    const Vector<6> qd = x.qd + dt * (tau - 0.4 * x.qd), q = x.q + dt * qd;
    if (!(dt > 0 && q.allFinite() && qd.allFinite())) return Status::plant_fault;  // x kept
    x.q = q;
    x.qd = qd;
    return Status::ok;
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
