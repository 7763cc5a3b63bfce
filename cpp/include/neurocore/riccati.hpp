// Matrix equations solved once at configuration time (docs/theory.md section 3). They may allocate
// and throw ConfigError; they never run on the per-tick path.
#pragma once

#include <Eigen/Dense>

namespace neurocore {

// Solves Aᵀ P + P A + P R P + Q = 0 (paper eq. 11; note + P R P, which no LQR routine solves as
// it stands) for the symmetric P > 0 with A + R P Hurwitz, from the stable invariant subspace of
// the Hamiltonian [[A, R], [-Q, -Aᵀ]] (matrix sign function, then Newton refinement whose
// Lyapunov equations are solved by Bartels-Stewart); R = 0 is solved as the Lyapunov equation.
// Every step is O(n³) time, O(n²) memory. Requires A Hurwitz, R and Q symmetric, R ≥ 0, Q ≥ 0,
// all finite and of matching square shape; throws ConfigError saying which requirement failed,
// or that no stabilizing solution exists: the Hamiltonian has an eigenvalue within 1e-7 of the
// problem's scale ‖A‖ + sqrt(‖R‖ ‖Q‖) of the imaginary axis (for scalars a² ≤ r q).
Eigen::MatrixXd solve_riccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& R,
                              const Eigen::MatrixXd& Q);

// Solves Aᵀ P + P A = -Q for P with A Hurwitz and Q symmetric (P > 0 when Q > 0), by
// Bartels-Stewart on the complex Schur form of A: O(n³) time, O(n²) memory.
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

// Relative residual ‖Aᵀ P + P A + P R P + Q‖_F / (‖Aᵀ P‖_F + ‖P A‖_F + ‖P R P‖_F + ‖Q‖_F).
double riccati_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& R,
                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& P);

// The local frequency condition of paper eq. (10), sufficient for a positive solution:
// Aᵀ R⁻¹ A - Q - ¼ (Aᵀ R⁻¹ - R⁻¹ A) R (Aᵀ R⁻¹ - R⁻¹ A)ᵀ ≥ 0. R must be positive definite.
struct FrequencyCondition {
  bool satisfied = false;
  double min_eigenvalue = 0.0;  // smallest eigenvalue of the left side minus the right side
};
FrequencyCondition frequency_condition(const Eigen::MatrixXd& A, const Eigen::MatrixXd& R,
                                       const Eigen::MatrixXd& Q);

}  // namespace neurocore
