// Dynamic neural network identifier of paper eqs. (5), (6), (12), docs/theory.md section 3:
//   parallel:         x̂' = A x̂ + W σ(x̂) + u
//   series-parallel:  x̂' = A x̂ + W σ(q̄) + u
//   W' = -s K̄ Δ σᵀ,  Δ = x̂ - q̄,  s = [‖Δ‖ > sqrt(η̄ / λmin(Q0))],  q̄ = q' + Λ q (eq. 3)
// discretized by explicit Euler at the control period. The identifier owns Λ: it turns each
// measurement (q, q') into q̄ itself, and everyone else (controller, simulator log) reads q̄ here.
//
// Every type is a template on the joint count N (x̂, q̄ ∈ Rⁿ, W ∈ Rⁿˣⁿ); the names without T
// are the paper's two joints (DnnIdentifier = DnnIdentifierT<2>).
#pragma once

#include <cstdint>
#include <limits>

#include "neurocore/fields.hpp"
#include "neurocore/status.hpp"
#include "neurocore/types.hpp"

namespace neurocore {

enum class IdentifierStructure : std::uint8_t {
  parallel,         // σ(x̂): the paper's choice, unbiased under measurement noise
  series_parallel,  // σ(q̄): Remark 2
};

enum class GainSource : std::uint8_t {
  direct,  // K̄ given as is (Remark 3; the paper uses K̄ = diag(10, 10))
  solved,  // K̄ = K P with P from the Riccati (parallel) or Lyapunov (series-parallel) equation
};

// The defaults below are the paper's, scaled to n joints. For fixed N the default constructor
// gives them; for N = Dynamic construct with the joint count, IdentifierConfigT<Dynamic>(n)
// (the default-constructed Dynamic config has 0 joints and is refused). validate() refuses a
// field whose size is not the config's joint count, naming the field and both sizes.
template <int N>
struct IdentifierConfigT : detail::JointCountCheck<N> {
  using Vec = Vector<N>;
  using Mat = Matrix<N>;

  IdentifierConfigT() : IdentifierConfigT(N == Dynamic ? 0 : N) {}
  // n joints; for fixed N, n must be N (ConfigError otherwise)
  explicit IdentifierConfigT(Eigen::Index n);

  IdentifierStructure structure = IdentifierStructure::parallel;
  Mat A;        // A in eq. (5), Hurwitz; -2 I
  Vec sigma_a;  // a_i in eq. (6); 2
  Vec sigma_b;  // b_i in eq. (6); 2
  Vec sigma_c;  // c_i in eq. (6); 0.5
  Vec Lambda;   // diagonal of Λ in eq. (3): q̄ = q' + Λ q; 1

  GainSource gain_source = GainSource::direct;
  Mat K_bar;             // K̄ = K P, Remark 3 (gain_source direct); 10 I
  Mat K;                 // K in eq. (12) (gain_source solved); I
  Mat W_bar;             // W̄ in eq. (8): R = W̄ + Λf⁻¹; 0.5 I
  Mat Lambda_f;          // Λf in A2; 2 I
  Mat D_sigma;           // Dσ in A1: Q = Q0 + Dσ; 0.5 I
  Mat Q0;                // Q0 in A3, also sets the dead zone; I
  double eta_bar = 1.0;  // η̄ in A2, modelling-error bound

  Vec xhat0;  // x̂(0); 0
  Mat W0;     // W(0); all ones

  // Robust modifications beyond the paper, off by default so the paper's law stays exact.
  double leakage = 0.0;  // σ_w of the σ-modification W' = ... - σ_w K̄ W
  double w_max = std::numeric_limits<double>::infinity();  // projection onto ‖W‖_F ≤ W_max

  // Divergence guards: an update that would take |x̂_i| or ‖W‖_F past these is rejected.
  double xhat_bound = 1e6;
  double w_bound = 1e6;

  // The fields as Python sees them, with their docs (neurocore/fields.hpp).
  static constexpr auto fields() {
    return std::make_tuple(
        field("structure", &IdentifierConfigT::structure,
              "IdentifierStructure: parallel, σ(x̂) in x̂' = A x̂ + W σ + u (the paper's), or "
              "series_parallel, σ(q̄) (Remark 2)"),
        field("A", &IdentifierConfigT::A,
              "A in eq. (5): the network's stable (Hurwitz) linear part, (n, n) [1/s]"),
        field("sigma_a", &IdentifierConfigT::sigma_a,
              "a_i of σ_i(z) = a_i / (1 + exp(-b_i z_i)) - c_i, eq. (6): the sigmoid's range, (n,) "
              "[dimensionless]"),
        field("sigma_b", &IdentifierConfigT::sigma_b,
              "b_i of eq. (6): the sigmoid's steepness, z being x̂ or q̄, (n,) [s/rad]"),
        field("sigma_c", &IdentifierConfigT::sigma_c,
              "c_i of eq. (6): the sigmoid's offset, (n,) [dimensionless]"),
        field("Lambda", &IdentifierConfigT::Lambda,
              "diagonal of Λ in eq. (3), q̄ = q' + Λ q: positive filter gains, (n,) [1/s]"),
        field("gain_source", &IdentifierConfigT::gain_source,
              "GainSource of K̄: direct, K_bar as given (Remark 3), or solved, K̄ = K P with P from "
              "the Riccati (parallel) or Lyapunov (series-parallel) equation"),
        field("K_bar", &IdentifierConfigT::K_bar,
              "K̄ = K P of the learning law W' = -s K̄ Δ σᵀ, used as given when gain_source is "
              "direct, (n, n) [1/s²]"),
        field("K", &IdentifierConfigT::K,
              "K in eq. (12): K̄ = K P when gain_source is solved, (n, n) [1/s²] (P dimensionless)"),
        field("W_bar", &IdentifierConfigT::W_bar,
              "W̄ of eq. (8), the bound on the ideal weights; R = W̄ + Λf⁻¹ in the Riccati equation, "
              "(n, n) [1/s]"),
        field("Lambda_f", &IdentifierConfigT::Lambda_f,
              "Λf of A2, the modelling error's weight; R = W̄ + Λf⁻¹, (n, n) [s]"),
        field("D_sigma", &IdentifierConfigT::D_sigma,
              "Dσ of A1, the sigmoid's Lipschitz bound; Q = Q0 + Dσ, (n, n) [1/s]"),
        field("Q0", &IdentifierConfigT::Q0,
              "Q0 of A3: Q = Q0 + Dσ, and the dead zone: W learns only while ‖Δ‖ > sqrt(η̄ / "
              "λmin(Q0)), (n, n) [1/s]"),
        field("eta_bar", &IdentifierConfigT::eta_bar,
              "η̄ of A2: the modelling-error bound; the dead zone is sqrt(η̄ / λmin(Q0)) in rad/s "
              "[rad²/s³]"),
        field("xhat0", &IdentifierConfigT::xhat0,
              "x̂(0): the network's initial state, an estimate of q̄, (n,) [rad/s]"),
        field("W0", &IdentifierConfigT::W0,
              "W(0): the initial weights, (n, n) [rad/s²] (σ is dimensionless, and u = τ enters x̂' "
              "with unit gain)"),
        field(
            "leakage", &IdentifierConfigT::leakage,
            "σ_w of the σ-modification W' = -s K̄ Δ σᵀ - σ_w K̄ W (beyond the paper; 0 is off) [s]"),
        field("w_max", &IdentifierConfigT::w_max,
              "W_max: W is projected onto ‖W‖_F <= W_max (beyond the paper; inf is off) [rad/s²]"),
        field("xhat_bound", &IdentifierConfigT::xhat_bound,
              "divergence guard: an update that takes some abs(x̂_i) beyond it is rejected "
              "(Status.identifier_fault) [rad/s]"),
        field("w_bound", &IdentifierConfigT::w_bound,
              "divergence guard: an update that takes ‖W‖_F beyond it is rejected "
              "(Status.identifier_fault) [rad/s²]"));
  }

  // N for fixed N (a compile-time bound for every per-tick loop), the constructor's n otherwise
  Eigen::Index joints() const noexcept { return N == Dynamic ? n_ : N; }
  void validate() const;  // throws ConfigError naming the field

 private:
  Eigen::Index n_;
};

// The per-tick calls (step, measure, update, neural_term*_into, sigma_into) are noexcept and
// allocation-free for every N, Dynamic included: they work in storage sized at construction.
// The value-returning helpers (qbar_of, sigma, neural_term*) allocate their result when
// N = Dynamic; the per-tick path of a Dynamic identifier uses the *_into forms. A Dynamic
// argument of the wrong size is a measurement_fault (or, for an *_into output, leaves it
// untouched), never a crash.
template <int N>
class DnnIdentifierT : detail::JointCountCheck<N> {
 public:
  using Vec = Vector<N>;
  using Mat = Matrix<N>;
  using Config = IdentifierConfigT<N>;

  explicit DnnIdentifierT(const Config& config = Config{});

  // One tick: measure(q, q') then update(u, dt, learn). This is the whole per-tick call of an
  // identifier that runs beside a controller (the paper's identification experiment).
  Status step(const Vec& q, const Vec& qd, const Vec& u, double dt, bool learn = true) noexcept;

  // The two halves of step(), for a controller that needs q̄ and W σ between them (u1 and Δ*
  // are computed from the new measurement, and the torque they give is the identifier's u).
  // measure() forms q̄ = q' + Λ q (eq. 3) and returns measurement_fault when it is not finite
  // (q̄ is then NaN when the sizes are wrong); update() advances x̂ and W by dt from the last
  // measured q̄ and the applied input u.
  // learn = false freezes W for this tick (x̂ still integrates). A non-finite q̄, u or dt
  // gives measurement_fault and leaves the state untouched; an update that leaves the bounds
  // gives identifier_fault and is rejected.
  Status measure(const Vec& q, const Vec& qd) noexcept;
  Status update(const Vec& u, double dt, bool learn = true) noexcept;
  void reset() noexcept;

  // q̄ = q' + Λ q (eq. 3) with this identifier's Λ, without measuring (for a noise-free q̄ of
  // the true state, say). measure() forms q̄ the same way.
  Vec qbar_of(const Vec& q, const Vec& qd) const noexcept;
  // σ(z) of eq. (6).
  Vec sigma(const Vec& z) const noexcept;
  void sigma_into(const Vec& z, Vec& out) const noexcept;
  // W σ with σ the structure's regressor (σ(x̂), or σ(q̄) of the last measurement for the
  // series-parallel structure): the term that u1 cancels.
  Vec neural_term() const noexcept;
  void neural_term_into(Vec& out) const noexcept;
  // W σ(x̂) whatever the structure: the neural term of u1 as the paper prints it
  // (HybridConfig.u1_regressor = xhat). The same as neural_term() for the parallel structure.
  Vec neural_term_xhat() const noexcept;
  void neural_term_xhat_into(Vec& out) const noexcept;

  Eigen::Index joints() const noexcept { return config_.joints(); }
  const Vec& qbar() const noexcept { return qbar_; }  // q̄ of the last measurement
  const Vec& xhat() const noexcept { return xhat_; }
  const Mat& W() const noexcept { return W_; }
  const Vec& error() const noexcept { return delta_; }  // Δ = x̂ - q̄ of the last update
  bool learning_active() const noexcept { return s_; }  // s of the last step
  double dead_zone_threshold() const noexcept { return threshold_; }  // sqrt(η̄ / λmin(Q0))
  const Mat& gain() const noexcept { return K_bar_; }                 // K̄ in use
  const Mat& P() const noexcept { return P_; }  // Riccati/Lyapunov solution (solved gain)
  const Config& config() const noexcept { return config_; }

 private:
  bool sized(const Vec& v) const noexcept { return v.size() == joints(); }

  Config config_;
  Mat K_bar_;
  Mat P_;
  double threshold_;
  Vec xhat_;
  Vec sigma_xhat_;  // σ(x̂), kept with x̂: the controller's W σ and update() share it
  Vec qbar_;
  Vec sigma_qbar_;  // σ(q̄) of the last measurement (series-parallel), shared the same way
  Mat W_;
  Vec delta_;
  bool s_ = false;
  // update()'s workspace, sized at construction: the candidate state, accepted only if it
  // stays within the bounds
  Vec xhat_next_;
  Mat W_next_;
  Vec scratch_;
};

// Value forms are thin wrappers over the *_into ones, so both give the same bits.
template <int N>
Vector<N> DnnIdentifierT<N>::qbar_of(const Vec& q, const Vec& qd) const noexcept {
  Vec out(joints());
  if (!(sized(q) && sized(qd))) {
    out.setConstant(std::numeric_limits<double>::quiet_NaN());
    return out;
  }
  out = qd + config_.Lambda.cwiseProduct(q);
  return out;
}

template <int N>
Vector<N> DnnIdentifierT<N>::sigma(const Vec& z) const noexcept {
  Vec out(joints());
  out.setConstant(std::numeric_limits<double>::quiet_NaN());
  sigma_into(z, out);
  return out;
}

template <int N>
Vector<N> DnnIdentifierT<N>::neural_term() const noexcept {
  Vec out(joints());
  neural_term_into(out);
  return out;
}

template <int N>
Vector<N> DnnIdentifierT<N>::neural_term_xhat() const noexcept {
  Vec out(joints());
  neural_term_xhat_into(out);
  return out;
}

// The templates of this header (NEUROCORE_DECLARE_TEMPLATES, types.hpp): the two-joint aliases,
// and the instantiations for every joint count, compiled in cpp/src/dnn_identifier.cpp.
#define NEUROCORE_IDENTIFIER_TEMPLATES(X)        \
  X(struct, IdentifierConfigT, IdentifierConfig) \
  X(class, DnnIdentifierT, DnnIdentifier)
NEUROCORE_DECLARE_TEMPLATES(NEUROCORE_IDENTIFIER_TEMPLATES)

}  // namespace neurocore
