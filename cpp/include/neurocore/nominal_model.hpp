// A nominal model: what a model-based controller believes about the arm it drives, which may be
// wrong. The true plant's model with stated errors (ModelErrors: masses and inertias scaled, an
// unknown tip payload, friction unknown or wrong), docs/theory.md section 11. It offers, for the
// baselines of baseline_controllers.hpp:
//   gravity             ĝ(q)
//   inverse dynamics    M̂(q) a + Ĉ(q, q') q' + ĝ(q) + F̂(v)     (v = q': the model's own)
//   the regressor       Y(q, q', q'r, q''r) with Y θ = M(q) q''r + C(q, q') q'r + g(q) + F(q'r)
// where C is the Christoffel-symbol Coriolis matrix (Ṁ - 2C skew-symmetric, which Slotine-Li
// needs) and θ the model's parameters (linear in the masses, inertias and friction
// coefficients). So inverse dynamics at v = q' is Y(q, q', q', a) θ. The friction is evaluated
// at a velocity the caller chooses (v, q'r) rather than at the measured q': a controller that
// compensates Coulomb friction on the measured velocity, held over a tick, makes a joint stick
// at a velocity reversal (docs/theory.md section 11), so the baselines compensate it at the
// desired (computed torque) or the reference velocity (Slotine-Li).
//
// Per tick (noexcept, no allocation): callers pass vectors of joints() entries and a Y of
// joints() x parameter_count(); the controllers check sizes before they call. Not thread-safe
// (a model may keep a workspace): each controller owns its own clone().
#pragma once

#include <memory>

#include "neurocore/fields.hpp"
#include "neurocore/two_link_arm.hpp"
#include "neurocore/types.hpp"

namespace neurocore {

// How the nominal model differs from the true plant.
struct ModelErrors {
  // the model's link masses and inertias = the truth's x this (> 0); a known payload is the
  // truth's, not scaled
  double mass_scale = 1.0;
  bool payload_known = true;    // false: the model leaves out the truth's tip payload
  double friction_scale = 1.0;  // the model's ν and κ = the truth's x this (0: friction unknown)

  // The fields as Python sees them, with their docs (neurocore/fields.hpp).
  static constexpr auto fields() {
    return std::make_tuple(
        field("mass_scale", &ModelErrors::mass_scale,
              "the model's link masses and inertias = the truth's times this, > 0 [dimensionless]"),
        field("payload_known", &ModelErrors::payload_known,
              "flag: False leaves the truth's tip payload out of the model"),
        field(
            "friction_scale", &ModelErrors::friction_scale,
            "the model's ν and κ = the truth's times this; 0 is friction unknown [dimensionless]"));
  }

  // Throws ConfigError naming the field and its value.
  void validate() const;
};

template <int N>
class NominalModelT : detail::JointCountCheck<N> {
 public:
  using Vec = Vector<N>;
  using Regressor = Eigen::Matrix<double, N, Eigen::Dynamic>;  // joints() x parameter_count()
  virtual ~NominalModelT() = default;
  virtual std::unique_ptr<NominalModelT> clone() const = 0;

  virtual Eigen::Index joints() const noexcept = 0;
  virtual Eigen::Index parameter_count() const noexcept = 0;
  virtual const Eigen::VectorXd& parameters() const noexcept = 0;  // θ of the model

  virtual void gravity_into(const Vec& q, Vec& g) noexcept = 0;  // ĝ(q)
  // τ = M̂(q) qdd + Ĉ(q, qd) qd + ĝ(q) + F̂(v): the friction at v (v = qd: the model's inverse
  // dynamics; computed torque passes q*')
  virtual void inverse_dynamics_into(const Vec& q, const Vec& qd, const Vec& qdd, const Vec& v,
                                     Vec& tau) noexcept = 0;
  // Y(q, qd, qr_d, qr_dd): Y θ = M(q) qr_dd + C(q, qd) qr_d + g(q) + F(qr_d) for every θ
  virtual void regressor_into(const Vec& q, const Vec& qd, const Vec& qr_d, const Vec& qr_dd,
                              Regressor& Y) noexcept = 0;

 protected:
  NominalModelT() = default;
  NominalModelT(const NominalModelT&) = default;
  NominalModelT& operator=(const NominalModelT&) = default;
};

// A Dynamic nominal model of N joints (a URDF robot's RobotNominalModel) seen as a
// NominalModelT<N>, so that a model-based controller of a fixed joint count can be the
// fixed-size C<N> (what the Python bindings build for 2, 6 and 7 joints), whatever model it was
// given: FixedSizePlant's counterpart (plant.hpp). It owns a clone of the model and a workspace
// sized at construction: its per-tick calls allocate nothing, and give the wrapped model's
// results to the bit. The model's joints() must be N (ConfigError otherwise).
template <int N>
class FixedSizeModel final : public NominalModelT<N> {
  static_assert(N != Dynamic, "FixedSizeModel<N> is the fixed-size view of a Dynamic model");

 public:
  using Vec = Vector<N>;
  using Regressor = typename NominalModelT<N>::Regressor;
  explicit FixedSizeModel(const NominalModelT<Dynamic>& model)
      : model_((static_cast<void>(detail::constructed_joints("FixedSizeModel", N, model.joints())),
                model.clone())),
        q_(VectorX::Zero(N)),
        qd_(VectorX::Zero(N)),
        a_(VectorX::Zero(N)),
        b_(VectorX::Zero(N)),
        out_(VectorX::Zero(N)),
        Y_(Eigen::MatrixXd::Zero(N, model.parameter_count())) {}
  FixedSizeModel(const FixedSizeModel& other) : FixedSizeModel(*other.model_) {}
  std::unique_ptr<NominalModelT<N>> clone() const override {
    return std::make_unique<FixedSizeModel>(*this);
  }
  const NominalModelT<Dynamic>& wrapped() const noexcept { return *model_; }

  Eigen::Index joints() const noexcept override { return N; }
  Eigen::Index parameter_count() const noexcept override { return model_->parameter_count(); }
  const Eigen::VectorXd& parameters() const noexcept override { return model_->parameters(); }
  void gravity_into(const Vec& q, Vec& g) noexcept override {
    q_ = q;
    model_->gravity_into(q_, out_);
    g = out_;
  }
  void inverse_dynamics_into(const Vec& q, const Vec& qd, const Vec& qdd, const Vec& v,
                             Vec& tau) noexcept override {
    q_ = q, qd_ = qd, a_ = qdd, b_ = v;
    model_->inverse_dynamics_into(q_, qd_, a_, b_, out_);
    tau = out_;
  }
  void regressor_into(const Vec& q, const Vec& qd, const Vec& qr_d, const Vec& qr_dd,
                      Regressor& Y) noexcept override {
    q_ = q, qd_ = qd, a_ = qr_d, b_ = qr_dd;
    model_->regressor_into(q_, qd_, a_, b_, Y_);
    Y = Y_;  // the caller sized Y N x parameter_count(): no allocation
  }

 private:
  std::unique_ptr<NominalModelT<Dynamic>> model_;
  VectorX q_, qd_, a_, b_, out_;
  Eigen::MatrixXd Y_;
};

// The paper's two-link arm (docs/theory.md section 2) in closed form, from its ArmParams. With
// h = b sin q2, the dynamics are linear in the 9 parameters
//   θ = (a, b, d, e, f, ν1, ν2, κ1, κ2)
//   a = M11 - 2b cos q2 (constant part), b = (m2/2 + mL) l1 l2, d = M22,
//   e = (m1/2 + m2 + mL) g l1, f = (m2/2 + mL) g l2,
// M = [a + 2b c2, d + b c2; d + b c2, d], C = h [-q2', -(q1' + q2'); q1', 0],
// g = (e c1 + f c12, f c12), F(v) = ν v + κ σ(v) (σ = sign, or tanh(v/ε) for the smooth model).
class TwoLinkNominalModel final : public NominalModelT<2> {
 public:
  static constexpr Eigen::Index kParameters = 9;
  // The model is the arm these parameters describe (validated: ConfigError).
  explicit TwoLinkNominalModel(const ArmParams& model);
  // The truth's parameters with the stated errors applied.
  static TwoLinkNominalModel with_errors(const ArmParams& truth, const ModelErrors& errors);
  // The parameters a model with these errors has: masses m1, m2 scaled, m_load 0 when the
  // payload is unknown, ν and κ scaled.
  static ArmParams apply(const ArmParams& truth, const ModelErrors& errors);

  std::unique_ptr<NominalModelT<2>> clone() const override;
  Eigen::Index joints() const noexcept override { return 2; }
  Eigen::Index parameter_count() const noexcept override { return kParameters; }
  const Eigen::VectorXd& parameters() const noexcept override { return theta_; }
  const TwoLinkArm& arm() const noexcept { return arm_; }  // the model's arm

  void gravity_into(const Vector2& q, Vector2& g) noexcept override;
  void inverse_dynamics_into(const Vector2& q, const Vector2& qd, const Vector2& qdd,
                             const Vector2& v, Vector2& tau) noexcept override;
  void regressor_into(const Vector2& q, const Vector2& qd, const Vector2& qr_d,
                      const Vector2& qr_dd, Regressor& Y) noexcept override;

 private:
  TwoLinkArm arm_;
  Eigen::VectorXd theta_;
};

// The two-joint alias (NEUROCORE_DECLARE_TEMPLATES, types.hpp).
#define NEUROCORE_NOMINAL_MODEL_TEMPLATES(X) X(alias, NominalModelT, NominalModel)
NEUROCORE_DECLARE_TEMPLATES(NEUROCORE_NOMINAL_MODEL_TEMPLATES)

}  // namespace neurocore
