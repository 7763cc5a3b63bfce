// Binds a plain config struct from one list of fields: read-write attributes, a keyword
// constructor (unknown names raise TypeError; the struct's validate() runs when it has one),
// value equality over every field, __repr__, copies and pickling, so that every value type
// behaves the same in Python. Unpickling builds the value as the keyword constructor does,
// so a pickled state with a bad field raises ValueError on load.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace neurocore::bind {

namespace py = pybind11;

template <class T, class = void>
struct has_validate : std::false_type {};
template <class T>
struct has_validate<T, std::void_t<decltype(std::declval<const T&>().validate())>>
    : std::true_type {};

namespace detail {

// One field of two values: exact element-wise equality (NaN unequal, as for Python floats).
template <class V>
bool field_equal(const V& a, const V& b) {
  if constexpr (std::is_base_of_v<Eigen::MatrixBase<V>, V>) {
    return (a.array() == b.array()).all();
  } else if constexpr (std::is_arithmetic_v<V> || std::is_enum_v<V>) {
    return a == b;
  } else {  // a nested bound value type: its own __eq__
    return py::cast(a).equal(py::cast(b));
  }
}

}  // namespace detail

template <class T, class... Members>
py::class_<T> value_type(py::module_& m, const char* name, const char* doc,
                         std::pair<const char*, Members>... fields) {
  py::class_<T> cls(m, name, doc);
  (cls.def_readwrite(fields.first, fields.second), ...);
  auto names = std::make_shared<std::vector<std::string>>(
      std::vector<std::string>{fields.first...});
  std::string type_name = name;

  // A validated value from field values; what the keyword constructor and unpickling share.
  auto from_fields = [names, type_name](const py::dict& values, const char* context) {
    py::object obj = py::cast(T{});
    for (auto item : values) {
      const auto key = py::str(item.first).cast<std::string>();
      bool known = false;
      for (const auto& n : *names) known = known || n == key;
      if (!known) throw py::type_error(type_name + context + " '" + key + "'");
      obj.attr(item.first) = item.second;
    }
    T value = obj.cast<T>();
    if constexpr (has_validate<T>::value) value.validate();
    return value;
  };
  cls.def(py::init([from_fields](const py::kwargs& kwargs) {
            return from_fields(kwargs, "() got an unexpected keyword argument");
          }),
          "Keyword construction from field values; the others keep the paper's defaults.");

  auto equal = [fields...](const T& a, const T& b) {
    return (detail::field_equal(a.*(fields.second), b.*(fields.second)) && ...);
  };
  // is_operator: another type gives NotImplemented, so that Python falls back to False
  cls.def("__eq__", [equal](const T& a, const T& b) { return equal(a, b); }, py::is_operator());
  cls.def("__ne__", [equal](const T& a, const T& b) { return !equal(a, b); }, py::is_operator());
  cls.attr("__hash__") = py::none();  // mutable: equal values may not stay equal

  cls.def("__repr__", [names, type_name](const py::object& self) {
    std::string out = type_name + "(";
    for (std::size_t i = 0; i < names->size(); ++i) {
      py::object v = self.attr((*names)[i].c_str());
      if (py::isinstance<py::array>(v)) v = v.attr("tolist")();
      out += (i ? ", " : "") + (*names)[i] + "=" + py::repr(v).cast<std::string>();
    }
    return out + ")";
  });
  // C++ copies: nested configs are members, so a copy never shares them
  cls.def("__copy__", [](const T& self) { return T(self); });
  cls.def("__deepcopy__", [](const T& self, const py::dict&) { return T(self); }, py::arg("memo"));
  cls.def(py::pickle(
      [names](const py::object& self) {
        py::dict state;
        for (const auto& n : *names) state[n.c_str()] = self.attr(n.c_str());
        return state;
      },
      [from_fields](const py::dict& state) {
        return from_fields(state, " pickle state has an unknown field");
      }));
  if constexpr (has_validate<T>::value)
    cls.def("validate", &T::validate, "Raises ValueError naming the first bad field.");
  return cls;
}

template <class T, class M>
std::pair<const char*, M T::*> field(const char* name, M T::*member) {
  return {name, member};
}

}  // namespace neurocore::bind
