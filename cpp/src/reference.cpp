#include "neurocore/reference.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "check.hpp"
#include "fast_sincos.hpp"

namespace neurocore {

namespace {

template <class Sample>
bool sized(const Sample& s, Eigen::Index n) noexcept {
  return s.q.size() == n && s.qd.size() == n && s.qdd.size() == n;
}

void at_least_one_joint(const char* field, Eigen::Index n) {
  if (n < 1) throw ConfigError(std::string(field) + ": expected at least 1 joint, got 0");
}

}  // namespace

template <int N>
SinusoidReferenceT<N>::SinusoidReferenceT(const Vec& amplitude, const Vec& frequency,
                                          const Vec& phase, const Vec& offset)
    : amplitude_(amplitude), frequency_(frequency), phase_(phase), offset_(offset) {
  const Eigen::Index n = amplitude.size();
  at_least_one_joint("SinusoidReference.amplitude", n);
  check::vector_size("SinusoidReference.frequency", frequency.size(), n);
  check::vector_size("SinusoidReference.phase", phase.size(), n);
  check::vector_size("SinusoidReference.offset", offset.size(), n);
  check::finite("SinusoidReference.amplitude", amplitude);
  check::finite("SinusoidReference.frequency", frequency);
  check::finite("SinusoidReference.phase", phase);
  check::finite("SinusoidReference.offset", offset);
  // q*'' = -A w^2 sin(...) and q* = offset + A sin(...) must not overflow
  const Eigen::Array<double, N, 1> acc = amplitude.array().abs() * frequency.array().square();
  if (!(acc.allFinite() && (offset.cwiseAbs() + amplitude.cwiseAbs()).allFinite()))
    check::fail("SinusoidReference.amplitude", "small enough that q*, q*'' stay finite",
                check::format(amplitude) + " at frequency " + check::format(frequency));
  cos_phase_ = phase_.array().cos();
  sin_phase_ = phase_.array().sin();
  share_.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    share_[i] = i;
    for (Eigen::Index j = 0; j < i; ++j) {
      if (frequency_[j] == frequency_[i]) {
        share_[i] = j;
        break;
      }
    }
  }
}

// cos t = sin(t + π/2)
template <>
SinusoidReferenceT<2> SinusoidReferenceT<2>::paper() {
  return SinusoidReferenceT(Vector2::Ones(), Vector2::Ones(), Vector2(0.0, M_PI / 2),
                            Vector2::Zero());
}

template <>
SinusoidReferenceT<Dynamic> SinusoidReferenceT<Dynamic>::paper() {
  return SinusoidReferenceT(VectorX::Ones(2), VectorX::Ones(2), VectorX(Vector2(0.0, M_PI / 2)),
                            VectorX::Zero(2));
}

template <int N>
void SinusoidReferenceT<N>::sample_into(double t, Sample& r) const noexcept {
  const Eigen::Index n = joints();
  if (!sized(r, n)) return;
  // sin(ω t + φ) by angle addition, as exact as rounding ω t + φ first: the trigonometry is
  // most of the cost of a sample, and joints of equal frequency share it
  const auto fill = [&](Eigen::Index i, double s, double c) {
    const double w = frequency_[i];
    const double sp = s * cos_phase_[i] + c * sin_phase_[i];  // sin(ω t + φ)
    const double cp = c * cos_phase_[i] - s * sin_phase_[i];  // cos(ω t + φ)
    r.q[i] = offset_[i] + amplitude_[i] * sp;
    r.qd[i] = amplitude_[i] * w * cp;
    r.qdd[i] = -amplitude_[i] * w * w * sp;
  };
  if constexpr (N != Dynamic) {
    detail::SinCos wt[N];
    wt[0] = detail::sin_cos(frequency_[0] * t);
    for (Eigen::Index i = 1; i < N; ++i) {
      const Eigen::Index j = share_[i];  // j <= i
      wt[i] = j == i ? detail::sin_cos(frequency_[i] * t) : wt[j];
    }
    for (Eigen::Index i = 0; i < N; ++i) fill(i, wt[i].s, wt[i].c);
  } else {
    // no local array for n unknown at compile time: sin and cos of ω_i t go into qdd_i and
    // qd_i first (a joint of an earlier joint's frequency copies them), then the sample
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Index j = share_[i];
      if (j == i) {
        const detail::SinCos wt = detail::sin_cos(frequency_[i] * t);
        r.qdd[i] = wt.s;
        r.qd[i] = wt.c;
      } else {
        r.qdd[i] = r.qdd[j];
        r.qd[i] = r.qd[j];
      }
    }
    for (Eigen::Index i = 0; i < n; ++i) fill(i, r.qdd[i], r.qd[i]);
  }
}

template <int N>
ReferenceSampleT<N> SinusoidReferenceT<N>::sample(double t) const noexcept {
  Sample r(joints());
  SinusoidReferenceT::sample_into(t, r);
  return r;
}

template <int N>
ConstantReferenceT<N>::ConstantReferenceT(const Vec& q) : q_(q) {
  at_least_one_joint("ConstantReference.q", q.size());
  check::finite("ConstantReference.q", q);
}

template <int N>
void ConstantReferenceT<N>::sample_into(double, Sample& r) const noexcept {
  if (!sized(r, joints())) return;
  r.q = q_;
  r.qd.setZero();
  r.qdd.setZero();
}

template <int N>
ReferenceSampleT<N> ConstantReferenceT<N>::sample(double t) const noexcept {
  Sample r(joints());
  ConstantReferenceT::sample_into(t, r);
  return r;
}

template <int N>
SampledReferenceT<N>::SampledReferenceT(std::vector<double> t, std::vector<Vec> q)
    : t_(std::move(t)), q_(std::move(q)) {
  const std::size_t n = t_.size();
  if (n < 2)
    check::fail("SampledReference.t", "at least 2 samples", std::to_string(n) + " samples");
  if (q_.size() != n)
    check::fail("SampledReference.q", "one row per time (" + std::to_string(n) + ")",
                std::to_string(q_.size()) + " rows");
  const Eigen::Index joints = q_.front().size();
  at_least_one_joint("SampledReference.q[0]", joints);
  for (std::size_t k = 0; k < n; ++k) {
    check::vector_size("SampledReference.q[" + std::to_string(k) + "]", q_[k].size(), joints);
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
  // for every joint), m_0 = m_{n-1} = 0, solved by the Thomas algorithm.
  m_.assign(n, Vec::Zero(joints));
  std::vector<double> c(n, 0.0);
  std::vector<Vec> d(n, Vec::Zero(joints));
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t_[i] - t_[i - 1], h1 = t_[i + 1] - t_[i];
    const Vec rhs = 6.0 * ((q_[i + 1] - q_[i]) / h1 - (q_[i] - q_[i - 1]) / h0);
    const double diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
    c[i] = h1 / diag;
    d[i] = (rhs - h0 * d[i - 1]) / diag;
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    m_[i] = d[i] - c[i] * m_[i + 1];
    if (i == 1) break;
  }
  // extreme values over tiny steps can overflow the curvature; sample_into() must stay finite
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double h = t_[k + 1] - t_[k];
    const Vec slope = (q_[k + 1] - q_[k]) / h;
    if (!(m_[k].allFinite() && slope.allFinite() && (m_[k] * h).allFinite() &&
          (m_[k] * h * h).allFinite()))
      check::fail("SampledReference.q", "smooth enough for a cubic spline without overflow",
                  "samples " + std::to_string(k) + " and " + std::to_string(k + 1));
  }
}

template <int N>
void SampledReferenceT<N>::sample_into(double t, Sample& r) const noexcept {
  const Eigen::Index n = joints();
  if (!sized(r, n)) return;
  if (!(t >= t_.front())) {  // also catches NaN: hold the first value
    r.q = q_.front();
    r.qd.setZero();
    r.qdd.setZero();
    return;
  }
  if (t > t_.back()) {
    r.q = q_.back();
    r.qd.setZero();
    r.qdd.setZero();
    return;
  }
  // the end points belong to the spline (t_0 is usually the first tick): t = t_N-1 uses the
  // last interval
  const std::size_t i =
      std::min(static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1,
               t_.size() - 2);
  const double h = t_[i + 1] - t_[i];
  const double a = (t_[i + 1] - t) / h, b = (t - t_[i]) / h;
  const double ca = a * a * a - a, cb = b * b * b - b;  // curvature weights
  const double da = (3 * a * a - 1) / 6 * h, db = (3 * b * b - 1) / 6 * h;
  const Vec &q0 = q_[i], &q1 = q_[i + 1], &m0 = m_[i], &m1 = m_[i + 1];
  for (Eigen::Index j = 0; j < n; ++j) {
    const double curvature = ca * m0[j] + cb * m1[j];
    r.q[j] = a * q0[j] + b * q1[j] + curvature * h * (h / 6);
    r.qd[j] = (q1[j] - q0[j]) / h - da * m0[j] + db * m1[j];
    r.qdd[j] = a * m0[j] + b * m1[j];
  }
}

template <int N>
ReferenceSampleT<N> SampledReferenceT<N>::sample(double t) const noexcept {
  Sample r(joints());
  SampledReferenceT::sample_into(t, r);
  return r;
}

template <int N>
PointToPointReferenceT<N>::PointToPointReferenceT(const Vec& start, const Vec& goal,
                                                  double move_time, double hold_time)
    : start_(start), goal_(goal), move_time_(move_time), hold_time_(hold_time) {
  at_least_one_joint("PointToPointReference.start", start.size());
  check::vector_size("PointToPointReference.goal", goal.size(), start.size());
  check::finite("PointToPointReference.start", start);
  check::finite("PointToPointReference.goal", goal);
  if (!(std::isfinite(move_time) && move_time > 0))
    check::fail("PointToPointReference.move_time", "finite and > 0 [s]", check::format(move_time));
  if (!(std::isfinite(hold_time) && hold_time >= 0))
    check::fail("PointToPointReference.hold_time", "finite and >= 0 [s]", check::format(hold_time));
  // the peak of q*'' is 10/√3 (goal - start) / move_time²; the period must be finite too
  const double peak =
      (goal - start).cwiseAbs().maxCoeff() * (10.0 / std::sqrt(3.0)) / (move_time * move_time);
  if (!(std::isfinite(peak) && std::isfinite(2 * (move_time + hold_time)) &&
        (start.cwiseAbs() + goal.cwiseAbs()).allFinite()))
    check::fail("PointToPointReference.move_time", "long enough that q*'' stays finite",
                check::format(move_time) + " for a move of " + check::format(Vec(goal - start)));
}

template <int N>
void PointToPointReferenceT<N>::sample_into(double t, Sample& r) const noexcept {
  if (!sized(r, joints())) return;
  const double T = move_time_, H = hold_time_, period = 2 * (T + H);
  // before the start, at ±inf and at NaN: at rest at start
  double phase = std::isfinite(t) && t > 0 ? std::fmod(t, period) : 0.0;
  const bool back = phase >= T + H;  // the second half: goal to start
  if (back) phase -= T + H;
  const Vec& from = back ? goal_ : start_;
  const Vec& to = back ? start_ : goal_;
  // s, s', s'' of the minimum-jerk profile at τ (τ = 1 through the hold)
  const double tau = std::min(phase / T, 1.0), tau2 = tau * tau;
  const double s = tau2 * tau * (10 + tau * (-15 + 6 * tau));
  const double ds = 30 * tau2 * (1 + tau * (-2 + tau)) / T;
  const double dds = 60 * tau * (1 + tau * (-3 + 2 * tau)) / (T * T);
  r.q = from + s * (to - from);
  r.qd = ds * (to - from);
  r.qdd = dds * (to - from);
}

template <int N>
ReferenceSampleT<N> PointToPointReferenceT<N>::sample(double t) const noexcept {
  Sample r(joints());
  PointToPointReferenceT::sample_into(t, r);
  return r;
}

NEUROCORE_DEFINE_TEMPLATES(NEUROCORE_REFERENCE_TEMPLATES)

}  // namespace neurocore
