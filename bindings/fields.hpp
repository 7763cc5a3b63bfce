// Binds a plain config struct from one list of fields: read-write attributes, a keyword
// constructor (unknown names raise TypeError; the struct's validate() runs when it has one),
// __repr__, and pickling, so that every value type behaves the same in Python.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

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

template <class T, class... Members>
py::class_<T> value_type(py::module_& m, const char* name, const char* doc,
                         std::pair<const char*, Members>... fields) {
  py::class_<T> cls(m, name, doc);
  (cls.def_readwrite(fields.first, fields.second), ...);
  auto names = std::make_shared<std::vector<std::string>>(
      std::vector<std::string>{fields.first...});
  std::string type_name = name;

  cls.def(py::init([names, type_name](const py::kwargs& kwargs) {
            py::object obj = py::cast(T{});
            for (auto item : kwargs) {
              const auto key = item.first.cast<std::string>();
              bool known = false;
              for (const auto& n : *names) known = known || n == key;
              if (!known)
                throw py::type_error(type_name + "() got an unexpected keyword argument '" +
                                     key + "'");
              obj.attr(item.first) = item.second;
            }
            T value = obj.cast<T>();
            if constexpr (has_validate<T>::value) value.validate();
            return value;
          }),
          "Keyword construction from field values; the others keep the paper's defaults.");
  cls.def("__repr__", [names, type_name](const py::object& self) {
    std::string out = type_name + "(";
    for (std::size_t i = 0; i < names->size(); ++i) {
      py::object v = self.attr((*names)[i].c_str());
      if (py::isinstance<py::array>(v)) v = v.attr("tolist")();
      out += (i ? ", " : "") + (*names)[i] + "=" + py::repr(v).cast<std::string>();
    }
    return out + ")";
  });
  cls.def("__copy__", [](const T& self) { return T(self); });
  cls.def("__deepcopy__", [](const T& self, const py::dict&) { return T(self); }, py::arg("memo"));
  cls.def(py::pickle(
      [names](const py::object& self) {
        py::dict state;
        for (const auto& n : *names) state[n.c_str()] = self.attr(n.c_str());
        return state;
      },
      [](const py::dict& state) {
        py::object obj = py::cast(T{});
        for (auto item : state) obj.attr(item.first) = item.second;
        return obj.cast<T>();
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
