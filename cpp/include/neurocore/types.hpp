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

// The most joints any config, controller, identifier or plant is built for. Every constructor
// that takes a joint count n refuses a larger one (ConfigError naming the type and n) before it
// allocates anything: the identifier's W and the solvers' matrices grow like n² and their
// eigen-decompositions like n³ (1000 joints took minutes and gigabytes), and no arm has more.
constexpr Eigen::Index kMaxJoints = 64;

// The joint counts the library is compiled for, listed once: the paper's two-link arm, the
// usual 6- and 7-axis arms, and Dynamic for any other count. X(N) is applied to each: the
// headers declare their explicit instantiations extern with it and cpp/src defines them.
#define NEUROCORE_FOR_EACH_JOINT_COUNT(X) X(2) X(6) X(7) X(::neurocore::Dynamic)

namespace detail {

template <int N>
constexpr bool is_instantiated_joint_count() {
#define NEUROCORE_IS_JOINT_COUNT_(M) N == (M) ||
  return NEUROCORE_FOR_EACH_JOINT_COUNT(NEUROCORE_IS_JOINT_COUNT_) false;
#undef NEUROCORE_IS_JOINT_COUNT_
}

template <int N>
struct JointCountCheck {
  static_assert(is_instantiated_joint_count<N>(),
                "neurocore is compiled for N = 2, 6, 7 and neurocore::Dynamic joints; use "
                "Dynamic (sized at construction) for other joint counts");
};

// n, for a `type` of N joints constructed with n of them; ConfigError ("SafetyConfig: expected
// 2 joints, got 3", "... at most kMaxJoints = 64 ...") when N is fixed and n is not N, or n is
// negative or above kMaxJoints. Called before anything is sized n. (check.cpp)
Eigen::Index constructed_joints(const char* type, int N, Eigen::Index n);

}  // namespace detail

}  // namespace neurocore
