// The arithmetic shared by every joint count, written so that one order of operations holds
// for all N. Not installed.
//
// Per tick: Eigen picks a different evaluation strategy (and so a different summation order)
// for a fixed 6x6 than for a dynamic 6x6 product or norm, so Dynamic(n) would not give the bits
// of fixed N = n. These loops sum in one fixed order whatever N is, and write into storage the
// caller owns (no temporaries, so no allocation for Dynamic). For two joints every sum has two
// terms and the scalar factors sit where Eigen's fixed-size 2x2 expressions put them, so the
// two-link results are the bits of the former Matrix2 code (tests/cpp check both properties).
//
// Configuration time: the small-matrix helpers route a 2x2 through Eigen's fixed-size
// closed forms (what the two-link code always used) and anything else through MatrixXd, so that
// fixed N and Dynamic agree for every n.
#pragma once

#include <Eigen/Dense>
#include <cmath>

namespace neurocore::detail {

// y_i = Σ_k (c M_ik) x_k, k = 0, 1, ... in order (c = 1: the plain product M x).
template <class M, class X, class Y>
inline void mat_vec(const M& m, const X& x, Y& y, double c = 1.0) noexcept {
  const Eigen::Index n = m.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    double s = (c * m(i, 0)) * x[0];
    for (Eigen::Index k = 1; k < n; ++k) s += (c * m(i, k)) * x[k];
    y[i] = s;
  }
}

// ‖v‖² summed in index order.
template <class V>
inline double squared_norm(const V& v) noexcept {
  double s = v[0] * v[0];
  for (Eigen::Index i = 1; i < v.size(); ++i) s += v[i] * v[i];
  return s;
}

// ‖M‖_F² as Σ_i (Σ_j M_ij²): the row sums first, which is the order of Eigen's vectorized 2x2.
template <class M>
inline double squared_frobenius(const M& m) noexcept {
  const Eigen::Index n = m.rows();
  double total = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    double row = m(i, 0) * m(i, 0);
    for (Eigen::Index j = 1; j < m.cols(); ++j) row += m(i, j) * m(i, j);
    total = i == 0 ? row : total + row;
  }
  return total;
}

// Configuration time (allocates).
inline Eigen::MatrixXd inverse(const Eigen::MatrixXd& m) {
  if (m.rows() == 2 && m.cols() == 2) return Eigen::MatrixXd(Eigen::Matrix2d(m).inverse());
  return m.inverse();
}

inline Eigen::MatrixXd product(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  Eigen::MatrixXd out(a.rows(), b.cols());
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < b.cols(); ++j) {
      double s = a(i, 0) * b(0, j);
      for (Eigen::Index k = 1; k < a.cols(); ++k) s += a(i, k) * b(k, j);
      out(i, j) = s;
    }
  return out;
}

// Smallest eigenvalue of a symmetric matrix.
inline double min_symmetric_eigenvalue(const Eigen::MatrixXd& m) {
  if (m.rows() == 2 && m.cols() == 2) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(Eigen::Matrix2d(m), Eigen::EigenvaluesOnly);
    return es.eigenvalues().minCoeff();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(m, Eigen::EigenvaluesOnly);
  return es.eigenvalues().minCoeff();
}

}  // namespace neurocore::detail
