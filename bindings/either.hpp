// One Python family for every joint count over the instantiations underneath: Python sees only
// the Dynamic value types (configs, ReferenceSample, ControlOutput), while a controller,
// identifier or reference built for one of the fixed joint counts of
// NEUROCORE_FOR_EACH_JOINT_COUNT (neurocore/types.hpp: 2, the paper's fast path, bit-identical to
// the two-joint core, and 6 and 7) holds the fixed-size T<N>, and one built for any other count
// holds T<Dynamic>. The choice is made once, at construction (for_joint_count below), where the
// Dynamic config is converted to its fixed-size twin; every call then dispatches on the one
// variant it holds. A fixed count added to the list in types.hpp is taken here with no edit.
#pragma once

#include <memory>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>

#include "neurocore/baseline_controllers.hpp"
#include "neurocore/controllers.hpp"
#include "neurocore/dnn_identifier.hpp"
#include "neurocore/fields.hpp"
#include "neurocore/nominal_model.hpp"
#include "neurocore/plant.hpp"
#include "neurocore/reference.hpp"
#include "neurocore/simulator.hpp"
#include "neurocore/two_link_arm.hpp"

namespace neurocore::bind {

namespace detail {
// The joint counts the core is compiled for, in the order of the list, Dynamic last.
#define NEUROCORE_BIND_COUNT_(N) , N
using JointCounts =
    std::integer_sequence<int NEUROCORE_FOR_EACH_JOINT_COUNT(NEUROCORE_BIND_COUNT_)>;
#undef NEUROCORE_BIND_COUNT_

template <template <int> class T, class Counts = JointCounts>
struct PerCount;
template <template <int> class T, int... Ns>
struct PerCount<T, std::integer_sequence<int, Ns...>> {
  static_assert(((Ns == Dynamic) + ...) == 1, "the joint counts list Dynamic once");
  using Pointer = std::variant<T<Ns>*...>;
  using Owner = std::variant<std::unique_ptr<T<Ns>>...>;
};

template <class F, int N, int... Rest>
decltype(auto) dispatch(Eigen::Index n, F& f, std::integer_sequence<int, N, Rest...>) {
  if constexpr (N == Dynamic) {
    static_assert(sizeof...(Rest) == 0, "Dynamic is the last joint count of the list");
    return f(std::integral_constant<int, Dynamic>{});
  } else {
    if (n == N) return f(std::integral_constant<int, N>{});
    return dispatch(n, f, std::integer_sequence<int, Rest...>{});
  }
}

// N of a T<N> (ControllerT<6>, HybridControllerT<Dynamic>, ...)
template <class T>
struct CountOf;
template <template <int> class T, int N>
struct CountOf<T<N>> : std::integral_constant<int, N> {};
template <template <int, class> class T, int N, class Law>  // ModelBasedPDConfigT<N, Law>
struct CountOf<T<N, Law>> : std::integral_constant<int, N> {};
}  // namespace detail

// f(std::integral_constant<int, N>{}) for the instantiation that serves n joints: N = n when n
// is one of the fixed joint counts, N = Dynamic otherwise. f returns one type for every N.
template <class F>
decltype(auto) for_joint_count(Eigen::Index n, F&& f) {
  return detail::dispatch(n, f, detail::JointCounts{});
}

// N of the instantiation an object x of T<N> is (for a generic lambda's auto& x).
template <class T>
constexpr int count_of = detail::CountOf<std::remove_cv_t<std::remove_reference_t<T>>>::value;

// A pointer to one T<N>, N one of the joint counts (never null once set), or an owner of one.
template <template <int> class T>
using OnePointer = typename detail::PerCount<T>::Pointer;
template <template <int> class T>
using OneOwner = typename detail::PerCount<T>::Owner;

// f(*p) for the pointer or owner the variant holds; f returns one type for every N.
template <class Variant, class F>
decltype(auto) visit_one(const Variant& v, F&& f) {
  return std::visit([&f](const auto& p) -> decltype(auto) { return f(*p); }, v);
}

// The fixed-size twin of a Dynamic value of N joints, and back: copy_fields
// (neurocore/fields.hpp) copies every field of the list the bindings are made from, nested
// configs included. to_fixed<T, Dynamic> is a plain copy.
template <template <int> class T, int N>
T<N> to_fixed(const T<Dynamic>& v) {
  if constexpr (N == Dynamic) {
    return v;
  } else {
    T<N> out;
    copy_fields(out, v);
    return out;
  }
}
template <template <int> class T, int N>
T<Dynamic> to_dynamic(const T<N>& v) {
  if constexpr (N == Dynamic) {
    return v;
  } else {
    T<Dynamic> out(N);
    copy_fields(out, v);
    return out;
  }
}

// An identifier of any instantiation: owned (neurocore.DnnIdentifier) or a view of a
// controller's own (HybridController.identifier).
class AnyIdentifier {
 public:
  explicit AnyIdentifier(const IdentifierConfigT<Dynamic>& config) {
    config.validate();
    for_joint_count(config.joints(), [&](auto count) {
      constexpr int N = count;
      auto own = std::make_unique<DnnIdentifierT<N>>(to_fixed<IdentifierConfigT, N>(config));
      ptr_ = own.get();
      own_ = std::move(own);
    });
  }
  // a view: the identifier stays its owner's (Python keeps the owner alive)
  template <int N>
  explicit AnyIdentifier(DnnIdentifierT<N>* borrowed) : ptr_(borrowed) {}

  // the identifier when it is a DnnIdentifierT<N>, else nullptr
  template <int N>
  DnnIdentifierT<N>* get() const noexcept {
    const auto* p = std::get_if<DnnIdentifierT<N>*>(&ptr_);
    return p ? *p : nullptr;
  }
  // f(identifier) for whichever instantiation this holds; f returns one type for every N
  template <class F>
  decltype(auto) visit(F&& f) const {
    return visit_one(ptr_, f);
  }
  Eigen::Index joints() const noexcept {
    return visit([](const auto& x) { return x.joints(); });
  }

 private:
  std::optional<OneOwner<DnnIdentifierT>> own_;  // empty for a view
  OnePointer<DnnIdentifierT> ptr_;
};

// A controller of any instantiation (neurocore.Controller).
class AnyController {
 public:
  virtual ~AnyController() = default;
  // the controller when it is a ControllerT<N>, else nullptr
  template <int N>
  ControllerT<N>* get() const noexcept {
    const auto* p = std::get_if<ControllerT<N>*>(&ptr_);
    return p ? *p : nullptr;
  }
  // f(controller) as the ControllerT<N> it is; f returns one type for every N
  template <class F>
  decltype(auto) visit(F&& f) const {
    return visit_one(ptr_, f);
  }
  Eigen::Index joints() const noexcept {
    return visit([](const auto& c) { return c.joints(); });
  }
  // the controller's own identifier, nullptr for a controller without one
  virtual const AnyIdentifier* identifier() const noexcept { return nullptr; }
  // With the GIL, after a call that ticked the controller: raises what its law raised (a
  // controller written in Python, bind_python_controller.cpp); the built-in ones raise nothing.
  virtual void raise_pending() {}

 protected:
  // what a derived class's constructor sets: its own controller
  template <int N>
  void hold(ControllerT<N>* c) noexcept {
    ptr_ = c;
  }

 private:
  OnePointer<ControllerT> ptr_;
};

// Owns one C<N> of the controller family C, as a concrete AnyController: the derived classes'
// storage (AnyControllerOf, AnyBaseline, AnyPythonController).
template <template <int> class C>
class AnyControllerHolding : public AnyController {
 public:
  // the controller when it is a C<N>, else nullptr
  template <int N>
  C<N>* get_of() const noexcept {
    const auto* p = std::get_if<std::unique_ptr<C<N>>>(&own_);
    return p ? p->get() : nullptr;
  }
  // f(controller) as the C<N> it is
  template <class F>
  decltype(auto) visit_of(F&& f) const {
    return visit_one(own_, f);
  }

 protected:
  template <int N>
  void own(std::unique_ptr<C<N>> c) {
    hold<N>(c.get());
    own_ = std::move(c);
  }

 private:
  OneOwner<C> own_;
};

// The config a controller of fixed size runs with, as a Dynamic value: its fixed-size config
// copied back, so that what Python reads is what was copied in (a field copy_fields missed would
// read as its default); a Dynamic one as it is.
template <class Config, class Fixed>
Config dynamic_config(const Fixed& fixed) {
  if constexpr (std::is_same_v<Fixed, Config>) {
    return fixed;
  } else {
    Config out(count_of<Fixed>);
    copy_fields(out, fixed);
    return out;
  }
}

// Owns a C<N> built from a Dynamic config, N as for_joint_count chooses.
template <template <int> class C>
class AnyControllerOf : public AnyControllerHolding<C> {
 public:
  using Config = typename C<Dynamic>::Config;
  explicit AnyControllerOf(const Config& config) {
    config.validate();  // errors name the fields of the config as given
    for_joint_count(config.joints(), [&](auto count) {
      constexpr int N = count;
      if constexpr (N == Dynamic) {
        this->template own<N>(std::make_unique<C<N>>(config));
      } else {
        typename C<N>::Config fixed;
        copy_fields(fixed, config);
        this->template own<N>(std::make_unique<C<N>>(fixed));
      }
    });
  }
  // the config the controller runs with
  Config config() const {
    return this->visit_of([](const auto& c) { return dynamic_config<Config>(c.config()); });
  }
};

using AnyPD = AnyControllerOf<PDControllerT>;

class AnyHybrid final : public AnyControllerOf<HybridControllerT> {
 public:
  explicit AnyHybrid(const HybridConfigT<Dynamic>& config)
      : AnyControllerOf(config), identifier_(visit_of([](const auto& c) {
          constexpr int N = count_of<decltype(c)>;
          return AnyIdentifier(const_cast<DnnIdentifierT<N>*>(&c.identifier()));
        })) {}
  const AnyIdentifier* identifier() const noexcept override { return &identifier_; }
  Eigen::MatrixXd Pc() const {
    return visit_of([](const auto& c) { return Eigen::MatrixXd(c.Pc()); });
  }

 private:
  AnyIdentifier identifier_;
};

// A reference of any instantiation (neurocore.Reference); immutable once built.
template <int N>
using ConstReferenceT = const ReferenceT<N>;

class AnyReference {
 public:
  virtual ~AnyReference() = default;
  // the reference when it is a ReferenceT<N>, else nullptr
  template <int N>
  const ReferenceT<N>* get() const noexcept {
    const auto* p = std::get_if<const ReferenceT<N>*>(&ptr_);
    return p ? *p : nullptr;
  }
  Eigen::Index joints() const noexcept {
    return visit_one(ptr_, [](const auto& r) { return r.joints(); });
  }
  ReferenceSampleT<Dynamic> sample(double t) const {
    return visit_one(ptr_, [t](const auto& r) {
      return to_dynamic<ReferenceSampleT, count_of<decltype(r)>>(r.sample(t));
    });
  }

 protected:
  template <int N>
  void hold(const ReferenceT<N>* r) noexcept {
    ptr_ = r;
  }

 private:
  OnePointer<ConstReferenceT> ptr_;
};

template <template <int> class R>
class AnyReferenceOf final : public AnyReference {
 public:
  template <int N>
  explicit AnyReferenceOf(R<N> r) {
    auto own = std::make_unique<R<N>>(std::move(r));
    hold<N>(own.get());
    own_ = std::move(own);
  }
  template <class F>
  decltype(auto) visit(F&& f) const {
    return visit_one(own_, f);
  }

 private:
  OneOwner<R> own_;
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
