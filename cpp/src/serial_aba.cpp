// The serial-chain articulated-body algorithm of serial_aba.hpp. Every spatial vector is in the
// world frame about its origin, (linear, angular); a joint frame's pose is (R, o): x_world =
// R x + o.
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

// m1 × m2 for motions (Pinocchio's order): (ω1 × v2 + v1 × ω2, ω1 × ω2).
[[gnu::always_inline]] inline Vector6d motion_cross(const Vector6d& m1,
                                                    const Vector6d& m2) noexcept {
  const Vector3d v1 = m1.head<3>(), w1 = m1.tail<3>(), v2 = m2.head<3>(), w2 = m2.tail<3>();
  Vector6d out;
  out.head<3>() = w1.cross(v2) + v1.cross(w2);
  out.tail<3>() = w1.cross(w2);
  return out;
}

// m ×* f for a motion and a force: (ω × f, ω × n + v × f).
[[gnu::always_inline]] inline Vector6d force_cross(const Vector6d& m, const Vector6d& f) noexcept {
  const Vector3d v = m.head<3>(), w = m.tail<3>(), fl = f.head<3>(), fa = f.tail<3>();
  Vector6d out;
  out.head<3>() = w.cross(fl);
  out.tail<3>() = w.cross(fa) + v.cross(fl);
  return out;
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
  // Each joint's frame is turned about its origin by Q (Q e_z = axis): its placement becomes
  // Q_prevᵀ R Q and its body's centre of mass and inertia Qᵀ c and Qᵀ I Q.
  Matrix3d q_prev = Matrix3d::Identity();
  for (std::size_t i = 0; i < n; ++i) {
    const SerialJoint& j = chain.joints[i];
    Link& l = links_[i];
    const Matrix3d q = frame_with_z(j.axis.normalized());
    l.E0 = q_prev.transpose() * j.rotation * q;
    l.p0 = q_prev.transpose() * j.translation;
    l.mass = j.mass;
    l.com = q.transpose() * j.com;
    l.inertia = q.transpose() * j.inertia * q;
    l.armature = j.armature;
    l.prismatic = j.prismatic;
    l.R = l.E0;
    l.o = l.p0;
    for (Vector6d* v : {&l.S, &l.v, &l.c, &l.pA, &l.U, &l.a}) v->setZero();
    l.IA.setZero();
    l.Dinv = l.u = 0;
    q_prev = q;
  }
  a0_ = -chain.gravity;
}

template <int N>
void SerialAbaT<N>::forward(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            const Eigen::VectorXd& tau, Eigen::VectorXd& qdd) noexcept {
  const int n = joints();
  // 1. outwards: each joint frame at q, its motion subspace S (world axis s through o: (o × s,
  // s) for a revolute joint, (s, 0) for a prismatic one), the velocity v, the bias acceleration
  // c = v × S q', and the body's inertia and bias force v ×* I v the articulated ones start from
  for (int i = 0; i < n; ++i) {
    Link& l = links_[i];
    Matrix3d M;  // the frame at q = 0 in the world
    Vector3d o;
    if (i == 0) {
      M = l.E0;
      o = l.p0;
    } else {
      const Link& prev = links_[i - 1];
      M.noalias() = prev.R * l.E0;
      o = prev.o;
      o.noalias() += prev.R * l.p0;
    }
    Matrix3d& R = l.R;
    Vector6d& S = l.S;
    if (l.prismatic) {
      R = M;
      o += q[i] * M.col(2);
      S.head<3>() = M.col(2);
      S.tail<3>().setZero();
    } else {  // M Rz(q)
      const SinCos sc = sin_cos(q[i]);
      R.col(0) = sc.c * M.col(0) + sc.s * M.col(1);
      R.col(1) = sc.c * M.col(1) - sc.s * M.col(0);
      R.col(2) = M.col(2);
      const Vector3d s = M.col(2);
      S.head<3>() = o.cross(s);
      S.tail<3>() = s;
    }
    l.o = o;
    const Vector6d vj = qd[i] * S;  // the joint's own velocity
    Vector6d& v = l.v;
    if (i == 0)
      v = vj;
    else
      v = links_[i - 1].v + vj;
    l.c = motion_cross(v, vj);
    // the body's spatial inertia about the world origin: with its centre of mass c and
    // rotational inertia Ic there, [[m 1, −m [c]×], [m [c]×, Ic − m [c]×²]], [c]×² = c cᵀ − |c|² 1
    const double m = l.mass;
    const Vector3d com = o + R * l.com;
    const Vector3d mc = m * com;
    Matrix3d RI;
    RI.noalias() = R * l.inertia;
    Matrix6d& IA = l.IA;
    IA.topLeftCorner<3, 3>() = m * Matrix3d::Identity();
    IA.bottomLeftCorner<3, 3>() << 0, -mc.z(), mc.y(), mc.z(), 0, -mc.x(), -mc.y(), mc.x(), 0;
    IA.topRightCorner<3, 3>() = IA.bottomLeftCorner<3, 3>().transpose();
    // R Ic Rᵀ + m (|c|² 1 − c cᵀ), symmetric: six entries
    const double cc = com.squaredNorm();
    for (int r = 0; r < 3; ++r) {
      for (int k = r; k < 3; ++k) {
        const double e = RI(r, 0) * R(k, 0) + RI(r, 1) * R(k, 1) + RI(r, 2) * R(k, 2) +
                         m * ((r == k ? cc : 0.0) - com[r] * com[k]);
        IA(3 + r, 3 + k) = e;
        IA(3 + k, 3 + r) = e;
      }
    }
    Vector6d h;
    h.noalias() = IA * v;  // the body's momentum
    l.pA = force_cross(v, h);
  }
  // 2. inwards: each link's articulated inertia and bias force, with its joint's freedom taken
  // out, added to its parent's: Ia = IA − U D⁻¹ Uᵀ, pa = pA + Ia c + U D⁻¹ u
  //                                    = pA + IA c + U D⁻¹ (u − Uᵀ c)
  for (int i = n - 1; i >= 0; --i) {
    Link& l = links_[i];
    l.U.noalias() = l.IA * l.S;
    l.Dinv = 1.0 / (l.S.dot(l.U) + l.armature);
    l.u = tau[i] - l.S.dot(l.pA);
    if (i > 0) {
      Link& parent = links_[i - 1];
      const Vector6d scaled = l.Dinv * l.U;
      // one pass over the 36 entries (lazyProduct: the outer product coefficient-wise)
      parent.IA += l.IA - scaled.lazyProduct(l.U.transpose());
      parent.pA += l.pA + (l.u - l.U.dot(l.c)) * scaled;
      parent.pA.noalias() += l.IA * l.c;
    }
  }
  // 3. outwards: accelerations from the base's (−gravity): a' = a_parent + c,
  // q''_i = D⁻¹ (u − Uᵀ a'), a = a' + S q''_i
  for (int i = 0; i < n; ++i) {
    Link& l = links_[i];
    l.a = (i == 0 ? a0_ : links_[i - 1].a) + l.c;
    const double acc = (l.u - l.U.dot(l.a)) * l.Dinv;
    l.a += acc * l.S;
    qdd[i] = acc;
  }
}

NEUROCORE_INSTANTIATE(template class, SerialAbaT)

}  // namespace neurocore::detail
