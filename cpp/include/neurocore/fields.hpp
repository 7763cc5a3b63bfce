// The one list of a config's fields. Every config (and value) struct T that Python sees has
//
//   static constexpr auto fields() {
//     return std::make_tuple(field("kp", &T::kp, "kp of eq. (36): position gain [N m/rad]"), ...);
//   }
//
// in declaration order of the Python API: the name of each field, its member and its docstring
// (its symbol in the paper, its meaning, its shape and its unit; reStructuredText for Sphinx:
// abs(x), never |x|). The bindings make of this list the Python attributes, the keyword
// constructor, equality, repr and pickling (bindings/fields.hpp), and the copy between the
// fixed-size and the Dynamic instantiations of a config template (bindings/either.hpp), so that
// a new field is written in one place. Nothing here is run per tick, and nothing depends on
// pybind11: the docstrings are plain strings.
#pragma once

#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

namespace neurocore {

// One field of T: M T::*member, named name, documented by doc. joint_sized: whether a vector or
// matrix field of a Dynamic T has the joint count's size (false for SlotineLiConfig.Gamma, p x p
// with p the model's parameter count, which T's own validate() checks).
template <class T, class M>
struct Field {
  using Owner = T;
  using Member = M;
  const char* name;
  M T::*member;
  const char* doc;
  bool joint_sized;
};

template <class T, class M>
constexpr Field<T, M> field(const char* name, M T::*member, const char* doc) {
  return {name, member, doc, true};
}
// A field whose size is not the joint count (see Field::joint_sized).
template <class T, class M>
constexpr Field<T, M> any_size_field(const char* name, M T::*member, const char* doc) {
  return {name, member, doc, false};
}

template <class T, class = void>
struct has_fields : std::false_type {};
template <class T>
struct has_fields<T, std::void_t<decltype(T::fields())>> : std::true_type {};

// f(field) for every field of T, in the list's order.
template <class T, class F>
constexpr void for_each_field(F&& f) {
  std::apply([&f](const auto&... each) { (f(each), ...); }, T::fields());
}

namespace detail {
template <class To, class From, std::size_t... I>
void copy_fields(To& to, const From& from, std::index_sequence<I...>) {
  constexpr auto to_fields = To::fields();
  constexpr auto from_fields = From::fields();
  (
      [&] {
        auto& out = to.*(std::get<I>(to_fields).member);
        const auto& in = from.*(std::get<I>(from_fields).member);
        using M = std::decay_t<decltype(out)>;
        if constexpr (has_fields<M>::value)
          copy_fields(out, in,
                      std::make_index_sequence<std::tuple_size_v<decltype(M::fields())>>{});
        else
          out = in;
      }(),
      ...);
}
}  // namespace detail

// Field-by-field copy between two instantiations of one config template (IdentifierConfigT<2>
// from IdentifierConfigT<Dynamic>, ...), whose lists are the same list: nested configs are
// copied the same way. The sizes must agree (a Dynamic value's fields have its joint count,
// which the caller has checked); a Dynamic target already sized is written in place, without
// allocating.
template <class To, class From>
void copy_fields(To& to, const From& from) {
  constexpr std::size_t count = std::tuple_size_v<decltype(To::fields())>;
  static_assert(count == std::tuple_size_v<decltype(From::fields())>,
                "copy_fields: two instantiations of one config have the same fields");
  detail::copy_fields(to, from, std::make_index_sequence<count>{});
}

}  // namespace neurocore
