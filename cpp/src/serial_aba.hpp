// Forward dynamics of a serial chain of 1-DoF revolute and prismatic joints by the recursive
// articulated-body algorithm (Featherstone, Rigid Body Dynamics Algorithms, table 7.1), written
// out for that case alone: q'' = M(q)⁻¹ (τ − C(q, q') q' − G(q)).
//
// Why: RobotArm's RK4 step evaluates the dynamics four times, and pinocchio::aba, general over
// Pinocchio's joint variant and kinematic trees, was ~80 % of a UR5 closed-loop tick's
// instructions (docs/performance.md, "Serial-chain dynamics"). Here the chain needs no parent
// table and no joint variant: every joint's frame is turned, at construction, so that its axis
// is z; a joint's frame at q is then its placement times a rotation about z (or a shift along
// it), and its world axis is a column of its world rotation.
//
// Like pinocchio::aba's WORLD convention, every spatial quantity is expressed in the world
// frame, about its origin: the articulated inertias pass from a link to its parent by a plain
// sum (no 6x6 change of frame), at the price of each body's inertia turned into the world
// frame once per call (a 3x3 rotation of its 10 parameters). Pinocchio's spatial order: linear
// part first, then angular.
//
// The parameters are Pinocchio's (robot_arm.cpp extracts them from the built pinocchio::Model,
// with the payload and the locked joints already merged into the bodies). No Pinocchio header
// is needed here.
//
// Storage: N joints (a compile-time count, or Dynamic sized once at construction); forward()
// is noexcept and allocates nothing. Not installed.
#pragma once

#include <Eigen/Core>
#include <array>
#include <type_traits>
#include <vector>

#include "neurocore/types.hpp"

namespace neurocore::detail {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// One joint and the body it carries, as Pinocchio describes them.
struct SerialJoint {
  bool prismatic = false;                                  // else revolute
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         // in the joint's frame, non-zero
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // the joint frame at q = 0, in the
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // previous joint's (world: first)
  // the body: mass [kg], centre of mass [m] and rotational inertia about it [kg m²], in the
  // joint's frame (pinocchio::Inertia's mass(), lever(), inertia())
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  double armature = 0;  // added to the joint's diagonal, as Pinocchio does
};

struct SerialChain {
  std::vector<SerialJoint> joints;      // from the base outwards
  Vector6d gravity = Vector6d::Zero();  // pinocchio::Model::gravity, (linear, angular)
};

template <int N>
class SerialAbaT {
 public:
  // chain.joints.size() must be N when N is fixed (the caller picks N from it).
  explicit SerialAbaT(const SerialChain& chain);

  int joints() const noexcept { return N == Dynamic ? static_cast<int>(links_.size()) : N; }

  // q'' into qdd; q, qd, tau and qdd have joints() entries (the caller checks).
  void forward(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau,
               Eigen::VectorXd& qdd) noexcept;

 private:
  struct Link {
    // constant, in the joint's canonical frame (its axis along z)
    Eigen::Matrix3d E0;  // the frame at q = 0 in the previous joint's canonical frame
    Eigen::Vector3d p0;  // its origin there
    double mass;
    Eigen::Vector3d com;  // the body's centre of mass, and its inertia about it
    Eigen::Matrix3d inertia;
    double armature;
    bool prismatic;
    // per call, in the world frame: the joint frame at q (R, o), its motion subspace S, and the
    // ABA's velocity v, bias acceleration c, articulated inertia IA and bias force pA,
    // U = IA S, D⁻¹ = (Sᵀ U + armature)⁻¹, u = τ − Sᵀ pA and the acceleration a
    Eigen::Matrix3d R;
    Eigen::Vector3d o;
    Vector6d S, v, c, pA, U, a;
    Matrix6d IA;
    double Dinv, u;
  };
  using Links =
      std::conditional_t<N == Dynamic, std::vector<Link, Eigen::aligned_allocator<Link>>,
                         std::array<Link, static_cast<std::size_t>(N == Dynamic ? 1 : N)>>;
  Links links_;
  Vector6d a0_;  // the base's acceleration, −gravity: gravity enters as a lifting acceleration
};

NEUROCORE_INSTANTIATE(extern template class, SerialAbaT)  // every joint count (types.hpp)

}  // namespace neurocore::detail
