// Planar two-link arm of docs/theory.md section 2 (paper eq. 1): M(q) q'' + V(q, q') q' + G(q) +
// F(q') = τ, q1 measured from the horizontal, links as solid cylinders, optional point payload at
// the tip.
#pragma once

#include <Eigen/Dense>

#include "neurocore/fields.hpp"
#include "neurocore/friction.hpp"
#include "neurocore/integrator.hpp"
#include "neurocore/plant.hpp"
#include "neurocore/status.hpp"
#include "neurocore/types.hpp"

namespace neurocore {

struct ArmParams {
  double m1 = 0.8;          // link 1 mass m1 [kg]
  double m2 = 2.3;          // link 2 mass m2 [kg]
  double l1 = 1.0;          // link 1 length l1 [m]
  double l2 = 1.0;          // link 2 length l2 [m]
  double r1 = 0.5;          // link 1 radius r1 [m]
  double r2 = 0.5;          // link 2 radius r2 [m]
  double m_load = 0.0;      // tip payload m_L [kg]
  double g = 9.81;          // gravity g [m/s²]
  Vector2 nu{0.4, 0.4};     // viscous friction ν_i [N m s/rad]
  Vector2 kappa{0.8, 0.8};  // Coulomb friction κ_i [N m]
  FrictionModel friction_model = FrictionModel::sign;
  double friction_epsilon = 1e-3;  // ε of the smooth model [rad/s]

  // The fields as Python sees them, with their docs (neurocore/fields.hpp).
  static constexpr auto fields() {
    return std::make_tuple(
        field("m1", &ArmParams::m1, "m1: mass of link 1, a solid cylinder [kg]"),
        field("m2", &ArmParams::m2, "m2: mass of link 2, a solid cylinder [kg]"),
        field("l1", &ArmParams::l1, "l1: length of link 1 [m]"),
        field("l2", &ArmParams::l2, "l2: length of link 2 [m]"),
        field("r1", &ArmParams::r1,
              "r1: radius of link 1 (its inertia about the joint is m1 (r1²/4 + l1²/3)) [m]"),
        field("r2", &ArmParams::r2, "r2: radius of link 2 [m]"),
        field("m_load", &ArmParams::m_load,
              "m_L: point payload at the tip of link 2; 0 is none [kg]"),
        field("g", &ArmParams::g, "g: gravitational acceleration in G(q) [m/s²]"),
        field("nu", &ArmParams::nu,
              "ν_i: viscous friction of F(q') = ν q' + κ sgn(q'), (2,) [N m s/rad]"),
        field("kappa", &ArmParams::kappa, "κ_i: Coulomb friction of F(q'), (2,) [N m]"),
        field("friction_model", &ArmParams::friction_model,
              "FrictionModel of F's Coulomb term: sign, κ sgn(q') (the paper's), or smooth, κ "
              "tanh(q'/ε)"),
        field("friction_epsilon", &ArmParams::friction_epsilon,
              "ε of the smooth friction model κ tanh(q'/ε) [rad/s]"));
  }

  // Throws ConfigError naming the first bad field and its value.
  void validate() const;
};

// An AccelerationPlantT: it gives q'' and the core's integrate() steps it. Its step() is its
// own only to reuse the trigonometry of q across the RK4 stages (the same integrate()).
class TwoLinkArm : public AccelerationPlantT<2> {
 public:
  explicit TwoLinkArm(const ArmParams& params = ArmParams{});

  Eigen::Index joints() const noexcept override { return 2; }

  const ArmParams& params() const noexcept { return p_; }

  Matrix2 mass_matrix(const Vector2& q) const noexcept;                         // M(q)
  Matrix2 coriolis_matrix(const Vector2& q, const Vector2& qd) const noexcept;  // V(q, q')
  Vector2 gravity(const Vector2& q) const noexcept;                             // G(q)
  Vector2 friction(const Vector2& qd) const noexcept;                           // F(q')
  // q'' = M⁻¹ (τ - V q' - G - F)
  Vector2 forward_dynamics(const Vector2& q, const Vector2& qd, const Vector2& tau) const noexcept;
  // The same into qdd: AccelerationPlantT's interface.
  void accel_into(const Vector2& q, const Vector2& qd, const Vector2& tau,
                  Vector2& qdd) noexcept override {
    qdd = forward_dynamics(q, qd, tau);
  }
  // τ = M q'' + V q' + G + F
  Vector2 inverse_dynamics(const Vector2& q, const Vector2& qd, const Vector2& qdd) const noexcept;
  double kinetic_energy(const Vector2& q, const Vector2& qd) const noexcept;
  double potential_energy(const Vector2& q) const noexcept;  // zero with both links horizontal
  double energy(const Vector2& q, const Vector2& qd) const noexcept;

  // Advances x by dt with τ held (integrate()). On a non-finite result x is left as it was and
  // plant_fault is returned, so a caller never integrates from NaN. const: the arm keeps no
  // workspace, so a const arm steps too.
  Status step(ArmState& x, const Vector2& tau, double dt,
              Integrator method = Integrator::rk4) const noexcept;
  // PlantT's step: the same (the overload above, for callers that see a PlantT<2>).
  Status step(ArmState& x, const Vector2& tau, double dt,
              Integrator method = Integrator::rk4) noexcept override {
    return static_cast<const TwoLinkArm&>(*this).step(x, tau, dt, method);
  }

 private:
  // Sines and cosines of q1 and q2: every trigonometric value M, V and G need.
  struct Angles {
    double c1, s1, c2, s2;
  };
  // q'' = M⁻¹ (τ - V q' - G - F) from precomputed angles, so RK4 need not redo the trigonometry.
  Vector2 accel(const Angles& a, const Vector2& qd, const Vector2& tau) const noexcept;

  ArmParams p_;
  // ArmParams::validate() checks the dynamics of the arm the fields would build, unvalidated.
  friend struct ArmParams;
  struct Unchecked {};
  TwoLinkArm(const ArmParams& params, Unchecked);

  // Configuration-time constants of M, V and G.
  double m11_const_, m11_cos_, m12_const_, m12_cos_, m22_, vm_, g1_, g12_;
};

}  // namespace neurocore
