// Binds a plain config struct from its one list of fields, T::fields() (neurocore/fields.hpp:
// each field's name, member and docstring): read-write attributes, a keyword
// constructor (unknown names raise TypeError; the struct's validate() runs when it has one),
// value equality over every field, __repr__, copies and pickling, so that every value type
// behaves the same in Python. Unpickling builds the value as the keyword constructor does,
// so a pickled state with a bad field raises ValueError on load.
//
// Every field converts what it is given itself, so that errors name the field: numbers refuse
// strings, bools, complex values and arrays; vectors and matrices refuse strings, bool, complex
// and object arrays and masked arrays (TypeError: the mask would be dropped) and wrong shapes
// (ValueError, with the expected size); bools take only True or False. The enum types of the
// fields refuse values that are none of their members. detail::convert is that one checked
// conversion; the free functions (solve_riccati, ...) and RobotArm's arguments use it too.
//
// The same template binds the fixed-size types (ArmParams, ...) and the Dynamic instantiations
// of the joint-count templates: a Dynamic type is constructed with its joint count
// (``HybridConfig(n_joints=2, **fields)``), which its pickle state carries, and each of its vector
// and matrix fields takes n values or n x n, its nested configs n joints (ValueError otherwise,
// naming the field, the expected and the given size).
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "neurocore/fields.hpp"
#include "neurocore/plant.hpp"
#include "neurocore/status.hpp"
#include "neurocore/types.hpp"

namespace neurocore::bind {

namespace py = pybind11;

template <class T, class = void>
struct has_validate : std::false_type {};
template <class T>
struct has_validate<T, std::void_t<decltype(std::declval<const T&>().validate())>>
    : std::true_type {};

namespace detail {
template <int N>
std::integral_constant<int, N> joint_count_of(const ::neurocore::detail::JointCountCheck<N>*);
std::integral_constant<int, 0> joint_count_of(const void*);
}  // namespace detail

// A Dynamic value whose joint count is the size of the vectors it is built from: ArmState,
// the state of every plant, which `ArmState(q=q, qd=qd)` sizes from q (n_joints may be left
// out). An aggregate, so it has no JointCountCheck base to be recognised by.
template <class T>
constexpr bool sized_by_fields_v = std::is_same_v<T, ArmStateT<Dynamic>>;

// The Dynamic instantiations of the joint-count templates (IdentifierConfigT<Dynamic>, ...):
// sized by the joint count given at construction.
template <class T>
constexpr bool is_dynamic_v =
    decltype(detail::joint_count_of(static_cast<T*>(nullptr)))::value == Dynamic ||
    sized_by_fields_v<T>;

template <class T, class = void>
struct has_joints : std::false_type {};
template <class T>
struct has_joints<T, std::void_t<decltype(std::declval<const T&>().joints())>> : std::true_type {};

namespace detail {

// One field of two values: exact element-wise equality (NaN unequal, as for Python floats).
template <class V>
bool field_equal(const V& a, const V& b) {
  if constexpr (std::is_base_of_v<Eigen::MatrixBase<V>, V>) {  // Dynamic sizes may differ
    return a.rows() == b.rows() && a.cols() == b.cols() && (a.array() == b.array()).all();
  } else if constexpr (std::is_arithmetic_v<V> || std::is_enum_v<V>) {
    return a == b;
  } else {  // a nested bound value type: its own __eq__
    return py::cast(a).equal(py::cast(b));
  }
}

inline std::string describe(const py::handle& v) {
  std::string r = py::repr(v).cast<std::string>();
  return r.size() > 60 ? r.substr(0, 57) + "..." : r;
}

// The dtype kind ('f', 'i', 'c', 'U', 'O', ...) and ndim of a NumPy array or scalar; kind 0
// for other objects.
inline std::pair<char, py::ssize_t> numpy_kind(const py::handle& v) {
  const py::module_ np = py::module_::import("numpy");
  if (py::isinstance(v, np.attr("ndarray"))) {
    const py::array a = py::reinterpret_borrow<py::array>(v);
    return {a.dtype().kind(), a.ndim()};
  }
  if (py::isinstance(v, np.attr("generic")))
    return {v.attr("dtype").attr("kind").cast<std::string>()[0], 0};
  return {0, 0};
}

// Integer or floating-point dtypes. Not bool: True where a number is meant is a mistake that
// would otherwise run as 1.0; not complex: the imaginary part would be dropped.
inline bool real_kind(char kind) {
  return kind == 'i' || kind == 'u' || kind == 'f';
}

// A NumPy masked array (or np.ma.masked): reading it as numbers would drop the mask.
inline bool is_masked(const py::handle& v) {
  return py::isinstance(v, py::module_::import("numpy").attr("ma").attr("MaskedArray"));
}

inline bool is_bool(const py::handle& v) {
  const auto [kind, ndim] = numpy_kind(v);
  return PyBool_Check(v.ptr()) || (kind == 'b' && ndim == 0);
}

inline double to_float(const py::handle& v, const std::string& field) {
  const auto [kind, ndim] = numpy_kind(v);
  if (PyUnicode_Check(v.ptr()) || PyBytes_Check(v.ptr()) || PyComplex_Check(v.ptr()) ||
      is_bool(v) || is_masked(v) || (kind && (!real_kind(kind) || ndim > 0)))
    throw py::type_error(field + ": expected a real number, got " + describe(v));
  const double d = PyFloat_AsDouble(v.ptr());
  if (d == -1.0 && PyErr_Occurred()) {
    const bool overflow = PyErr_ExceptionMatches(PyExc_OverflowError);
    PyErr_Clear();
    if (overflow) throw py::value_error(field + ": " + describe(v) + " is too large for a float");
    throw py::type_error(field + ": expected a real number, got " + describe(v));
  }
  return d;
}

template <class I>
I to_integer(const py::handle& v, const std::string& field) {
  if (is_bool(v) || is_masked(v))  // bool is an int to Python; True joints is a mistake
    throw py::type_error(field + ": expected an integer, got " + describe(v));
  PyObject* index = PyNumber_Index(v.ptr());  // ints and NumPy ints; not floats or strings
  if (!index) {
    PyErr_Clear();
    throw py::type_error(field + ": expected an integer, got " + describe(v));
  }
  const auto i = py::reinterpret_steal<py::int_>(index);
  try {
    return i.cast<I>();
  } catch (const py::cast_error&) {
    throw py::value_error(field + ": expected an integer in [" +
                          std::to_string(std::numeric_limits<I>::min()) + ", " +
                          std::to_string(std::numeric_limits<I>::max()) + "], got " + describe(v));
  }
}

inline bool to_bool(const py::handle& v, const std::string& field) {
  const auto [kind, ndim] = numpy_kind(v);
  if (!PyBool_Check(v.ptr()) && !(kind == 'b' && ndim == 0))
    throw py::type_error(field + ": expected True or False, got " + describe(v));
  return PyObject_IsTrue(v.ptr()) == 1;
}

// A vector (R x 1) or matrix from anything NumPy reads as real numbers of that shape. A
// dynamic dimension takes n entries, or any number when n < 0 (a type without a joint count,
// whose validate() checks the size).
template <class M>
M to_matrix(const py::handle& v, const std::string& field, Eigen::Index n) {
  constexpr int R = M::RowsAtCompileTime, C = M::ColsAtCompileTime;
  static_assert(C == 1 || (R > 0 && C > 0) || (R == Dynamic && C == Dynamic),
                "config matrices are fixed-size or n x n");
  const Eigen::Index rows = R > 0 ? R : n, cols = C > 0 ? C : n;  // < 0: any
  const std::string expected =
      C == 1 ? (rows >= 0 ? std::to_string(rows) + " values" : "a vector")
             : (rows >= 0 ? "a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix"
                          : "a matrix");
  if (PyUnicode_Check(v.ptr()) || PyBytes_Check(v.ptr()) || is_masked(v))
    throw py::type_error(field + ": expected " + expected + ", got " + describe(v));
  py::array a;
  try {
    a = py::module_::import("numpy").attr("asarray")(v);
  } catch (const py::error_already_set&) {  // ragged nesting
    throw py::value_error(field + ": expected " + expected + ", got " + describe(v));
  }
  if (!real_kind(a.dtype().kind()))
    throw py::type_error(field + ": expected " + expected + " (real numbers), got " +
                         py::str(a.dtype()).cast<std::string>() + " values " + describe(v));
  const bool fits = C == 1 ? a.ndim() == 1 && (rows < 0 || a.shape(0) == rows)
                           : a.ndim() == 2 && (rows < 0 || a.shape(0) == rows) &&
                                 (cols < 0 || a.shape(1) == cols);
  if (!fits) {
    const std::string got = C == 1 && a.ndim() == 1
                                ? std::to_string(a.shape(0))
                                : "shape " + py::repr(a.attr("shape")).cast<std::string>();
    throw py::value_error(field + ": expected " + expected + ", got " + got);
  }
  const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  M out;
  const auto r_n = static_cast<Eigen::Index>(a.shape(0));
  const auto c_n = C == 1 ? Eigen::Index{1} : static_cast<Eigen::Index>(a.shape(1));
  out.resize(r_n, c_n);  // a no-op for fixed sizes, which match by now
  for (Eigen::Index r = 0; r < r_n; ++r)
    for (Eigen::Index c = 0; c < c_n; ++c) out(r, c) = d.data()[r * c_n + c];
  return out;
}

// The Python type bound to M (py::type::of does not take enums).
template <class M>
py::handle bound_type() {
  return py::type::handle_of(py::cast(M{}));
}

// n: the joint count of the value the field belongs to (< 0: none), which a Dynamic field's
// size and a nested Dynamic config's joint count must equal.
template <class M>
M convert(const py::handle& v, const std::string& field, Eigen::Index n = -1) {
  if constexpr (std::is_base_of_v<Eigen::MatrixBase<M>, M>) {
    return to_matrix<M>(v, field, n);
  } else if constexpr (std::is_same_v<M, bool>) {
    return to_bool(v, field);
  } else if constexpr (std::is_floating_point_v<M>) {
    return static_cast<M>(to_float(v, field));
  } else if constexpr (std::is_integral_v<M>) {
    return to_integer<M>(v, field);
  } else {  // an enum or a nested config
    try {
      M value = v.cast<M>();
      if constexpr (is_dynamic_v<M>) {
        if (n >= 0 && value.joints() != n)
          throw py::value_error(field + ": expected " + std::to_string(n) + " joints, got " +
                                std::to_string(value.joints()));
      }
      return value;
    } catch (const py::cast_error&) {            // not an M
    } catch (const py::reference_cast_error&) {  // None (which pybind11 would take for
    }                                            // "try the next overload")
    const auto type = py::str(bound_type<M>().attr("__name__")).cast<std::string>();
    throw py::type_error(field + ": expected " + type + ", got " + describe(v));
  }
}

template <class E>
struct is_flag_enum : std::false_type {};
template <>
struct is_flag_enum<Status> : std::true_type {};

}  // namespace detail

// py::enum_ constructs any integer (Integrator(7) would run as RK4): this makes the enum type
// E refuse, with ValueError, an integer that is none of its members, or for a flag enum holds
// bits none of its flags has, in construction and in unpickling. Idempotent.
template <class E>
void refuse_unknown_values() {
  static bool done = false;  // one per enum type (template statics are shared by every file)
  if (done) return;
  done = true;
  const py::handle cls = detail::bound_type<E>();
  auto check = [cls](long long v) {
    long long mask = 0;
    bool member = false;
    std::string known;
    for (auto item : py::dict(cls.attr("__members__"))) {
      const auto m = py::reinterpret_borrow<py::object>(item.second).cast<long long>();
      mask |= m;
      member = member || m == v;
      known += (known.empty() ? "" : ", ") + py::str(item.first).cast<std::string>() + " = " +
               std::to_string(m);
    }
    const std::string name = cls.attr("__name__").cast<std::string>();
    if (detail::is_flag_enum<E>::value) {
      if (v < 0 || (v & ~mask) != 0)
        throw py::value_error(name + "(" + std::to_string(v) + "): bits that are no flag of " +
                              name + " (" + known + ")");
    } else if (!member) {
      throw py::value_error(name + "(" + std::to_string(v) + "): not a value of " + name + " (" +
                            known + ")");
    }
  };
  for (const char* method : {"__init__", "__setstate__"}) {
    py::object original = cls.attr(method);
    cls.attr(method) = py::cpp_function(
        [original, check](const py::handle& self, long long value) {
          check(value);
          original(self, value);
        },
        py::name(method), py::is_method(cls), py::arg(method[2] == 'i' ? "value" : "state"));
  }
}

// What a field's setter receives: the Python object as given, converted by convert<M> so that
// errors name the field; its caster only lends M's name to the signature (and the type stubs).
template <class M>
struct FieldValue {
  py::object object;
};

}  // namespace neurocore::bind

namespace pybind11::detail {
template <class M>
struct type_caster<neurocore::bind::FieldValue<M>> {
  PYBIND11_TYPE_CASTER(neurocore::bind::FieldValue<M>, make_caster<M>::name);
  bool load(handle src, bool) {
    value.object = reinterpret_borrow<object>(src);
    return true;
  }
  static handle cast(const neurocore::bind::FieldValue<M>& v, return_value_policy, handle) {
    return v.object.inc_ref();
  }
};
}  // namespace pybind11::detail

namespace neurocore::bind {

// An argument of a bound function, converted as a config field is (detail::convert), so that a
// bool, complex, masked or string argument is refused naming it; "function.argument" is the
// name. FieldValue<M> in the signature keeps M's name in the docstrings and stubs.
template <class M>
M argument(const FieldValue<M>& value, const std::string& name, Eigen::Index n = -1) {
  return detail::convert<M>(value.object, name, n);
}

// The joint count of an object a user builds from Python (Plant(n), PythonController(n)): an
// integer (True refused, as every argument converted here), 1 to kMaxJoints.
inline Eigen::Index joint_count_argument(const FieldValue<std::int64_t>& value,
                                         const std::string& name) {
  const auto n = argument<std::int64_t>(value, name);
  if (n < 1 || n > kMaxJoints)
    throw py::value_error(name + ": expected 1 to " + std::to_string(kMaxJoints) + ", got " +
                          std::to_string(n));
  return static_cast<Eigen::Index>(n);
}

// A pickle state handed to __setstate__ (by pickle, or by anyone): a tuple of `count` parts
// (ValueError naming the layout otherwise), each converted as a field is, so that a bad part
// raises naming it ("SinusoidReference.__setstate__: phase: expected ...") instead of
// pybind11's "Unable to cast ... to C++ type '?'" or reading past the tuple's end.
inline void expect_parts(const py::tuple& state, std::size_t count, const std::string& who,
                         const std::string& layout) {
  if (state.size() != count)
    throw py::value_error(who + ": expected a state " + layout + ", got " +
                          detail::describe(state));
}
template <class M>
M part(const py::tuple& state, std::size_t i, const std::string& who, const char* name) {
  return detail::convert<M>(state[i], who + ": " + name);
}

// pickle's protocols 0 and 1 (and a direct obj.__reduce__()) go through copyreg._reduce_ex,
// which pybind11 types cannot take: the process aborts ("instance allocation failed"). This
// gives every class of module m (not its exceptions) the reduction protocol 2 makes,
// (copyreg.__newobj__, (type,), __getstate__()), for every protocol; a type without a pickle
// state of its own raises TypeError "cannot pickle".
inline void reduce_as_protocol_2(py::module_& m) {
  const py::object newobj = py::module_::import("copyreg").attr("__newobj__");
  const py::object plain = py::module_::import("builtins").attr("object").attr("__getstate__");
  const auto name = m.attr("__name__").cast<std::string>();
  for (auto item : py::reinterpret_borrow<py::dict>(m.attr("__dict__"))) {
    const py::handle cls = item.second;
    if (!PyType_Check(cls.ptr()) ||
        PyType_IsSubtype(reinterpret_cast<PyTypeObject*>(cls.ptr()),
                         reinterpret_cast<PyTypeObject*>(PyExc_BaseException)) ||
        py::str(cls.attr("__module__")).cast<std::string>() != name)
      continue;
    const auto reduce = [newobj, plain](const py::handle& self) -> py::tuple {
      const py::handle type = py::type::handle_of(self);
      const py::object getstate = type.attr("__getstate__");
      if (getstate.is(plain))
        throw py::type_error("cannot pickle '" + type.attr("__name__").cast<std::string>() +
                             "' object");
      return py::make_tuple(newobj, py::make_tuple(type), self.attr("__getstate__")());
    };
    cls.attr("__reduce_ex__") = py::cpp_function(
        [reduce](const py::handle& self, const py::handle&) { return reduce(self); },
        py::name("__reduce_ex__"), py::is_method(cls), py::arg("protocol"));
    cls.attr("__reduce__") = py::cpp_function(reduce, py::name("__reduce__"), py::is_method(cls));
  }
}

// The joint count of a value of T: its joints(), or for a Dynamic type without one
// (ReferenceSample, ControlOutput) the size of its first field, a vector of n; -1 for a type
// that is not Dynamic (its fields have fixed sizes).
template <class T, class First>
Eigen::Index joints_of(const T& self, First T::*first) {
  if constexpr (!is_dynamic_v<T>) {
    return -1;
  } else if constexpr (has_joints<T>::value) {
    return self.joints();
  } else {
    static_assert(std::is_base_of_v<Eigen::MatrixBase<First>, First>,
                  "a Dynamic value type without joints() must have a vector first");
    return (self.*first).rows();
  }
}

// Read-only copies. A built object's config (pd.config, arm.params, ur5.config) is a copy of
// what it was built with: a write to it would change nothing, and a user who wrote one would
// believe the gain or the arm had changed. Such a copy is marked read-only: its setters raise
// AttributeError saying how to change the object instead, and a config nested in it (its
// safety, its identifier) is read-only too; copy.copy() of it is an ordinary, writable value.
// The marks are kept by address while the copy lives (a weak reference drops its mark when it
// dies, before the address can be reused), in each extension module for its own types.
namespace detail {
inline std::unordered_map<PyObject*, std::string>& read_only_marks() {
  static std::unordered_map<PyObject*, std::string> marks;  // the GIL guards it
  return marks;
}
inline const std::string* read_only_note(const py::handle& obj) {
  const auto& marks = read_only_marks();
  const auto it = marks.find(obj.ptr());
  return it == marks.end() ? nullptr : &it->second;
}
}  // namespace detail

// Marks obj (a bound value) read-only; how: what to do instead, e.g. "build a new PDController
// from copy.copy(controller.config) with the change". Returns obj.
inline py::object read_only(py::object obj, const std::string& how) {
  PyObject* key = obj.ptr();
  const bool marked = detail::read_only_marks().count(key) != 0;
  detail::read_only_marks()[key] = how;
  if (!marked)
    py::weakref(obj, py::cpp_function([key](py::handle ref) {
                  detail::read_only_marks().erase(key);
                  ref.dec_ref();  // the weak reference itself, released below
                }))
        .release();
  return obj;
}

// The copy of a built object's config that its property returns: read-only (above).
template <class V>
py::object read_only_copy(const V& value, const std::string& how) {
  return read_only(py::cast(value), how);
}

// A read-write attribute for one entry of T::fields() (neurocore/fields.hpp), with the entry's
// docstring, whose setter converts the value itself (see the top of the file). first: T's first
// field, which joints_of() may need; a Dynamic field takes the joint count's size unless the
// entry is an any_size_field. A nested value type is returned as a view of the field
// (reference_internal), read-only when its owner is.
template <class T, class M, class First>
void def_field(py::class_<T>& cls, const std::string& type_name, const Field<T, M>& entry,
               First T::*first) {
  if constexpr (std::is_enum_v<M>) refuse_unknown_values<M>();
  const char* name = entry.name;
  const char* doc = entry.doc;
  M T::*member = entry.member;
  const bool sized = entry.joint_sized;
  const std::string field = type_name + "." + name;
  auto set = [member, field, first, sized](const py::object& self, const FieldValue<M>& value) {
    if (const std::string* how = detail::read_only_note(self))
      throw py::attribute_error(field + ": this " +
                                py::type::handle_of(self).attr("__name__").cast<std::string>() +
                                " is a read-only copy (writing it would change nothing): " + *how);
    T& t = self.cast<T&>();
    t.*member = detail::convert<M>(value.object, field, sized ? joints_of(t, first) : -1);
  };
  if constexpr (std::is_base_of_v<Eigen::MatrixBase<M>, M> || !std::is_class_v<M>) {
    // numbers and enums are returned by value, vectors and matrices as read-only views (const)
    cls.def_property(
        name, [member](const T& self) -> const M& { return self.*member; }, set,
        py::return_value_policy::reference_internal, doc);
  } else if constexpr (std::is_same_v<M, std::string> ||
                       std::is_same_v<M, std::vector<std::string>>) {
    cls.def_property(
        name, [member](const T& self) -> M { return self.*member; }, set, doc);
  } else {
    cls.def_property(
        name,
        [member](const py::object& self) {
          py::object view = py::cast(&(self.cast<T&>().*member),
                                     py::return_value_policy::reference_internal, self);
          if (const std::string* how = detail::read_only_note(self)) read_only(view, *how);
          return FieldValue<M>{view};
        },
        set, doc);
  }
}

// The value of n joints that the keyword constructor starts from: T(n), the paper's defaults
// sized n, unless a type's bindings specialize it (SimConfig's start at n = 2).
template <class T>
struct Defaults {
  static T make(Eigen::Index n) { return T(n); }
};
template <>
struct Defaults<ArmStateT<Dynamic>> {  // at rest at zero
  static ArmStateT<Dynamic> make(Eigen::Index n) { return {VectorX::Zero(n), VectorX::Zero(n)}; }
};

// Binds T, as the top of the file says, from its one list of fields, T::fields().
template <class T>
py::class_<T> value_type(py::module_& m, const char* name, const char* doc) {
  static_assert(has_fields<T>::value, "a value type lists its fields: static fields()");
  py::class_<T> cls(m, name, doc);
  std::string type_name = name;
  constexpr auto fields = T::fields();
  const auto first = std::get<0>(fields).member;
  auto names = std::make_shared<std::vector<std::string>>();
  for_each_field<T>([&](const auto& entry) {
    def_field(cls, type_name, entry, first);
    names->emplace_back(entry.name);
  });

  // A validated value of n joints (ignored unless T is Dynamic) from field values; what the
  // keyword constructor and unpickling share.
  auto from_fields = [names, type_name](const py::dict& values, const char* context,
                                        Eigen::Index n) {
    py::object obj;
    if constexpr (is_dynamic_v<T>)
      obj = py::cast(Defaults<T>::make(n));
    else
      obj = py::cast(T{});
    for (auto item : values) {
      const auto key = py::str(item.first).cast<std::string>();
      bool known = false;
      for (const auto& name : *names) known = known || name == key;
      if (!known) throw py::type_error(type_name + context + " '" + key + "'");
      obj.attr(item.first) = item.second;
    }
    T value = obj.cast<T>();
    if constexpr (has_validate<T>::value) value.validate();
    return value;
  };
  if constexpr (is_dynamic_v<T>) {
    // the joint count first: every field's size is checked against it as it is set
    auto joint_count = [type_name](const py::handle& n_joints) {
      const auto n = detail::to_integer<Eigen::Index>(n_joints, type_name + ".n_joints");
      if (n < 1)
        throw py::value_error(type_name + ".n_joints: expected at least 1, got " +
                              std::to_string(n));
      return n;
    };
    if constexpr (sized_by_fields_v<T>) {
      // n_joints left out: the size of the first field given as a vector (a value of another
      // shape is refused by its field's setter), or 2, the paper's
      cls.def(py::init([from_fields, joint_count, names, type_name](
                           const FieldValue<std::optional<std::int64_t>>& n_joints,
                           const py::kwargs& kwargs) {
                Eigen::Index n = 2;
                if (!n_joints.object.is_none()) {
                  n = joint_count(n_joints.object);
                } else {
                  for (const auto& name : *names) {
                    if (!kwargs.contains(name.c_str())) continue;
                    const py::object v = kwargs[name.c_str()];
                    if (!PyUnicode_Check(v.ptr()) && !PyBytes_Check(v.ptr()) &&
                        py::len(py::module_::import("numpy").attr("shape")(v)) == 1) {
                      n = static_cast<Eigen::Index>(py::len(v));
                      if (n < 1)
                        throw py::value_error(type_name + "." + name +
                                              ": expected at least 1 value, got 0");
                    }
                    break;
                  }
                }
                if (n > kMaxJoints)  // a plant has at most that many
                  throw py::value_error(type_name + ".n_joints: expected at most kMaxJoints = " +
                                        std::to_string(kMaxJoints) + ", got " + std::to_string(n));
                return from_fields(kwargs, "() got an unexpected keyword argument", n);
              }),
              py::arg("n_joints") = py::none(),
              "Construction from field values by keyword: q and qd of n values each (n_joints, "
              "when given, must agree), or at rest at zero with n_joints joints (2 when neither "
              "is given).");
    } else {
      cls.def(py::init([from_fields, joint_count](const FieldValue<std::int64_t>& n_joints,
                                                  const py::kwargs& kwargs) {
                return from_fields(kwargs, "() got an unexpected keyword argument",
                                   joint_count(n_joints.object));
              }),
              py::arg("n_joints") = 2,
              "Construction with the joint count (the paper's 2 by default) and field values by "
              "keyword; the other fields keep the paper's defaults, sized n_joints.");
    }
    cls.def(py::pickle(
        [names](const py::object& self) {
          py::dict state;
          state["n_joints"] = self.attr("n_joints");
          for (const auto& n : *names) state[n.c_str()] = self.attr(n.c_str());
          return state;
        },
        [from_fields, joint_count, type_name](const py::dict& state) {
          if (!state.contains("n_joints"))
            throw py::type_error(type_name + " pickle state has no n_joints");
          py::dict fields;
          for (auto item : state)
            if (py::str(item.first).cast<std::string>() != "n_joints")
              fields[item.first] = item.second;
          return from_fields(fields, " pickle state has an unknown field",
                             joint_count(state["n_joints"]));
        }));
  } else {
    cls.def(py::init([from_fields](const py::kwargs& kwargs) {
              return from_fields(kwargs, "() got an unexpected keyword argument", 0);
            }),
            "Keyword construction from field values; the others keep the paper's defaults.");
    cls.def(py::pickle(
        [names](const py::object& self) {
          py::dict state;
          for (const auto& n : *names) state[n.c_str()] = self.attr(n.c_str());
          return state;
        },
        [from_fields](const py::dict& state) {
          return from_fields(state, " pickle state has an unknown field", 0);
        }));
  }
  if constexpr (has_joints<T>::value || is_dynamic_v<T>)
    cls.def_property_readonly(
        "n_joints",
        [first](const T& self) {
          if constexpr (has_joints<T>::value)
            return static_cast<std::int64_t>(self.joints());
          else
            return static_cast<std::int64_t>(joints_of(self, first));
        },
        "The joint count every vector (n,) and matrix (n, n) field has.");

  auto equal = [](const T& a, const T& b) {
    bool same = true;
    for_each_field<T>([&](const auto& entry) {
      same = same && detail::field_equal(a.*(entry.member), b.*(entry.member));
    });
    return same;
  };
  // is_operator: another type gives NotImplemented, so that Python falls back to False
  cls.def(
      "__eq__", [equal](const T& a, const T& b) { return equal(a, b); }, py::is_operator());
  cls.def(
      "__ne__", [equal](const T& a, const T& b) { return !equal(a, b); }, py::is_operator());
  cls.attr("__hash__") = py::none();  // mutable: equal values may not stay equal

  cls.def("__repr__", [names, type_name](const py::object& self) {
    std::string out = type_name + "(";
    if constexpr (is_dynamic_v<T>)
      out += "n_joints=" + py::repr(self.attr("n_joints")).cast<std::string>() + ", ";
    for (std::size_t i = 0; i < names->size(); ++i) {
      py::object v = self.attr((*names)[i].c_str());
      if (py::isinstance<py::array>(v)) v = v.attr("tolist")();
      out += (i ? ", " : "") + (*names)[i] + "=" + py::repr(v).cast<std::string>();
    }
    return out + ")";
  });
  // C++ copies: nested configs are members, so a copy never shares them
  cls.def("__copy__", [](const T& self) { return T(self); });
  cls.def(
      "__deepcopy__", [](const T& self, const py::dict&) { return T(self); }, py::arg("memo"));
  if constexpr (has_validate<T>::value)
    cls.def("validate", &T::validate, "Raises ValueError naming the first bad field.");
  return cls;
}

}  // namespace neurocore::bind
