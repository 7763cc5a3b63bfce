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

// The joint counts the library is compiled for, listed once (as Pinocchio lists its scalar
// types once): the paper's two-link arm, the usual 6- and 7-axis arms, and Dynamic for any other
// count. X(N, A, B) is applied to each, A and B passed on; NEUROCORE_FOR_EACH_JOINT_COUNT(X)
// applies X(N). A joint count more is one entry here (and, for a fixed count, its case in
// RobotArm's serial-chain dispatch, cpp/src/robot_arm.cpp).
#define NEUROCORE_FOR_EACH_JOINT_COUNT_WITH(X, A, B) \
  X(2, A, B) X(6, A, B) X(7, A, B) X(::neurocore::Dynamic, A, B)
#define NEUROCORE_FOR_EACH_JOINT_COUNT(X) NEUROCORE_FOR_EACH_JOINT_COUNT_WITH(NEUROCORE_APPLY_, X, )
#define NEUROCORE_APPLY_(N, X, _) X(N)

// PREFIX TEMPLATE<N>; for every joint count: NEUROCORE_INSTANTIATE(extern template class,
// SerialAbaT) declares the explicit instantiations (code that includes the header does not
// compile them again), NEUROCORE_INSTANTIATE(template class, SerialAbaT) defines them.
#define NEUROCORE_INSTANTIATE(PREFIX, TEMPLATE) \
  NEUROCORE_FOR_EACH_JOINT_COUNT_WITH(NEUROCORE_INSTANTIATE_ONE_, PREFIX, TEMPLATE)
#define NEUROCORE_INSTANTIATE_ONE_(N, PREFIX, TEMPLATE) PREFIX TEMPLATE<N>;

// The class templates of N joints that a public header defines, in one list macro of that
// header, one line per template (adding one is that line):
//
//   #define NEUROCORE_PID_GRAVITY_TEMPLATES(X) (a backslash ends each line but the last)
//     X(struct, PIDGravityConfigT, PIDGravityConfig)
//     X(class, PIDGravityControllerT, PIDGravityController)
//
// X(kind, template, alias): alias names the two-joint form (the paper's arm), `using alias =
// template<2>`; kind is struct or class for a template the library compiles for every joint
// count (its out-of-line members are in the header's .cpp), or alias for one whose code is all
// inline (nothing compiled: an interface, a sample, an alias template). Then
//   NEUROCORE_DECLARE_TEMPLATES(LIST) in the header, after the templates (and any explicit
//     specialization of their members): the aliases and the extern instantiations;
//   NEUROCORE_DEFINE_TEMPLATES(LIST) at the end of its .cpp: the instantiations.
#define NEUROCORE_DECLARE_TEMPLATES(LIST) LIST(NEUROCORE_DECLARE_TEMPLATE_)
#define NEUROCORE_DEFINE_TEMPLATES(LIST) LIST(NEUROCORE_DEFINE_TEMPLATE_)
#define NEUROCORE_DECLARE_TEMPLATE_(KIND, TEMPLATE, ALIAS) \
  using ALIAS = TEMPLATE<2>;                               \
  NEUROCORE_INSTANTIATE_##KIND##_(extern template KIND, TEMPLATE)
#define NEUROCORE_DEFINE_TEMPLATE_(KIND, TEMPLATE, ALIAS) \
  NEUROCORE_INSTANTIATE_##KIND##_(template KIND, TEMPLATE)
#define NEUROCORE_INSTANTIATE_struct_(PREFIX, TEMPLATE) NEUROCORE_INSTANTIATE(PREFIX, TEMPLATE)
#define NEUROCORE_INSTANTIATE_class_(PREFIX, TEMPLATE) NEUROCORE_INSTANTIATE(PREFIX, TEMPLATE)
#define NEUROCORE_INSTANTIATE_alias_(PREFIX, TEMPLATE)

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
                "neurocore is compiled for the joint counts of NEUROCORE_FOR_EACH_JOINT_COUNT "
                "(neurocore/types.hpp: 2, 6, 7 and neurocore::Dynamic); use Dynamic (sized at "
                "construction) for other joint counts");
};

// n, for a `type` of N joints constructed with n of them; ConfigError ("SafetyConfig: expected
// 2 joints, got 3", "... at most kMaxJoints = 64 ...") when N is fixed and n is not N, or n is
// negative or above kMaxJoints. Called before anything is sized n. (check.cpp)
Eigen::Index constructed_joints(const char* type, int N, Eigen::Index n);

}  // namespace detail

}  // namespace neurocore
