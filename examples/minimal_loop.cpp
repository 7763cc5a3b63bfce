// The smallest real-time embedding: the paper's hybrid controller at 10 kHz, 2 s.
#include <cstdio>

#include "neurocore/neurocore.hpp"

int main() {
  using namespace neurocore;
  const TwoLinkArm arm;         // stands in for the robot
  HybridController controller;  // built (and validated) before the loop
  const SinusoidReference reference = SinusoidReference::paper();
  ArmState x{{0.0, 0.0}, {3.14, 0.6}};  // q(0), q'(0)
  const double dt = 1e-4;

  RtLoop loop(RtConfig{});  // 100 µs period, SCHED_FIFO 80 and mlockall where permitted
  const RtStats stats = loop.run(20000, [&](const RtCycle& c) {
    const ReferenceSample r = reference.sample(static_cast<double>(c.index) * dt);
    const ControlOutput u = controller.step(x.q, x.qd, r, dt);  // noexcept, allocation-free
    arm.step(x, u.tau, dt);  // on a robot: write u.tau to the drives, read q and q' back
  });
  std::printf("%s", stats.describe().c_str());
}
