// Reference trajectories q*(t) with q*'(t) and q*''(t) (SPEC section 3).
#pragma once

#include <vector>

#include "neurocore/types.hpp"

namespace neurocore {

struct ReferenceSample {
  Vector2 q = Vector2::Zero();    // q*
  Vector2 qd = Vector2::Zero();   // q*'
  Vector2 qdd = Vector2::Zero();  // q*''
};

class Reference {
 public:
  virtual ~Reference() = default;
  virtual ReferenceSample sample(double t) const noexcept = 0;
};

// q*_i = offset_i + amplitude_i sin(frequency_i t + phase_i).
class SinusoidReference final : public Reference {
 public:
  SinusoidReference(const Vector2& amplitude, const Vector2& frequency, const Vector2& phase,
                    const Vector2& offset);
  // The paper's q* = (sin t, cos t).
  static SinusoidReference paper();
  ReferenceSample sample(double t) const noexcept override;

  const Vector2& amplitude() const noexcept { return amplitude_; }
  const Vector2& frequency() const noexcept { return frequency_; }  // [rad/s]
  const Vector2& phase() const noexcept { return phase_; }          // [rad]
  const Vector2& offset() const noexcept { return offset_; }

 private:
  Vector2 amplitude_, frequency_, phase_, offset_;
  // sin and cos of the phases: sample() rotates sin/cos(ω t) by them, so joints of equal
  // frequency share one sincos call
  Vector2 cos_phase_, sin_phase_;
  bool same_frequency_;
};

// A set point: q* constant, q*' = q*'' = 0.
class ConstantReference final : public Reference {
 public:
  explicit ConstantReference(const Vector2& q);
  ReferenceSample sample(double t) const noexcept override;
  const Vector2& value() const noexcept { return q_; }

 private:
  Vector2 q_;
};

// A trajectory given as samples (t_k, q*_k), interpolated per joint by a natural cubic spline
// (q*'' continuous and piecewise linear, q*'' = 0 at both ends). Outside [t_0, t_N-1] the
// reference holds the end value with zero velocity and acceleration. Times must be finite and
// strictly increasing, at least two samples.
class SampledReference final : public Reference {
 public:
  SampledReference(std::vector<double> t, std::vector<Vector2> q);
  ReferenceSample sample(double t) const noexcept override;
  const std::vector<double>& times() const noexcept { return t_; }
  const std::vector<Vector2>& values() const noexcept { return q_; }

 private:
  std::vector<double> t_;
  std::vector<Vector2> q_;
  std::vector<Vector2> m_;  // second derivatives at the knots
};

}  // namespace neurocore
