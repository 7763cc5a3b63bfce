// The arithmetic shared by every joint count, written so that one order of operations holds
// for all N. Not installed.
//
// Per tick: Eigen picks a different evaluation strategy (and so a different summation order)
// for a fixed 6x6 than for a dynamic 6x6 product or norm, so Dynamic(n) would not give the bits
// of fixed N = n. These loops sum in one fixed order whatever N is, and write into storage the
// caller owns (no temporaries, so no allocation for Dynamic). For two joints every sum has two
// terms and the scalar factors sit where Eigen's fixed-size 2x2 expressions put them, so the
// loops give the bits of Eigen's 2x2 code, which a compile-time 2x2 keeps using (speed; see
// fixed_two below). Elementwise expressions need none of this: they are exact per entry in
// any evaluation order, so the callers keep them as Eigen expressions.
//
// Configuration time: the small-matrix helpers route a 2x2 through Eigen's fixed-size
// closed forms (what the two-link code always used) and anything else through MatrixXd, so that
// fixed N and Dynamic agree for every n.
#pragma once

#include <Eigen/Core>

namespace neurocore::detail {

// A compile-time 2x2 (or 2-vector) takes Eigen's own fixed-size expressions: the former
// two-link code, vectorized, with results that land as whole packets (scalar stores read
// back as a packet stall the store buffer, which cost the two-link tick 10-25 %). Every other
// size, fixed or Dynamic, takes the loops, which give the same bits for n = 2 as well.
template <class T>
constexpr bool fixed_two = T::RowsAtCompileTime == 2 &&
                           (T::ColsAtCompileTime == 2 || T::ColsAtCompileTime == 1);

// For Dynamic the products run column by column (y += M.col(k) x_k for k = 0, 1, ...): each
// y_i still sums its terms in index order, as the row-by-row loop does, so the bits are the
// same, but the n sums advance side by side instead of one chain of dependent adds per row
// (5 % on the Dynamic tick). For fixed N the compiler unrolls the row loop completely, which
// is faster still (10 % on the 6-joint tick). Outputs must not alias inputs.

// y = M x: y_i = Σ_k M_ik x_k, k = 0, 1, ... in order.
template <class M, class X, class Y>
inline void mat_vec(const M& m, const X& x, Y& y) noexcept {
  if constexpr (fixed_two<M>) {
    y.noalias() = m * x;
  } else if constexpr (M::RowsAtCompileTime == Eigen::Dynamic) {
    const Eigen::Index n = m.rows();
    for (Eigen::Index i = 0; i < n; ++i) y[i] = m(i, 0) * x[0];
    for (Eigen::Index k = 1; k < m.cols(); ++k) {
      const double xk = x[k];
      for (Eigen::Index i = 0; i < n; ++i) y[i] += m(i, k) * xk;
    }
  } else {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      double s = m(i, 0) * x[0];
      for (Eigen::Index k = 1; k < m.cols(); ++k) s += m(i, k) * x[k];
      y[i] = s;
    }
  }
}

// y = (c M) x: y_i = Σ_k (c M_ik) x_k, the scalar on each entry as in Eigen's (c * M) * x.
template <class M, class X, class Y>
inline void scaled_mat_vec(double c, const M& m, const X& x, Y& y) noexcept {
  if constexpr (fixed_two<M>) {
    y.noalias() = c * m * x;
  } else if constexpr (M::RowsAtCompileTime == Eigen::Dynamic) {
    const Eigen::Index n = m.rows();
    for (Eigen::Index i = 0; i < n; ++i) y[i] = (c * m(i, 0)) * x[0];
    for (Eigen::Index k = 1; k < m.cols(); ++k) {
      const double xk = x[k];
      for (Eigen::Index i = 0; i < n; ++i) y[i] += (c * m(i, k)) * xk;
    }
  } else {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      double s = (c * m(i, 0)) * x[0];
      for (Eigen::Index k = 1; k < m.cols(); ++k) s += (c * m(i, k)) * x[k];
      y[i] = s;
    }
  }
}

// x_next = x + dt ((A x + W σ) + u); scratch: n entries of workspace
template <class V, class M>
inline void euler_state(V& x_next, const V& x, double dt, const M& A, const M& W, const V& sigma,
                        const V& u, V& scratch) noexcept {
  if constexpr (fixed_two<M>) {
    x_next = x + dt * (A * x + W * sigma + u);
  } else {
    mat_vec(A, x, x_next);
    mat_vec(W, sigma, scratch);
    x_next = x + dt * ((x_next + scratch) + u);
  }
}

// W -= ((c K) δ) σᵀ; scratch: n entries of workspace
template <class M, class V>
inline void subtract_outer(M& W, double c, const M& K, const V& delta, const V& sigma,
                           V& scratch) noexcept {
  if constexpr (fixed_two<M>) {
    W.noalias() -= c * K * delta * sigma.transpose();
  } else {
    scaled_mat_vec(c, K, delta, scratch);
    for (Eigen::Index j = 0; j < W.cols(); ++j) {
      const double sj = sigma[j];
      for (Eigen::Index i = 0; i < W.rows(); ++i) W(i, j) -= scratch[i] * sj;
    }
  }
}

// W_next -= (c K) W; scratch: n entries of workspace
template <class M, class V>
inline void subtract_product(M& W_next, double c, const M& K, const M& W, V& scratch) noexcept {
  if constexpr (fixed_two<M>) {
    W_next.noalias() -= c * K * W;
  } else {
    for (Eigen::Index j = 0; j < W.cols(); ++j) {
      scaled_mat_vec(c, K, W.col(j), scratch);
      for (Eigen::Index i = 0; i < W.rows(); ++i) W_next(i, j) -= scratch[i];
    }
  }
}

// ‖v‖² summed in index order.
template <class V>
inline double squared_norm(const V& v) noexcept {
  if constexpr (fixed_two<V>) {
    return v.squaredNorm();
  } else {
    double s = v[0] * v[0];
    for (Eigen::Index i = 1; i < v.size(); ++i) s += v[i] * v[i];
    return s;
  }
}

// ‖M‖_F² as Σ_i (Σ_j M_ij²): the row sums first, which is the order of Eigen's vectorized 2x2.
template <class M>
inline double squared_frobenius(const M& m) noexcept {
  if constexpr (fixed_two<M>) {
    return m.squaredNorm();
  } else {
    const Eigen::Index n = m.rows();
    double total = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      double row = m(i, 0) * m(i, 0);
      for (Eigen::Index j = 1; j < m.cols(); ++j) row += m(i, j) * m(i, j);
      total = i == 0 ? row : total + row;
    }
    return total;
  }
}

// Configuration time (allocates; defined in check.cpp, so that Eigen's LU and eigensolvers
// are compiled once rather than in every translation unit that uses them).
Eigen::MatrixXd inverse(const Eigen::MatrixXd& m);
Eigen::MatrixXd product(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);
double min_symmetric_eigenvalue(const Eigen::MatrixXd& m);  // of a symmetric matrix

}  // namespace neurocore::detail
