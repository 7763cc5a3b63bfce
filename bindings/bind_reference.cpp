#include <memory>

#include "fields.hpp"
#include "neurocore/reference.hpp"

namespace neurocore::bind {

namespace {
// References are immutable values: equal when their parameters are, hashable by them.
bool same(const Vector2& a, const Vector2& b) {
  return (a.array() == b.array()).all();
}
py::tuple floats(const Vector2& v) {
  return py::make_tuple(v[0], v[1]);
}

template <class R, class Equal, class Key>
void value_semantics(py::class_<R, Reference, std::shared_ptr<R>>& cls, Equal equal, Key key) {
  cls.def(
      "__eq__", [equal](const R& a, const R& b) { return equal(a, b); }, py::is_operator());
  cls.def(
      "__ne__", [equal](const R& a, const R& b) { return !equal(a, b); }, py::is_operator());
  cls.def("__hash__", [key](const R& r) { return py::hash(key(r)); });
}
}  // namespace

void bind_reference(py::module_& m) {
  value_type<ReferenceSample>(m, "ReferenceSample",
                              "q*, q*', q*'' at one time: q, qd, qdd, each (2,).",
                              field("q", &ReferenceSample::q), field("qd", &ReferenceSample::qd),
                              field("qdd", &ReferenceSample::qdd));

  py::class_<Reference, std::shared_ptr<Reference>>(m, "Reference", "A reference trajectory.")
      .def("sample", &Reference::sample, py::arg("t"), "q*, q*', q*'' at time t [s].");

  py::class_<SinusoidReference, Reference, std::shared_ptr<SinusoidReference>> sinusoid(
      m, "SinusoidReference", "q*_i = offset_i + amplitude_i sin(frequency_i t + phase_i).");
  sinusoid
      .def(py::init<const Vector2&, const Vector2&, const Vector2&, const Vector2&>(),
           py::arg("amplitude"), py::arg("frequency"), py::arg("phase"), py::arg("offset"))
      .def_static("paper", &SinusoidReference::paper, "The paper's q* = (sin t, cos t).")
      .def_property_readonly("amplitude", &SinusoidReference::amplitude)
      .def_property_readonly("frequency", &SinusoidReference::frequency)
      .def_property_readonly("phase", &SinusoidReference::phase)
      .def_property_readonly("offset", &SinusoidReference::offset)
      .def(py::pickle(
          [](const SinusoidReference& r) {
            return py::make_tuple(r.amplitude(), r.frequency(), r.phase(), r.offset());
          },
          [](const py::tuple& s) {
            return SinusoidReference(s[0].cast<Vector2>(), s[1].cast<Vector2>(),
                                     s[2].cast<Vector2>(), s[3].cast<Vector2>());
          }))
      .def("__repr__", [](const SinusoidReference& r) {
        auto f = [](const Vector2& v) {
          return "[" + py::repr(py::float_(v[0])).cast<std::string>() + ", " +
                 py::repr(py::float_(v[1])).cast<std::string>() + "]";
        };
        return "SinusoidReference(amplitude=" + f(r.amplitude()) +
               ", frequency=" + f(r.frequency()) + ", phase=" + f(r.phase()) +
               ", offset=" + f(r.offset()) + ")";
      });
  document_fields(sinusoid, "SinusoidReference");
  value_semantics(
      sinusoid,
      [](const SinusoidReference& a, const SinusoidReference& b) {
        return same(a.amplitude(), b.amplitude()) && same(a.frequency(), b.frequency()) &&
               same(a.phase(), b.phase()) && same(a.offset(), b.offset());
      },
      [](const SinusoidReference& r) {
        return py::make_tuple(floats(r.amplitude()), floats(r.frequency()), floats(r.phase()),
                              floats(r.offset()));
      });

  py::class_<ConstantReference, Reference, std::shared_ptr<ConstantReference>> constant(
      m, "ConstantReference", "A set point q* (2,).");
  constant.def(py::init<const Vector2&>(), py::arg("q"))
      .def_property_readonly("value", &ConstantReference::value)
      .def(py::pickle([](const ConstantReference& r) { return py::make_tuple(r.value()); },
                      [](const py::tuple& s) { return ConstantReference(s[0].cast<Vector2>()); }))
      .def("__repr__", [](const ConstantReference& r) {
        return "ConstantReference(q=[" + std::to_string(r.value()[0]) + ", " +
               std::to_string(r.value()[1]) + "])";
      });
  document_fields(constant, "ConstantReference");
  value_semantics(
      constant,
      [](const ConstantReference& a, const ConstantReference& b) {
        return same(a.value(), b.value());
      },
      [](const ConstantReference& r) { return floats(r.value()); });

  using RowMat = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
  auto make_sampled = [](const Eigen::VectorXd& t, const RowMat& q) {
    std::vector<Vector2> rows(static_cast<std::size_t>(q.rows()));
    for (Eigen::Index i = 0; i < q.rows(); ++i) rows[i] = q.row(i).transpose();
    return SampledReference(std::vector<double>(t.data(), t.data() + t.size()), std::move(rows));
  };
  py::class_<SampledReference, Reference, std::shared_ptr<SampledReference>> sampled(
      m, "SampledReference",
      "Trajectory from samples t (N,) strictly increasing and q (N, 2), interpolated by a "
      "natural cubic spline; holds the end values outside [t[0], t[-1]].");
  sampled.def(py::init(make_sampled), py::arg("t"), py::arg("q"))
      .def_property_readonly("times",
                             [](const SampledReference& r) {
                               return Eigen::Map<const Eigen::VectorXd>(
                                   r.times().data(), static_cast<Eigen::Index>(r.times().size()));
                             })
      .def_property_readonly("values",
                             [](const SampledReference& r) {
                               RowMat q(r.values().size(), 2);
                               for (std::size_t i = 0; i < r.values().size(); ++i)
                                 q.row(i) = r.values()[i].transpose();
                               return q;
                             })
      .def(py::pickle(
          [](const py::object& self) {
            return py::make_tuple(py::object(self.attr("times")), py::object(self.attr("values")));
          },
          [make_sampled](const py::tuple& s) {
            return make_sampled(s[0].cast<Eigen::VectorXd>(), s[1].cast<RowMat>());
          }))
      .def("__repr__", [](const SampledReference& r) {
        return "SampledReference(" + std::to_string(r.times().size()) + " samples, t in [" +
               std::to_string(r.times().front()) + ", " + std::to_string(r.times().back()) + "])";
      });
  document_fields(sampled, "SampledReference");
  value_semantics(
      sampled,
      [](const SampledReference& a, const SampledReference& b) {
        if (a.times() != b.times() || a.values().size() != b.values().size()) return false;
        for (std::size_t i = 0; i < a.values().size(); ++i)
          if (!same(a.values()[i], b.values()[i])) return false;
        return true;
      },
      [](const SampledReference& r) {  // the ends: equal references hash alike, cheaply
        return py::make_tuple(r.times().size(), r.times().front(), r.times().back(),
                              floats(r.values().front()), floats(r.values().back()));
      });
}

}  // namespace neurocore::bind
