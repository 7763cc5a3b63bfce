// Dynamic neural network identifier of paper eqs. (5), (6), (12), SPEC section 2:
//   parallel:         x̂' = A x̂ + W σ(x̂) + u
//   series-parallel:  x̂' = A x̂ + W σ(q̄) + u
//   W' = -s K̄ Δ σᵀ,  Δ = x̂ - q̄,  s = [‖Δ‖ > sqrt(η̄ / λmin(Q0))],  q̄ = q' + Λ q (eq. 3)
// discretized by explicit Euler at the control period. The identifier owns Λ: it turns each
// measurement (q, q') into q̄ itself, and everyone else (controller, simulator log) reads q̄ here.
#pragma once

#include <cstdint>
#include <limits>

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

struct IdentifierConfig {
  IdentifierStructure structure = IdentifierStructure::parallel;
  Matrix2 A = Vector2(-2.0, -2.0).asDiagonal();  // A in eq. (5), Hurwitz
  Vector2 sigma_a{2.0, 2.0};                     // a_i in eq. (6)
  Vector2 sigma_b{2.0, 2.0};                     // b_i in eq. (6)
  Vector2 sigma_c{0.5, 0.5};                     // c_i in eq. (6)
  Vector2 Lambda{1.0, 1.0};                      // diagonal of Λ in eq. (3): q̄ = q' + Λ q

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

  // One tick: measure(q, q') then update(u, dt, learn). This is the whole per-tick call of an
  // identifier that runs beside a controller (the paper's identification experiment).
  Status step(const Vector2& q, const Vector2& qd, const Vector2& u, double dt,
              bool learn = true) noexcept;

  // The two halves of step(), for a controller that needs q̄ and W σ between them (u1 and Δ*
  // are computed from the new measurement, and the torque they give is the identifier's u).
  // measure() forms q̄ = q' + Λ q (eq. 3) and returns measurement_fault when it is not finite;
  // update() advances x̂ and W by dt from the last measured q̄ and the applied input u.
  // learn = false freezes W for this tick (x̂ still integrates). A non-finite q̄, u or dt
  // gives measurement_fault and leaves the state untouched; an update that leaves the bounds
  // gives identifier_fault and is rejected.
  Status measure(const Vector2& q, const Vector2& qd) noexcept;
  Status update(const Vector2& u, double dt, bool learn = true) noexcept;
  void reset() noexcept;

  // q̄ = q' + Λ q (eq. 3) with this identifier's Λ, without measuring (for a noise-free q̄ of
  // the true state, say). measure() forms q̄ through this and nowhere else does.
  Vector2 qbar_of(const Vector2& q, const Vector2& qd) const noexcept {
    return qd + config_.Lambda.cwiseProduct(q);
  }
  // σ(z) of eq. (6).
  Vector2 sigma(const Vector2& z) const noexcept;
  // W σ with σ the structure's regressor (σ(x̂), or σ(q̄) of the last measurement for the
  // series-parallel structure): the term that u1 cancels.
  Vector2 neural_term() const noexcept;

  const Vector2& qbar() const noexcept { return qbar_; }  // q̄ of the last measurement
  const Vector2& xhat() const noexcept { return xhat_; }
  const Matrix2& W() const noexcept { return W_; }
  const Vector2& error() const noexcept { return delta_; }  // Δ = x̂ - q̄ of the last update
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
  Vector2 sigma_xhat_;  // σ(x̂), kept with x̂: the controller's W σ and update() share it
  Vector2 qbar_ = Vector2::Zero();
  Matrix2 W_;
  Vector2 delta_ = Vector2::Zero();
  bool s_ = false;
};

}  // namespace neurocore
