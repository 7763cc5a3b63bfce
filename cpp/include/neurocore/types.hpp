// Vector and matrix types shared by every concept: the plant, the identifier, the references
// and the controllers all speak in joint-space vectors, so none of them needs another's header.
#pragma once

#include <Eigen/Core>

namespace neurocore {

// Fixed-size types for n joints known at compile time: they live on the stack, so the
// per-tick path never allocates.
template <int N>
using Vector = Eigen::Matrix<double, N, 1>;
template <int N>
using Matrix = Eigen::Matrix<double, N, N>;

using Vector2 = Vector<2>;
using Matrix2 = Matrix<2>;

}  // namespace neurocore
