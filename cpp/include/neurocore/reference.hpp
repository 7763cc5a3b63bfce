// Reference trajectories q*(t) with q*'(t) and q*''(t) (docs/theory.md section 4), for N joints;
// the names without T are the paper's two joints (SinusoidReference = SinusoidReferenceT<2>).
#pragma once

#include <vector>

#include "neurocore/fields.hpp"
#include "neurocore/types.hpp"

namespace neurocore {

// For fixed N default-constructed to zeros; for Dynamic construct with the joint count n.
template <int N>
struct ReferenceSampleT : detail::JointCountCheck<N> {
  ReferenceSampleT() : ReferenceSampleT(N == Dynamic ? 0 : N) {}
  explicit ReferenceSampleT(Eigen::Index n)
      : q(Vector<N>::Zero(N == Dynamic ? detail::constructed_joints("ReferenceSample", N, n) : N)),
        qd(Vector<N>::Zero(q.size())),
        qdd(Vector<N>::Zero(q.size())) {}
  Vector<N> q;    // q*
  Vector<N> qd;   // q*'
  Vector<N> qdd;  // q*''

  // The fields as Python sees them, with their docs (neurocore/fields.hpp).
  static constexpr auto fields() {
    return std::make_tuple(
        field("q", &ReferenceSampleT::q, "q*: the reference angles, (n,) [rad]"),
        field("qd", &ReferenceSampleT::qd, "q*': the reference velocities, (n,) [rad/s]"),
        field("qdd", &ReferenceSampleT::qdd, "q*'': the reference accelerations, (n,) [rad/s²]"));
  }
};

// sample_into() is the per-tick call: noexcept, no allocation for any N, Dynamic included (it
// writes into a sample the caller sized once; a sample of the wrong size is left untouched).
// sample() returns a new sample: the same values, allocated when N = Dynamic.
template <int N>
class ReferenceT : detail::JointCountCheck<N> {
 public:
  using Sample = ReferenceSampleT<N>;
  virtual ~ReferenceT() = default;
  virtual void sample_into(double t, Sample& out) const noexcept = 0;
  virtual Eigen::Index joints() const noexcept = 0;
  // The library's references override this with a copy whose sample_into() inlines (the
  // two-link tick pays no call more than before); this version serves any other subclass.
  virtual Sample sample(double t) const noexcept {
    Sample r(joints());
    sample_into(t, r);
    return r;
  }
};

// q*_i = offset_i + amplitude_i sin(frequency_i t + phase_i), per joint.
template <int N>
class SinusoidReferenceT final : public ReferenceT<N> {
 public:
  using Vec = Vector<N>;
  using Sample = ReferenceSampleT<N>;
  // Dynamic: n = amplitude.size() >= 1, and the other three must have n entries
  SinusoidReferenceT(const Vec& amplitude, const Vec& frequency, const Vec& phase,
                     const Vec& offset);
  // The paper's q* = (sin t, cos t): two joints, so N = 2 (or Dynamic, sized 2) only.
  static SinusoidReferenceT paper();
  void sample_into(double t, Sample& out) const noexcept override;
  Sample sample(double t) const noexcept override;
  Eigen::Index joints() const noexcept override { return amplitude_.size(); }

  const Vec& amplitude() const noexcept { return amplitude_; }
  const Vec& frequency() const noexcept { return frequency_; }  // [rad/s]
  const Vec& phase() const noexcept { return phase_; }          // [rad]
  const Vec& offset() const noexcept { return offset_; }

 private:
  Vec amplitude_, frequency_, phase_, offset_;
  // sin and cos of the phases: sample_into() rotates sin/cos(ω t) by them, so joints of equal
  // frequency share one sincos call
  Vec cos_phase_, sin_phase_;
  // share_[i]: the first joint j <= i with the frequency of joint i (its sincos is reused)
  Eigen::Matrix<Eigen::Index, N, 1> share_;
};

// A set point: q* constant, q*' = q*'' = 0.
template <int N>
class ConstantReferenceT final : public ReferenceT<N> {
 public:
  using Vec = Vector<N>;
  using Sample = ReferenceSampleT<N>;
  explicit ConstantReferenceT(const Vec& q);  // Dynamic: n = q.size() >= 1
  void sample_into(double t, Sample& out) const noexcept override;
  Sample sample(double t) const noexcept override;
  Eigen::Index joints() const noexcept override { return q_.size(); }
  const Vec& value() const noexcept { return q_; }

 private:
  Vec q_;
};

// A trajectory given as samples (t_k, q*_k), interpolated per joint by a natural cubic spline
// (q*'' continuous and piecewise linear, q*'' = 0 at both ends). Outside [t_0, t_N-1] the
// reference holds the end value with zero velocity and acceleration. Times must be finite and
// strictly increasing, at least two samples; for Dynamic every q_k has the size of q_0.
template <int N>
class SampledReferenceT final : public ReferenceT<N> {
 public:
  using Vec = Vector<N>;
  using Sample = ReferenceSampleT<N>;
  SampledReferenceT(std::vector<double> t, std::vector<Vec> q);
  void sample_into(double t, Sample& out) const noexcept override;
  Sample sample(double t) const noexcept override;
  Eigen::Index joints() const noexcept override { return q_.front().size(); }
  const std::vector<double>& times() const noexcept { return t_; }
  const std::vector<Vec>& values() const noexcept { return q_; }

 private:
  std::vector<double> t_;
  std::vector<Vec> q_;
  std::vector<Vec> m_;  // second derivatives at the knots
};

// A point-to-point move and back, repeated: from start to goal in move_time by the minimum-jerk
// profile q* = start + (goal - start) s(τ), s(τ) = 10 τ³ - 15 τ⁴ + 6 τ⁵, τ = t / move_time (at
// rest, with zero acceleration, at both ends), a hold at goal for hold_time, the move back, a hold
// at start; the period is 2 (move_time + hold_time). Before t = 0 it holds start. Every joint
// moves over the same times, so the arm arrives everywhere at once (a joint-space move, the
// usual test beside a sinusoid).
template <int N>
class PointToPointReferenceT final : public ReferenceT<N> {
 public:
  using Vec = Vector<N>;
  using Sample = ReferenceSampleT<N>;
  // Dynamic: n = start.size() >= 1, goal of the same size; move_time > 0 [s], hold_time >= 0 [s]
  PointToPointReferenceT(const Vec& start, const Vec& goal, double move_time, double hold_time);
  void sample_into(double t, Sample& out) const noexcept override;
  Sample sample(double t) const noexcept override;
  Eigen::Index joints() const noexcept override { return start_.size(); }

  const Vec& start() const noexcept { return start_; }
  const Vec& goal() const noexcept { return goal_; }
  double move_time() const noexcept { return move_time_; }  // [s]
  double hold_time() const noexcept { return hold_time_; }  // [s]

 private:
  Vec start_, goal_;
  double move_time_, hold_time_;
};

template <>
SinusoidReferenceT<2> SinusoidReferenceT<2>::paper();
template <>
SinusoidReferenceT<Dynamic> SinusoidReferenceT<Dynamic>::paper();
template <>
SinusoidReferenceT<6> SinusoidReferenceT<6>::paper() = delete;
template <>
SinusoidReferenceT<7> SinusoidReferenceT<7>::paper() = delete;

// The templates of this header (NEUROCORE_DECLARE_TEMPLATES, types.hpp): the two-joint aliases,
// and the instantiations for every joint count, compiled in cpp/src/reference.cpp.
#define NEUROCORE_REFERENCE_TEMPLATES(X)          \
  X(alias, ReferenceSampleT, ReferenceSample)     \
  X(alias, ReferenceT, Reference)                 \
  X(class, SinusoidReferenceT, SinusoidReference) \
  X(class, ConstantReferenceT, ConstantReference) \
  X(class, SampledReferenceT, SampledReference)   \
  X(class, PointToPointReferenceT, PointToPointReference)
NEUROCORE_DECLARE_TEMPLATES(NEUROCORE_REFERENCE_TEMPLATES)

}  // namespace neurocore
