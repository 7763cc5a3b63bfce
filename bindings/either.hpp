// One Python family for every joint count over the two instantiations underneath: Python sees
// only the Dynamic value types (configs, ReferenceSample, ControlOutput), while a controller,
// identifier or reference built for two joints holds the fixed-size T<2> (the paper's fast
// path, bit-identical to the two-joint core) and one built for any other count holds T<Dynamic>.
// The choice is made once, at construction, where a two-joint config is converted to its
// fixed-size twin; every call then dispatches on one pointer test.
#pragma once

#include <memory>
#include <utility>

#include "neurocore/baseline_controllers.hpp"
#include "neurocore/controllers.hpp"
#include "neurocore/dnn_identifier.hpp"
#include "neurocore/fields.hpp"
#include "neurocore/nominal_model.hpp"
#include "neurocore/reference.hpp"
#include "neurocore/simulator.hpp"
#include "neurocore/two_link_arm.hpp"

namespace neurocore::bind {

// The fixed-size twin of a two-joint Dynamic value, and back: copy_fields (neurocore/fields.hpp)
// copies every field of the list the bindings are made from, nested configs included.
template <template <int> class T>
T<2> to_fixed(const T<Dynamic>& v) {
  T<2> out;
  copy_fields(out, v);
  return out;
}
template <template <int> class T>
T<Dynamic> to_dynamic(const T<2>& v) {
  T<Dynamic> out(2);
  copy_fields(out, v);
  return out;
}

// An identifier of either instantiation: owned (neurocore.DnnIdentifier) or a view of a
// controller's own (HybridController.identifier).
class AnyIdentifier {
 public:
  using Two = DnnIdentifierT<2>;
  using Any = DnnIdentifierT<Dynamic>;
  explicit AnyIdentifier(const IdentifierConfigT<Dynamic>& config) {
    config.validate();
    if (config.joints() == 2) {
      own_two_ = std::make_unique<Two>(to_fixed<IdentifierConfigT>(config));
      two_ = own_two_.get();
    } else {
      own_any_ = std::make_unique<Any>(config);
      any_ = own_any_.get();
    }
  }
  // views: the identifier stays its owner's (Python keeps the owner alive)
  explicit AnyIdentifier(Two* borrowed) : two_(borrowed) {}
  explicit AnyIdentifier(Any* borrowed) : any_(borrowed) {}

  Two* two() const noexcept { return two_; }
  Any* any() const noexcept { return any_; }
  Eigen::Index joints() const noexcept { return two_ ? 2 : any_->joints(); }
  // f(identifier) for whichever instantiation this holds; f returns one type for both
  template <class F>
  auto visit(F&& f) const {
    return two_ ? f(*two_) : f(*any_);
  }

 private:
  std::unique_ptr<Two> own_two_;
  std::unique_ptr<Any> own_any_;
  Two* two_ = nullptr;
  Any* any_ = nullptr;
};

// A controller of either instantiation (neurocore.Controller).
class AnyController {
 public:
  virtual ~AnyController() = default;
  ControllerT<2>* two() const noexcept { return two_; }
  ControllerT<Dynamic>* any() const noexcept { return any_; }
  Eigen::Index joints() const noexcept { return two_ ? 2 : any_->joints(); }
  // the controller's own identifier, nullptr for a controller without one
  virtual const AnyIdentifier* identifier() const noexcept { return nullptr; }
  // With the GIL, after a call that ticked the controller: raises what its law raised (a
  // controller written in Python, bind_python_controller.cpp); the built-in ones raise nothing.
  virtual void raise_pending() {}

 protected:
  ControllerT<2>* two_ = nullptr;
  ControllerT<Dynamic>* any_ = nullptr;
};

// The config a two-joint controller runs with, as a Dynamic value: its fixed-size config copied
// back, so that what Python reads is what was copied in (a field copy_fields missed would read
// as its default).
template <class Config, class Fixed>
Config dynamic_config(const Fixed& fixed) {
  Config out(2);
  copy_fields(out, fixed);
  return out;
}

// Owns a C<2> or a C<Dynamic> built from a Dynamic config.
template <template <int> class C>
class AnyControllerOf : public AnyController {
 public:
  using Config = typename C<Dynamic>::Config;
  explicit AnyControllerOf(const Config& config) {
    config.validate();  // errors name the fields of the config as given
    if (config.joints() == 2) {
      using Fixed = typename C<2>::Config;
      Fixed fixed;
      copy_fields(fixed, config);
      own_two_ = std::make_unique<C<2>>(fixed);
      two_ = own_two_.get();
    } else {
      own_any_ = std::make_unique<C<Dynamic>>(config);
      any_ = own_any_.get();
    }
  }
  // the config the controller runs with
  Config config() const {
    return own_two_ ? dynamic_config<Config>(own_two_->config()) : own_any_->config();
  }
  C<2>* two_of() const noexcept { return own_two_.get(); }
  C<Dynamic>* any_of() const noexcept { return own_any_.get(); }

 private:
  std::unique_ptr<C<2>> own_two_;
  std::unique_ptr<C<Dynamic>> own_any_;
};

using AnyPD = AnyControllerOf<PDControllerT>;

class AnyHybrid final : public AnyControllerOf<HybridControllerT> {
 public:
  explicit AnyHybrid(const HybridConfigT<Dynamic>& config)
      : AnyControllerOf(config),
        identifier_(
            two_of()
                ? AnyIdentifier(const_cast<DnnIdentifierT<2>*>(&two_of()->identifier()))
                : AnyIdentifier(const_cast<DnnIdentifierT<Dynamic>*>(&any_of()->identifier()))) {}
  const AnyIdentifier* identifier() const noexcept override { return &identifier_; }
  Eigen::MatrixXd Pc() const {
    return two_of() ? Eigen::MatrixXd(two_of()->Pc()) : Eigen::MatrixXd(any_of()->Pc());
  }

 private:
  AnyIdentifier identifier_;
};

// A reference of either instantiation (neurocore.Reference); immutable once built.
class AnyReference {
 public:
  virtual ~AnyReference() = default;
  const ReferenceT<2>* two() const noexcept { return two_; }
  const ReferenceT<Dynamic>* any() const noexcept { return any_; }
  Eigen::Index joints() const noexcept { return two_ ? 2 : any_->joints(); }
  ReferenceSampleT<Dynamic> sample(double t) const {
    if (!two_) return any_->sample(t);
    ReferenceSampleT<Dynamic> out(2);
    copy_fields(out, two_->sample(t));
    return out;
  }

 protected:
  const ReferenceT<2>* two_ = nullptr;
  const ReferenceT<Dynamic>* any_ = nullptr;
};

template <template <int> class R>
class AnyReferenceOf final : public AnyReference {
 public:
  explicit AnyReferenceOf(R<2> r) : own_two_(std::make_unique<R<2>>(std::move(r))) {
    two_ = own_two_.get();
  }
  explicit AnyReferenceOf(R<Dynamic> r) : own_any_(std::make_unique<R<Dynamic>>(std::move(r))) {
    any_ = own_any_.get();
  }
  template <class F>
  auto visit(F&& f) const {
    return own_two_ ? f(*own_two_) : f(*own_any_);
  }

 private:
  std::unique_ptr<R<2>> own_two_;
  std::unique_ptr<R<Dynamic>> own_any_;
};

// A Dynamic plant of two joints seen as a PlantT<2>, so that a two-joint run (a two-link URDF
// robot, a Python plant) takes the fixed-size loop with the fixed-size controller. Its
// workspace is sized at construction: step() allocates nothing.
class TwoJointPlant final : public PlantT<2> {
 public:
  explicit TwoJointPlant(PlantT<Dynamic>& plant) : plant_(plant), tau_(VectorX::Zero(2)) {
    x_.q = VectorX::Zero(2);
    x_.qd = VectorX::Zero(2);
  }
  Eigen::Index joints() const noexcept override { return 2; }
  void check_step(double dt) const override { plant_.check_step(dt); }
  void check_integrator(Integrator method) const override { plant_.check_integrator(method); }
  Status step(ArmStateT<2>& x, const Vector2& tau, double dt, Integrator method) noexcept override {
    x_.q = x.q, x_.qd = x.qd, tau_ = tau;
    const Status status = plant_.step(x_, tau_, dt, method);
    x.q = x_.q, x.qd = x_.qd;  // unchanged on a fault: the plant kept x_
    return status;
  }

 private:
  PlantT<Dynamic>& plant_;
  ArmStateT<Dynamic> x_;
  VectorX tau_;
};

// A Dynamic nominal model of two joints (a two-link URDF robot's RobotNominalModel) seen as a
// NominalModelT<2>, so that a model-based controller of two joints is the fixed-size C<2> that
// simulate_any's two-joint loop drives, whatever model it was given. It owns a clone of the
// model and a workspace sized at construction: its per-tick calls allocate nothing.
class TwoJointModel final : public NominalModelT<2> {
 public:
  explicit TwoJointModel(const NominalModelT<Dynamic>& model)
      : model_(model.clone()),
        q_(VectorX::Zero(2)),
        qd_(VectorX::Zero(2)),
        a_(VectorX::Zero(2)),
        b_(VectorX::Zero(2)),
        out_(VectorX::Zero(2)),
        Y_(Eigen::MatrixXd::Zero(2, model.parameter_count())) {}
  TwoJointModel(const TwoJointModel& other) : TwoJointModel(*other.model_) {}
  std::unique_ptr<NominalModelT<2>> clone() const override {
    return std::make_unique<TwoJointModel>(*this);
  }
  const NominalModelT<Dynamic>& wrapped() const noexcept { return *model_; }

  Eigen::Index joints() const noexcept override { return 2; }
  Eigen::Index parameter_count() const noexcept override { return model_->parameter_count(); }
  const Eigen::VectorXd& parameters() const noexcept override { return model_->parameters(); }
  void gravity_into(const Vector2& q, Vector2& g) noexcept override {
    q_ = q;
    model_->gravity_into(q_, out_);
    g = out_;
  }
  void inverse_dynamics_into(const Vector2& q, const Vector2& qd, const Vector2& qdd,
                             const Vector2& v, Vector2& tau) noexcept override {
    q_ = q, qd_ = qd, a_ = qdd, b_ = v;
    model_->inverse_dynamics_into(q_, qd_, a_, b_, out_);
    tau = out_;
  }
  void regressor_into(const Vector2& q, const Vector2& qd, const Vector2& qr_d,
                      const Vector2& qr_dd, Regressor& Y) noexcept override {
    q_ = q, qd_ = qd, a_ = qr_d, b_ = qr_dd;
    model_->regressor_into(q_, qd_, a_, b_, Y_);
    Y = Y_;  // the caller sized Y 2 x parameter_count(): no allocation
  }

 private:
  std::unique_ptr<NominalModelT<Dynamic>> model_;
  VectorX q_, qd_, a_, b_, out_;
  Eigen::MatrixXd Y_;
};

// The two-link arm as Python sees it: a neurocore.Plant (PlantT<Dynamic>) of two joints, whose
// runs take the fixed-size loop stepping the arm itself (simulate_any); this step() serves a
// loop of Dynamic size, which simulate_any never gives it, without allocating.
class TwoLinkPlant final : public PlantT<Dynamic> {
 public:
  explicit TwoLinkPlant(const ArmParams& params) : arm_(params) {}
  const TwoLinkArm& arm() const noexcept { return arm_; }
  Eigen::Index joints() const noexcept override { return 2; }
  Status step(ArmStateT<Dynamic>& x, const VectorX& tau, double dt,
              Integrator method) noexcept override {
    if (x.q.size() != 2 || x.qd.size() != 2 || tau.size() != 2) return Status::plant_fault;
    ArmState state;
    state.q = x.q, state.qd = x.qd;
    const Status status = arm_.step(state, Vector2(tau), dt, method);
    x.q = state.q, x.qd = state.qd;
    return status;
  }

 private:
  TwoLinkArm arm_;
};

}  // namespace neurocore::bind
