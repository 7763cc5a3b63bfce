// Plants for the simulator tests: small PlantT<N> implementations whose dynamics a test can
// restate, and a wrapper that counts the allocations of the ticks between its first and last
// step (the counting allocators of alloc_counter.hpp; one file of the binary defines them).
#pragma once

#include <cstdint>

#include "alloc_counter.hpp"
#include "decoupled_joints.hpp"  // examples/
#include "neurocore/plant.hpp"
#include "neurocore/two_link_arm.hpp"

namespace nc_test {

// The paper's arm seen as a Dynamic plant of two joints: the copy Vector2 <-> VectorXd at the
// boundary, nothing else.
class DynamicTwoLinkArm final : public neurocore::PlantT<neurocore::Dynamic> {
 public:
  explicit DynamicTwoLinkArm(const neurocore::ArmParams& p = neurocore::ArmParams{}) : arm_(p) {}
  Eigen::Index joints() const noexcept override { return 2; }
  neurocore::Status step(neurocore::ArmStateT<neurocore::Dynamic>& x, const neurocore::VectorX& tau,
                         double dt, neurocore::Integrator method) noexcept override {
    using neurocore::Vector2;
    if (x.q.size() != 2 || x.qd.size() != 2 || tau.size() != 2)
      return neurocore::Status::plant_fault;
    neurocore::ArmState y{Vector2(x.q[0], x.q[1]), Vector2(x.qd[0], x.qd[1])};
    const neurocore::Status s = arm_.step(y, Vector2(tau[0], tau[1]), dt, method);
    for (int i = 0; i < 2; ++i) {
      x.q[i] = y.q[i];
      x.qd[i] = y.qd[i];
    }
    return s;
  }

 private:
  neurocore::TwoLinkArm arm_;
};

// n decoupled joints m_i q_i'' + ν_i q_i' = τ_i: the examples' plant (examples/
// decoupled_joints.hpp), so the tests cover the one implementation the examples and bench run.
using ::DecoupledJoints;

// Steps another plant and counts the allocations made from the end of its first step to the
// end of step number `last`: every tick of a simulate() run but the first, whole (reference,
// controller, observer, noise, logging, plant), without the set-up before the loop and the log
// trimming after it.
template <int N>
class CountingPlant final : public neurocore::PlantT<N> {
 public:
  CountingPlant(neurocore::PlantT<N>& inner, std::int64_t last) : inner_(inner), last_(last) {}
  Eigen::Index joints() const noexcept override { return inner_.joints(); }
  neurocore::Status step(neurocore::ArmStateT<N>& x, const neurocore::Vector<N>& tau, double dt,
                         neurocore::Integrator method) noexcept override {
    const neurocore::Status s = inner_.step(x, tau, dt, method);
    ++calls_;
    if (calls_ == 1) start_counting();
    if (calls_ == last_) counts_ = stop_counting();
    return s;
  }
  std::int64_t calls() const { return calls_; }
  const AllocCounts& counts() const { return counts_; }

 private:
  neurocore::PlantT<N>& inner_;
  std::int64_t last_;
  std::int64_t calls_ = 0;
  AllocCounts counts_;
};

}  // namespace nc_test
