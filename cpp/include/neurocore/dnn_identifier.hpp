// Dynamic neural network identifier of paper eqs. (5), (6), (12), SPEC section 2:
//   parallel:         x̂' = A x̂ + W σ(x̂) + u
//   series-parallel:  x̂' = A x̂ + W σ(q̄) + u
//   W' = -s K̄ Δ σᵀ,  Δ = x̂ - q̄,  s = [‖Δ‖ > sqrt(η̄ / λmin(Q0))]
// discretized by explicit Euler at the control period.
#pragma once

#include <limits>

#include "neurocore/two_link_arm.hpp"

namespace neurocore {

enum class Structure : std::uint8_t {
  parallel,         // σ(x̂): the paper's choice, unbiased under measurement noise
  series_parallel,  // σ(q̄): Remark 2
};

enum class GainSource : std::uint8_t {
  direct,  // K̄ given as is (Remark 3; the paper uses K̄ = diag(10, 10))
  solved,  // K̄ = K P with P from the Riccati (parallel) or Lyapunov (series-parallel) equation
};

struct IdentifierConfig {
  Structure structure = Structure::parallel;
  Matrix2 A = Vector2(-2.0, -2.0).asDiagonal();  // A in eq. (5), Hurwitz
  Vector2 sigma_a{2.0, 2.0};                     // a_i in eq. (6)
  Vector2 sigma_b{2.0, 2.0};                     // b_i in eq. (6)
  Vector2 sigma_c{0.5, 0.5};                     // c_i in eq. (6)
  Vector2 lambda{1.0, 1.0};                      // diagonal of Λ in eq. (3): q̄ = q' + Λ q

  GainSource gain_source = GainSource::direct;
  Matrix2 K_bar = Vector2(10.0, 10.0).asDiagonal();  // K̄ = K P, Remark 3 (gain_source direct)
  Matrix2 K = Matrix2::Identity();                   // K in eq. (12) (gain_source solved)
  Matrix2 W_bar = 0.5 * Matrix2::Identity();         // W̄ in eq. (8): R = W̄ + Λf⁻¹
  Matrix2 Lambda_f = 2.0 * Matrix2::Identity();      // Λf in A2
  Matrix2 D_sigma = 0.5 * Matrix2::Identity();       // Dσ in A1: Q = Q0 + Dσ
  Matrix2 Q0 = Matrix2::Identity();                  // Q0 in A3, also sets the dead zone
  double eta_bar = 1.0;                              // η̄ in A2, modelling-error bound

  Vector2 xhat0 = Vector2::Zero();  // x̂(0)
  Matrix2 W0 = Matrix2::Ones();     // W(0)

  // Robust modifications beyond the paper, off by default so the paper's law stays exact.
  double leakage = 0.0;  // σ_w of the σ-modification W' = ... - σ_w K̄ W
  double w_max = std::numeric_limits<double>::infinity();  // projection onto ‖W‖_F ≤ W_max

  // Divergence guards: an update that would take |x̂_i| or ‖W‖_F past these is rejected.
  double xhat_bound = 1e6;
  double w_bound = 1e6;

  void validate() const;  // throws ConfigError naming the field
};

class DnnIdentifier {
 public:
  explicit DnnIdentifier(const IdentifierConfig& config = IdentifierConfig{});

  // Advances x̂ and W by dt from the measured q̄ and the applied input u. learn = false
  // freezes W for this tick (x̂ still integrates). Non-finite inputs give measurement_fault and
  // leave the state untouched; an update that leaves the bounds gives identifier_fault and
  // is rejected.
  Status step(const Vector2& qbar, const Vector2& u, double dt, bool learn = true) noexcept;
  void reset() noexcept;

  // σ(z) of eq. (6).
  Vector2 sigma(const Vector2& z) const noexcept;
  // W σ with σ the structure's regressor, evaluated at the current state (the term that
  // u1 cancels). q̄ is used only by the series-parallel structure.
  Vector2 neural_term(const Vector2& qbar) const noexcept;

  const Vector2& xhat() const noexcept { return xhat_; }
  const Matrix2& W() const noexcept { return W_; }
  const Vector2& error() const noexcept { return delta_; }  // Δ of the last step
  bool learning_active() const noexcept { return s_; }      // s of the last step
  double dead_zone_threshold() const noexcept { return threshold_; }  // sqrt(η̄ / λmin(Q0))
  const Matrix2& gain() const noexcept { return K_bar_; }            // K̄ in use
  const Matrix2& P() const noexcept { return P_; }  // Riccati/Lyapunov solution (solved gain)
  const IdentifierConfig& config() const noexcept { return config_; }

 private:
  IdentifierConfig config_;
  Matrix2 K_bar_;
  Matrix2 P_ = Matrix2::Zero();
  double threshold_;
  Vector2 xhat_;
  Vector2 sigma_xhat_;  // σ(x̂), kept with x̂: the controller's W σ and step() share it
  Matrix2 W_;
  Vector2 delta_ = Vector2::Zero();
  bool s_ = false;
};

}  // namespace neurocore
