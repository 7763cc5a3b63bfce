// Vector and matrix types shared by every concept: the plant, the identifier, the references
// and the controllers all speak in joint-space vectors, so none of them needs another's header.
#pragma once

#include <Eigen/Core>

namespace neurocore {

// The number of joints is a template parameter N of the identifier, the references and the
// controllers (like ruckig's Ruckig<DOFs>): a count known at compile time gives fixed-size
// types that live on the stack; N = Dynamic gives Eigen's heap-sized types, sized once at
// construction (the per-tick calls then work in preallocated storage and never allocate).
constexpr int Dynamic = Eigen::Dynamic;

template <int N>
using Vector = Eigen::Matrix<double, N, 1>;
template <int N>
using Matrix = Eigen::Matrix<double, N, N>;

using Vector2 = Vector<2>;
using Matrix2 = Matrix<2>;
using VectorX = Vector<Dynamic>;
using MatrixX = Matrix<Dynamic>;

namespace detail {

// The joint counts the library is compiled for (explicit instantiations in cpp/src): the
// paper's two-link arm, the usual 6- and 7-axis arms, and Dynamic for any other count.
template <int N>
constexpr bool is_instantiated_joint_count() {
  return N == 2 || N == 6 || N == 7 || N == Dynamic;
}

template <int N>
struct JointCountCheck {
  static_assert(is_instantiated_joint_count<N>(),
                "neurocore is compiled for N = 2, 6, 7 and neurocore::Dynamic joints; use "
                "Dynamic (sized at construction) for other joint counts");
};

}  // namespace detail

}  // namespace neurocore
