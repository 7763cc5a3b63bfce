// The serial-chain articulated-body algorithm of serial_aba.hpp. Spatial vectors are in
// Pinocchio's order, (linear, angular); a link's frame at q is (E, p): its rotation and origin in
// the previous link's frame, so that x_parent = E x + p.
#include "serial_aba.hpp"

#include <Eigen/Geometry>  // cross()
#include <cmath>
#include <stdexcept>
#include <string>

#include "fast_sincos.hpp"

namespace neurocore::detail {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d skew(const Vector3d& p) {
  Matrix3d s;
  s << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
  return s;
}

// A rotation whose third column is the unit vector a: the joint's canonical frame, where its
// axis is z. Exact (entries 0 and ±1) for the coordinate axes, so that a z axis changes nothing.
Matrix3d frame_with_z(const Vector3d& a) {
  if (a == Vector3d::UnitZ()) return Matrix3d::Identity();
  const Vector3d helper = std::abs(a.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  const Vector3d x = helper.cross(a).normalized();
  Matrix3d q;
  q.col(0) = x;
  q.col(1) = a.cross(x);
  q.col(2) = a;
  return q;
}

// A motion (velocity or acceleration) of the parent's frame, seen in the child's frame.
[[gnu::always_inline]] inline void motion_to_child(const Matrix3d& E, const Vector3d& p,
                                                   const Vector6d& m, Vector6d& out) noexcept {
  const Vector3d w = m.tail<3>();
  const Vector3d v = m.head<3>() - p.cross(w);
  out.head<3>().noalias() = E.transpose() * v;
  out.tail<3>().noalias() = E.transpose() * w;
}

// A force on the child's frame, added to the parent's, about the parent's origin.
[[gnu::always_inline]] inline void add_force_to_parent(const Matrix3d& E, const Vector3d& p,
                                                       const Vector6d& f, Vector6d& out) noexcept {
  const Vector3d lin = E * f.head<3>();
  out.head<3>() += lin;
  out.tail<3>().noalias() += E * f.tail<3>();
  out.tail<3>() += p.cross(lin);
}

// X^T Ia X, the child's articulated inertia seen from the parent, added to out. With Ia in
// blocks [[A, B], [Bᵀ, C]] (force = Ia · motion, linear rows first), rotated to the parent's
// orientation (A' = E A Eᵀ, ...) and moved to its origin (P = [p]×):
//   A0 = A',  B0 = B' − A' P,  C0 = C' + P B' − B'ᵀ P − P A' P = C' + M + Mᵀ, M = P (B0 + A' P / 2)
// (P A' P is symmetric, which gives the last form).
[[gnu::always_inline]] inline void add_inertia_to_parent(const Matrix3d& E, const Vector3d& p,
                                                         const Matrix6d& Ia,
                                                         Matrix6d& out) noexcept {
  Matrix3d tmp;
  Matrix3d A, B, C;
  tmp.noalias() = Ia.topLeftCorner<3, 3>() * E.transpose();
  A.noalias() = E * tmp;
  tmp.noalias() = Ia.topRightCorner<3, 3>() * E.transpose();
  B.noalias() = E * tmp;
  tmp.noalias() = Ia.bottomRightCorner<3, 3>() * E.transpose();
  C.noalias() = E * tmp;
  const Matrix3d P = skew(p);
  Matrix3d AP;
  AP.noalias() = A * P;
  const Matrix3d B0 = B - AP;
  Matrix3d M;
  M.noalias() = P * (B0 + 0.5 * AP);
  out.topLeftCorner<3, 3>() += A;
  out.topRightCorner<3, 3>() += B0;
  out.bottomLeftCorner<3, 3>() += B0.transpose();
  out.bottomRightCorner<3, 3>() += C + M + M.transpose();
}

}  // namespace

template <int N>
SerialAbaT<N>::SerialAbaT(const SerialChain& chain) {
  const std::size_t n = chain.joints.size();
  if constexpr (N == Dynamic) {
    links_.resize(n);
  } else if (n != static_cast<std::size_t>(N)) {
    throw std::invalid_argument("SerialAbaT<" + std::to_string(N) + ">: a chain of " +
                                std::to_string(n) + " joints");
  }
  // Each joint's frame is turned about its origin by Q (Q e_z = axis): its placement is then
  // Q_prevᵀ R Q, and its body's inertia Bᵀ I B with B = diag(Q, Q).
  Matrix3d q_prev = Matrix3d::Identity();
  for (std::size_t i = 0; i < n; ++i) {
    const SerialJoint& j = chain.joints[i];
    Link& l = links_[i];
    const Matrix3d q = frame_with_z(j.axis.normalized());
    l.E0 = q_prev.transpose() * j.rotation * q;
    l.p0 = q_prev.transpose() * j.translation;
    Matrix6d b = Matrix6d::Zero();
    b.topLeftCorner<3, 3>() = q;
    b.bottomRightCorner<3, 3>() = q;
    l.I = b.transpose() * j.inertia * b;
    l.armature = j.armature;
    l.prismatic = j.prismatic;
    l.E = l.E0;
    l.p = l.p0;
    for (Vector6d* v : {&l.v, &l.c, &l.pA, &l.U, &l.a}) v->setZero();
    l.IA = l.I;
    l.Dinv = l.u = 0;
    q_prev = q;
  }
  a0_ = -chain.gravity;
}

template <int N>
void SerialAbaT<N>::forward(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            const Eigen::VectorXd& tau, Eigen::VectorXd& qdd) noexcept {
  const int n = joints();
  // 1. outwards: each frame at q, its velocity v, its bias acceleration c = v × S q', and the
  // rigid-body inertia and bias force v ×* I v that the articulated ones start from
  for (int i = 0; i < n; ++i) {
    Link& l = links_[i];
    if (l.prismatic) {
      l.E = l.E0;
      l.p = l.p0 + q[i] * l.E0.col(2);
    } else {  // E0 Rz(q)
      const SinCos sc = sin_cos(q[i]);
      l.E.col(0) = sc.c * l.E0.col(0) + sc.s * l.E0.col(1);
      l.E.col(1) = sc.c * l.E0.col(1) - sc.s * l.E0.col(0);
      l.E.col(2) = l.E0.col(2);
      l.p = l.p0;
    }
    if (i == 0)
      l.v.setZero();
    else
      motion_to_child(l.E, l.p, links_[i - 1].v, l.v);
    const double w = qd[i];
    Vector6d& v = l.v;
    // v × (w e_z angular) = (w v_lin × e_z, w v_ang × e_z); v × (w e_z linear) = (w v_ang × e_z, 0)
    if (l.prismatic) {
      l.c << w * v(4), -w * v(3), 0, 0, 0, 0;
      v(2) += w;
    } else {
      l.c << w * v(1), -w * v(0), 0, w * v(4), -w * v(3), 0;
      v(5) += w;
    }
    l.IA = l.I;
    Vector6d h;
    h.noalias() = l.I * v;  // the body's momentum
    // v ×* h = (v_ang × h_lin, v_ang × h_ang + v_lin × h_lin)
    const Vector3d va = v.tail<3>(), vl = v.head<3>(), hl = h.head<3>(), ha = h.tail<3>();
    Vector6d& pA = l.pA;
    pA.head<3>() = va.cross(hl);
    pA.tail<3>() = va.cross(ha) + vl.cross(hl);
  }
  // 2. inwards: articulated inertias and bias forces, each link's passed to its parent with its
  // joint's freedom taken out (U = IA S, D = Sᵀ U + armature, u = τ − Sᵀ pA)
  for (int i = n - 1; i >= 0; --i) {
    Link& l = links_[i];
    const int k = l.prismatic ? 2 : 5;
    l.U = l.IA.col(k);
    l.Dinv = 1.0 / (l.U(k) + l.armature);
    l.u = tau[i] - l.pA(k);
    if (i > 0) {
      Link& parent = links_[i - 1];
      Matrix6d Ia = l.IA;
      Ia.noalias() -= (l.Dinv * l.U) * l.U.transpose();
      Vector6d pa = l.pA;
      pa.noalias() += Ia * l.c;
      pa += (l.u * l.Dinv) * l.U;
      add_inertia_to_parent(l.E, l.p, Ia, parent.IA);
      add_force_to_parent(l.E, l.p, pa, parent.pA);
    }
  }
  // 3. outwards: accelerations from the base's (−gravity), q''_i = D⁻¹ (u − Uᵀ a')
  for (int i = 0; i < n; ++i) {
    Link& l = links_[i];
    motion_to_child(l.E, l.p, i == 0 ? a0_ : links_[i - 1].a, l.a);
    l.a += l.c;
    const double acc = (l.u - l.U.dot(l.a)) * l.Dinv;
    l.a(l.prismatic ? 2 : 5) += acc;
    qdd[i] = acc;
  }
}

template class SerialAbaT<2>;
template class SerialAbaT<6>;
template class SerialAbaT<7>;
template class SerialAbaT<Dynamic>;

}  // namespace neurocore::detail
