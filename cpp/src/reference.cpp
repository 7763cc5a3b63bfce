#include "neurocore/reference.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "check.hpp"
#include "fast_sincos.hpp"

namespace neurocore {

SinusoidReference::SinusoidReference(const Vector2& amplitude, const Vector2& frequency,
                                     const Vector2& phase, const Vector2& offset)
    : amplitude_(amplitude), frequency_(frequency), phase_(phase), offset_(offset) {
  check::finite("SinusoidReference.amplitude", amplitude);
  check::finite("SinusoidReference.frequency", frequency);
  check::finite("SinusoidReference.phase", phase);
  check::finite("SinusoidReference.offset", offset);
  // q*'' = -A w^2 sin(...) and q* = offset + A sin(...) must not overflow
  const Eigen::Array2d acc = amplitude.array().abs() * frequency.array().square();
  if (!(acc.allFinite() && (offset.cwiseAbs() + amplitude.cwiseAbs()).allFinite()))
    check::fail("SinusoidReference.amplitude", "small enough that q*, q*'' stay finite",
                check::format(amplitude) + " at frequency " + check::format(frequency));
  cos_phase_ = phase_.array().cos();
  sin_phase_ = phase_.array().sin();
  same_frequency_ = frequency_[0] == frequency_[1];
}

SinusoidReference SinusoidReference::paper() {
  // cos t = sin(t + π/2)
  return SinusoidReference(Vector2::Ones(), Vector2::Ones(), Vector2(0.0, M_PI / 2),
                           Vector2::Zero());
}

ReferenceSample SinusoidReference::sample(double t) const noexcept {
  // sin(ω t + φ) by angle addition, as exact as rounding ω t + φ first: the trigonometry is
  // most of the cost of a sample, and joints of equal frequency share it
  const detail::SinCos wt0 = detail::sin_cos(frequency_[0] * t);
  const detail::SinCos wt[2] = {wt0, same_frequency_ ? wt0 : detail::sin_cos(frequency_[1] * t)};
  ReferenceSample r;
  for (int i = 0; i < 2; ++i) {
    const double w = frequency_[i];
    const double sp = wt[i].s * cos_phase_[i] + wt[i].c * sin_phase_[i];  // sin(ω t + φ)
    const double cp = wt[i].c * cos_phase_[i] - wt[i].s * sin_phase_[i];  // cos(ω t + φ)
    r.q[i] = offset_[i] + amplitude_[i] * sp;
    r.qd[i] = amplitude_[i] * w * cp;
    r.qdd[i] = -amplitude_[i] * w * w * sp;
  }
  return r;
}

ConstantReference::ConstantReference(const Vector2& q) : q_(q) {
  check::finite("ConstantReference.q", q);
}

ReferenceSample ConstantReference::sample(double) const noexcept {
  ReferenceSample r;
  r.q = q_;
  return r;
}

SampledReference::SampledReference(std::vector<double> t, std::vector<Vector2> q)
    : t_(std::move(t)), q_(std::move(q)) {
  const std::size_t n = t_.size();
  if (n < 2) check::fail("SampledReference.t", "at least 2 samples", std::to_string(n) + " samples");
  if (q_.size() != n)
    check::fail("SampledReference.q", "one row per time (" + std::to_string(n) + ")",
                std::to_string(q_.size()) + " rows");
  for (std::size_t k = 0; k < n; ++k) {
    check::finite("SampledReference.t[" + std::to_string(k) + "]", t_[k]);
    check::finite("SampledReference.q[" + std::to_string(k) + "]", q_[k]);
    if (q_[k].cwiseAbs().maxCoeff() > 1e100)  // keeps every spline term far from overflow
      check::fail("SampledReference.q[" + std::to_string(k) + "]", "at most 1e100 in magnitude",
                  check::format(q_[k]));
    // the step and its square enter the spline: [-1e300, 1e300] or [-1e300, 0] would overflow
    const double step = k > 0 ? t_[k] - t_[k - 1] : 1.0;
    if (k > 0 && !(t_[k] > t_[k - 1] && std::isfinite(step * step)))
      check::fail("SampledReference.t", "strictly increasing with finite steps",
                  "t[" + std::to_string(k - 1) + "] = " + check::format(t_[k - 1]) + ", t[" +
                      std::to_string(k) + "] = " + check::format(t_[k]));
  }
  // Natural cubic spline: tridiagonal system for the knot second derivatives m (same matrix
  // for both joints), m_0 = m_{n-1} = 0, solved by the Thomas algorithm.
  m_.assign(n, Vector2::Zero());
  std::vector<double> c(n, 0.0);
  std::vector<Vector2> d(n, Vector2::Zero());
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t_[i] - t_[i - 1], h1 = t_[i + 1] - t_[i];
    const Vector2 rhs = 6.0 * ((q_[i + 1] - q_[i]) / h1 - (q_[i] - q_[i - 1]) / h0);
    const double diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
    c[i] = h1 / diag;
    d[i] = (rhs - h0 * d[i - 1]) / diag;
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    m_[i] = d[i] - c[i] * m_[i + 1];
    if (i == 1) break;
  }
  // extreme values over tiny steps can overflow the curvature; sample() must stay finite
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double h = t_[k + 1] - t_[k];
    const Vector2 slope = (q_[k + 1] - q_[k]) / h;
    if (!(m_[k].allFinite() && slope.allFinite() && (m_[k] * h).allFinite() &&
          (m_[k] * h * h).allFinite()))
      check::fail("SampledReference.q", "smooth enough for a cubic spline without overflow",
                  "samples " + std::to_string(k) + " and " + std::to_string(k + 1));
  }
}

ReferenceSample SampledReference::sample(double t) const noexcept {
  ReferenceSample r;
  if (!(t >= t_.front())) {  // also catches NaN: hold the first value
    r.q = q_.front();
    return r;
  }
  if (t > t_.back()) {
    r.q = q_.back();
    return r;
  }
  // the end points belong to the spline (t_0 is usually the first tick): t = t_N-1 uses the
  // last interval
  const std::size_t i = std::min(
      static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1,
      t_.size() - 2);
  const double h = t_[i + 1] - t_[i];
  const double a = (t_[i + 1] - t) / h, b = (t - t_[i]) / h;
  const Vector2 curvature = (a * a * a - a) * m_[i] + (b * b * b - b) * m_[i + 1];
  r.q = a * q_[i] + b * q_[i + 1] + curvature * h * (h / 6);
  r.qd = (q_[i + 1] - q_[i]) / h - (3 * a * a - 1) / 6 * h * m_[i] +
         (3 * b * b - 1) / 6 * h * m_[i + 1];
  r.qdd = a * m_[i] + b * m_[i + 1];
  return r;
}

}  // namespace neurocore
