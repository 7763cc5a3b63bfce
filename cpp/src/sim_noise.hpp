// The simulator's per-run random sources (measurement noise and the disturbance d(t) of
// SimConfigT), shared by simulate() (simulator.cpp) and the environments' closed loops
// (vector_env.cpp), so that both draw the same numbers in the same order from one seed. Not
// installed; internal to the library.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "neurocore/simulator.hpp"

namespace neurocore::detail {

// Per-tick random sources, owned by one run so that a seed reproduces it. Its vectors are
// sized at construction; the per-tick calls write into the caller's.
template <int N>
class Noise {
 public:
  using Vec = Vector<N>;
  explicit Noise(const SimConfigT<N>& c)
      : c_(c), rng_(c.seed), random_(Vec::Zero(c.joints())), draw_(Vec::Zero(c.joints())) {
    decay_ = std::exp(-2 * M_PI * c.disturbance.random_bandwidth * c.dt);
    drive_ = std::sqrt(1 - decay_ * decay_);
    // parts that are off cost nothing per tick (the sine alone would be a libm call per joint)
    has_sine_ = c.disturbance.sine_amplitude.cwiseAbs().maxCoeff() > 0;
    has_random_ = c.disturbance.random_std.maxCoeff() > 0;
  }
  // Back to the state after construction, drawing from seed (the band-limited part at zero):
  // what a new run of a config of that seed starts from. Allocates nothing.
  void reseed(std::uint64_t seed) noexcept {
    rng_.seed(seed);
    normal_.reset();
    random_.setZero();
  }
  // out = std ∘ (a standard normal draw per joint); joints of zero std draw nothing.
  void gauss_into(const Vec& std, Vec& out) noexcept {
    for (Eigen::Index i = 0; i < std.size(); ++i)
      out[i] = std[i] > 0 ? std[i] * normal_(rng_) : 0.0;
  }
  // out = x + noise of std
  void add_gauss_into(const Vec& x, const Vec& std, Vec& out) noexcept {
    gauss_into(std, draw_);
    out = x + draw_;
  }
  // out = d(t_k); advances the band-limited part (a first-order Gauss-Markov process, exact
  // discretization, stationary standard deviation random_std).
  void disturbance_into(double t, Vec& out) noexcept {
    const DisturbanceT<N>& d = c_.disturbance;
    out = d.constant;
    if (has_sine_)
      out += d.sine_amplitude.cwiseProduct((d.sine_frequency * t).array().sin().matrix());
    if (t >= d.step_time) out += d.step;
    if (has_random_) {
      gauss_into(d.random_std, draw_);
      random_ = decay_ * random_ + drive_ * draw_;
      out += random_;
    }
  }

 private:
  const SimConfigT<N>& c_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
  double decay_, drive_;
  bool has_sine_, has_random_;
  Vec random_;
  Vec draw_;  // one draw per joint, the workspace of the calls above
};

}  // namespace neurocore::detail
