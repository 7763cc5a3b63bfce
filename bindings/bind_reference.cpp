#include <memory>

#include "fields.hpp"
#include "joints.hpp"
#include "neurocore/reference.hpp"

namespace neurocore::bind {

namespace {
// References are immutable values: equal when their parameters are, hashable by them.
template <int N>
bool same(const Vector<N>& a, const Vector<N>& b) {
  return a.size() == b.size() && (a.array() == b.array()).all();
}
template <int N>
py::tuple floats(const Vector<N>& v) {
  py::tuple t(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) t[i] = v[i];
  return t;
}

template <class R, class Base, class Equal, class Key>
void value_semantics(py::class_<R, Base, std::shared_ptr<R>>& cls, Equal equal, Key key) {
  cls.def(
      "__eq__", [equal](const R& a, const R& b) { return equal(a, b); }, py::is_operator());
  cls.def(
      "__ne__", [equal](const R& a, const R& b) { return !equal(a, b); }, py::is_operator());
  cls.def("__hash__", [key](const R& r) { return py::hash(key(r)); });
}
}  // namespace

template <int N>
void bind_reference(py::module_& m) {
  using Vec = Vector<N>;
  using Sample = ReferenceSampleT<N>;
  using Reference = ReferenceT<N>;
  using Sinusoid = SinusoidReferenceT<N>;
  using Constant = ConstantReferenceT<N>;
  using Sampled = SampledReferenceT<N>;

  value_type<Sample>(m, "ReferenceSample",
                     sized_doc<N>("q*, q*', q*'' at one time: q, qd, qdd, each (2,).").c_str(),
                     field("q", &Sample::q), field("qd", &Sample::qd), field("qdd", &Sample::qdd));

  py::class_<Reference, std::shared_ptr<Reference>>(m, "Reference", "A reference trajectory.")
      .def("sample", &Reference::sample, py::arg("t"), "q*, q*', q*'' at time t [s].")
      .def_property_readonly(
          "n_joints", [](const Reference& r) { return static_cast<std::int64_t>(r.joints()); });

  py::class_<Sinusoid, Reference, std::shared_ptr<Sinusoid>> sinusoid(
      m, "SinusoidReference", "q*_i = offset_i + amplitude_i sin(frequency_i t + phase_i).");
  sinusoid
      .def(py::init<const Vec&, const Vec&, const Vec&, const Vec&>(), py::arg("amplitude"),
           py::arg("frequency"), py::arg("phase"), py::arg("offset"))
      .def_static("paper", &Sinusoid::paper,
                  N == Dynamic ? "The paper's q* = (sin t, cos t), two joints."
                               : "The paper's q* = (sin t, cos t).")
      .def_property_readonly("amplitude", &Sinusoid::amplitude)
      .def_property_readonly("frequency", &Sinusoid::frequency)
      .def_property_readonly("phase", &Sinusoid::phase)
      .def_property_readonly("offset", &Sinusoid::offset)
      .def(py::pickle(
          [](const Sinusoid& r) {
            return py::make_tuple(r.amplitude(), r.frequency(), r.phase(), r.offset());
          },
          [](const py::tuple& s) {
            return Sinusoid(s[0].cast<Vec>(), s[1].cast<Vec>(), s[2].cast<Vec>(), s[3].cast<Vec>());
          }))
      .def("__repr__", [](const Sinusoid& r) {
        auto f = [](const Vec& v) {
          std::string out = "[";
          for (Eigen::Index i = 0; i < v.size(); ++i)
            out += (i ? ", " : "") + py::repr(py::float_(v[i])).cast<std::string>();
          return out + "]";
        };
        return "SinusoidReference(amplitude=" + f(r.amplitude()) +
               ", frequency=" + f(r.frequency()) + ", phase=" + f(r.phase()) +
               ", offset=" + f(r.offset()) + ")";
      });
  value_semantics(
      sinusoid,
      [](const Sinusoid& a, const Sinusoid& b) {
        return same<N>(a.amplitude(), b.amplitude()) && same<N>(a.frequency(), b.frequency()) &&
               same<N>(a.phase(), b.phase()) && same<N>(a.offset(), b.offset());
      },
      [](const Sinusoid& r) {
        return py::make_tuple(floats<N>(r.amplitude()), floats<N>(r.frequency()),
                              floats<N>(r.phase()), floats<N>(r.offset()));
      });

  py::class_<Constant, Reference, std::shared_ptr<Constant>> constant(
      m, "ConstantReference", sized_doc<N>("A set point q* (2,).").c_str());
  constant.def(py::init<const Vec&>(), py::arg("q"))
      .def_property_readonly("value", &Constant::value)
      .def(py::pickle([](const Constant& r) { return py::make_tuple(r.value()); },
                      [](const py::tuple& s) { return Constant(s[0].cast<Vec>()); }))
      .def("__repr__", [](const Constant& r) {
        std::string out = "ConstantReference(q=[";
        for (Eigen::Index i = 0; i < r.value().size(); ++i)
          out += (i ? ", " : "") + std::to_string(r.value()[i]);
        return out + "])";
      });
  value_semantics(
      constant, [](const Constant& a, const Constant& b) { return same<N>(a.value(), b.value()); },
      [](const Constant& r) { return floats<N>(r.value()); });

  using RowMat = Eigen::Matrix<double, Eigen::Dynamic, N, Eigen::RowMajor>;
  auto make_sampled = [](const Eigen::VectorXd& t, const RowMat& q) {
    std::vector<Vec> rows(static_cast<std::size_t>(q.rows()));
    for (Eigen::Index i = 0; i < q.rows(); ++i) rows[i] = q.row(i).transpose();
    return Sampled(std::vector<double>(t.data(), t.data() + t.size()), std::move(rows));
  };
  py::class_<Sampled, Reference, std::shared_ptr<Sampled>> sampled(
      m, "SampledReference",
      sized_doc<N>("Trajectory from samples t (N,) strictly increasing and q (N, 2), "
                   "interpolated by a natural cubic spline; holds the end values outside "
                   "[t[0], t[-1]].")
          .c_str());
  sampled.def(py::init(make_sampled), py::arg("t"), py::arg("q"))
      .def_property_readonly("times",
                             [](const Sampled& r) {
                               return Eigen::Map<const Eigen::VectorXd>(
                                   r.times().data(), static_cast<Eigen::Index>(r.times().size()));
                             })
      .def_property_readonly("values",
                             [](const Sampled& r) {
                               RowMat q(r.values().size(), r.joints());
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
      .def("__repr__", [](const Sampled& r) {
        return "SampledReference(" + std::to_string(r.times().size()) + " samples, t in [" +
               std::to_string(r.times().front()) + ", " + std::to_string(r.times().back()) + "])";
      });
  value_semantics(
      sampled,
      [](const Sampled& a, const Sampled& b) {
        if (a.times() != b.times() || a.values().size() != b.values().size()) return false;
        for (std::size_t i = 0; i < a.values().size(); ++i)
          if (!same<N>(a.values()[i], b.values()[i])) return false;
        return true;
      },
      [](const Sampled& r) {  // the ends: equal references hash alike, cheaply
        return py::make_tuple(r.times().size(), r.times().front(), r.times().back(),
                              floats<N>(r.values().front()), floats<N>(r.values().back()));
      });
}

template void bind_reference<2>(py::module_&);
template void bind_reference<Dynamic>(py::module_&);

}  // namespace neurocore::bind
