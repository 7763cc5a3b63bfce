#include <array>
#include <memory>

#include "either.hpp"
#include "fields.hpp"
#include "joints.hpp"
#include "neurocore/reference.hpp"

namespace neurocore::bind {

namespace {
using Vec = Eigen::VectorXd;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// References are immutable values: equal when their parameters are, hashable by them.
bool same(const Vec& a, const Vec& b) {
  return a.size() == b.size() && (a.array() == b.array()).all();
}
py::tuple floats(const Vec& v) {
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

using Sinusoid = AnyReferenceOf<SinusoidReferenceT>;
using Constant = AnyReferenceOf<ConstantReferenceT>;
using Sampled = AnyReferenceOf<SampledReferenceT>;
using PointToPoint = AnyReferenceOf<PointToPointReferenceT>;

// The fixed-size reference of a fixed joint count (2, 6, 7) when every vector has that many
// values, the Dynamic one otherwise (which refuses sizes that disagree): for_joint_count.
Sinusoid make_sinusoid(const Vec& amplitude, const Vec& frequency, const Vec& phase,
                       const Vec& offset) {
  const Eigen::Index n = amplitude.size();
  const bool agree = frequency.size() == n && phase.size() == n && offset.size() == n;
  return for_joint_count(agree ? n : -1, [&](auto count) {
    constexpr int N = count;
    using V = Vector<N>;
    return Sinusoid(SinusoidReferenceT<N>(V(amplitude), V(frequency), V(phase), V(offset)));
  });
}
Constant make_constant(const Vec& q) {
  return for_joint_count(q.size(), [&](auto count) {
    constexpr int N = count;
    return Constant(ConstantReferenceT<N>(Vector<N>(q)));
  });
}
Sampled make_sampled(const Vec& t, const RowMat& q) {
  std::vector<double> times(t.data(), t.data() + t.size());
  return for_joint_count(q.cols(), [&](auto count) {
    constexpr int N = count;
    std::vector<Vector<N>> rows(static_cast<std::size_t>(q.rows()));
    for (Eigen::Index i = 0; i < q.rows(); ++i) rows[i] = q.row(i).transpose();
    return Sampled(SampledReferenceT<N>(std::move(times), std::move(rows)));
  });
}
PointToPoint make_point_to_point(const Vec& start, const Vec& goal, double move_time,
                                 double hold_time) {
  const Eigen::Index n = start.size();
  return for_joint_count(goal.size() == n ? n : -1, [&](auto count) {
    constexpr int N = count;
    using V = Vector<N>;
    return PointToPoint(PointToPointReferenceT<N>(V(start), V(goal), move_time, hold_time));
  });
}
}  // namespace

void bind_reference(py::module_& m) {
  using Sample = ReferenceSampleT<Dynamic>;

  value_type<Sample>(m, "ReferenceSample", "q*, q*', q*'' at one time: q, qd, qdd, each (n,).");

  py::class_<AnyReference, std::shared_ptr<AnyReference>>(m, "Reference",
                                                          "A reference trajectory of n joints.")
      .def("sample", &AnyReference::sample, py::arg("t"), "q*, q*', q*'' at time t [s].")
      .def_property_readonly(
          "n_joints", [](const AnyReference& r) { return static_cast<std::int64_t>(r.joints()); });

  auto vec = [](auto get) {
    return
        [get](const Sinusoid& r) { return r.visit([get](const auto& x) { return Vec(get(x)); }); };
  };
  py::class_<Sinusoid, AnyReference, std::shared_ptr<Sinusoid>> sinusoid(
      m, "SinusoidReference", "q*_i = offset_i + amplitude_i sin(frequency_i t + phase_i).");
  sinusoid
      .def(py::init(&make_sinusoid), py::arg("amplitude"), py::arg("frequency"), py::arg("phase"),
           py::arg("offset"))
      .def_static(
          "paper", [] { return Sinusoid(SinusoidReferenceT<2>::paper()); },
          "The paper's q* = (sin t, cos t), two joints.")
      .def_property_readonly(
          "amplitude", vec([](const auto& x) { return x.amplitude(); }),
          "amplitude_i of q*_i = offset_i + amplitude_i sin(frequency_i t + phase_i), (n,) [rad]")
      .def_property_readonly(
          "frequency", vec([](const auto& x) { return x.frequency(); }),
          "frequency_i: the angular frequency ω_i of sin(ω_i t + phase_i), ω = 2π f, (n,) [rad/s]")
      .def_property_readonly("phase", vec([](const auto& x) { return x.phase(); }),
                             "phase_i of sin(frequency_i t + phase_i), (n,) [rad]")
      .def_property_readonly("offset", vec([](const auto& x) { return x.offset(); }),
                             "offset_i: the centre of q*_i, (n,) [rad]")
      .def(py::pickle(
          [](const py::object& self) {
            return py::make_tuple(self.attr("amplitude"), self.attr("frequency"),
                                  self.attr("phase"), self.attr("offset"));
          },
          [](const py::tuple& s) {
            const char* who = "SinusoidReference.__setstate__";
            expect_parts(s, 4, who, "(amplitude, frequency, phase, offset)");
            return make_sinusoid(part<Vec>(s, 0, who, "amplitude"),
                                 part<Vec>(s, 1, who, "frequency"), part<Vec>(s, 2, who, "phase"),
                                 part<Vec>(s, 3, who, "offset"));
          }))
      .def("__repr__", [](const py::object& self) {
        auto f = [&self](const char* name) {
          const Vec v = self.attr(name).cast<Vec>();
          std::string out = "[";
          for (Eigen::Index i = 0; i < v.size(); ++i)
            out += (i ? ", " : "") + py::repr(py::float_(v[i])).cast<std::string>();
          return out + "]";
        };
        return "SinusoidReference(amplitude=" + f("amplitude") + ", frequency=" + f("frequency") +
               ", phase=" + f("phase") + ", offset=" + f("offset") + ")";
      });
  auto params = [](const Sinusoid& r) {
    return r.visit([](const auto& x) {
      return std::array<Vec, 4>{x.amplitude(), x.frequency(), x.phase(), x.offset()};
    });
  };
  value_semantics(
      sinusoid,
      [params](const Sinusoid& a, const Sinusoid& b) {
        const auto x = params(a), y = params(b);
        return same(x[0], y[0]) && same(x[1], y[1]) && same(x[2], y[2]) && same(x[3], y[3]);
      },
      [params](const Sinusoid& r) {
        const auto x = params(r);
        return py::make_tuple(floats(x[0]), floats(x[1]), floats(x[2]), floats(x[3]));
      });

  auto value_of = [](const Constant& r) {
    return r.visit([](const auto& x) { return Vec(x.value()); });
  };
  py::class_<Constant, AnyReference, std::shared_ptr<Constant>> constant(m, "ConstantReference",
                                                                         "A set point q* (n,).");
  constant.def(py::init(&make_constant), py::arg("q"))
      .def_property_readonly("value", value_of, "q*: the set point, (n,) [rad]")
      .def(py::pickle([value_of](const Constant& r) { return py::make_tuple(value_of(r)); },
                      [](const py::tuple& s) {
                        const char* who = "ConstantReference.__setstate__";
                        expect_parts(s, 1, who, "(q,)");
                        return make_constant(part<Vec>(s, 0, who, "q"));
                      }))
      .def("__repr__", [value_of](const Constant& r) {
        const Vec v = value_of(r);
        std::string out = "ConstantReference(q=[";
        for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + std::to_string(v[i]);
        return out + "])";
      });
  value_semantics(
      constant,
      [value_of](const Constant& a, const Constant& b) { return same(value_of(a), value_of(b)); },
      [value_of](const Constant& r) { return floats(value_of(r)); });

  auto times_of = [](const Sampled& r) { return r.visit([](const auto& x) { return x.times(); }); };
  auto values_of = [](const Sampled& r) {
    return r.visit([](const auto& x) {
      RowMat q(x.values().size(), x.joints());
      for (std::size_t i = 0; i < x.values().size(); ++i) q.row(i) = x.values()[i].transpose();
      return q;
    });
  };
  py::class_<Sampled, AnyReference, std::shared_ptr<Sampled>> sampled(
      m, "SampledReference",
      "Trajectory from samples t (N,) strictly increasing and q (N, n), interpolated by a "
      "natural cubic spline; holds the end values outside [t[0], t[-1]].");
  sampled.def(py::init(&make_sampled), py::arg("t"), py::arg("q"))
      .def_property_readonly(
          "times",
          [times_of](const Sampled& r) {
            const std::vector<double> t = times_of(r);
            return Vec(Eigen::Map<const Vec>(t.data(), static_cast<Eigen::Index>(t.size())));
          },
          "the sample times t, strictly increasing, (N,) [s]")
      .def_property_readonly("values", values_of, "q* at the sample times, (N, n) [rad]")
      .def(py::pickle(
          [](const py::object& self) {
            return py::make_tuple(py::object(self.attr("times")), py::object(self.attr("values")));
          },
          [](const py::tuple& s) {
            const char* who = "SampledReference.__setstate__";
            expect_parts(s, 2, who, "(t, q)");
            return make_sampled(part<Vec>(s, 0, who, "t"), part<RowMat>(s, 1, who, "q"));
          }))
      .def("__repr__", [times_of](const Sampled& r) {
        const std::vector<double> t = times_of(r);
        return "SampledReference(" + std::to_string(t.size()) + " samples, t in [" +
               std::to_string(t.front()) + ", " + std::to_string(t.back()) + "])";
      });
  value_semantics(
      sampled,
      [times_of, values_of](const Sampled& a, const Sampled& b) {
        if (times_of(a) != times_of(b)) return false;
        const RowMat x = values_of(a), y = values_of(b);
        return x.rows() == y.rows() && x.cols() == y.cols() && (x.array() == y.array()).all();
      },
      [times_of, values_of](const Sampled& r) {  // the ends: equal references hash alike
        const std::vector<double> t = times_of(r);
        const RowMat q = values_of(r);
        return py::make_tuple(t.size(), t.front(), t.back(), floats(q.row(0).transpose()),
                              floats(q.row(q.rows() - 1).transpose()));
      });
  auto p2p = [](const PointToPoint& r) {
    return r.visit([](const auto& x) {
      return std::make_tuple(Vec(x.start()), Vec(x.goal()), x.move_time(), x.hold_time());
    });
  };
  py::class_<PointToPoint, AnyReference, std::shared_ptr<PointToPoint>> point_to_point(
      m, "PointToPointReference",
      "A move from start to goal (each (n,)) in move_time [s] by the minimum-jerk profile "
      "q* = start + (goal - start) s(t / move_time), s(τ) = 10 τ³ - 15 τ⁴ + 6 τ⁵ (at rest at "
      "both ends), a hold of hold_time [s] at goal, the move back and a hold at start, repeated "
      "every 2 (move_time + hold_time); start before t = 0.");
  point_to_point
      .def(py::init(&make_point_to_point), py::arg("start"), py::arg("goal"), py::arg("move_time"),
           py::arg("hold_time") = 0.0)
      .def_property_readonly(
          "start", [p2p](const PointToPoint& r) { return std::get<0>(p2p(r)); },
          "where every move begins and the back move ends, (n,) [rad]")
      .def_property_readonly(
          "goal", [p2p](const PointToPoint& r) { return std::get<1>(p2p(r)); },
          "where the move goes, (n,) [rad]")
      .def_property_readonly(
          "move_time", [p2p](const PointToPoint& r) { return std::get<2>(p2p(r)); },
          "the duration of one move [s]")
      .def_property_readonly(
          "hold_time", [p2p](const PointToPoint& r) { return std::get<3>(p2p(r)); },
          "the rest at each end between moves [s]")
      .def(py::pickle(
          [p2p](const PointToPoint& r) {
            const auto [start, goal, move, hold] = p2p(r);
            return py::make_tuple(start, goal, move, hold);
          },
          [](const py::tuple& s) {
            const char* who = "PointToPointReference.__setstate__";
            expect_parts(s, 4, who, "(start, goal, move_time, hold_time)");
            return make_point_to_point(part<Vec>(s, 0, who, "start"), part<Vec>(s, 1, who, "goal"),
                                       part<double>(s, 2, who, "move_time"),
                                       part<double>(s, 3, who, "hold_time"));
          }))
      .def("__repr__", [p2p](const PointToPoint& r) {
        const auto [start, goal, move, hold] = p2p(r);
        auto list = [](const Vec& v) {
          std::string out = "[";
          for (Eigen::Index i = 0; i < v.size(); ++i)
            out += (i ? ", " : "") + py::repr(py::float_(v[i])).cast<std::string>();
          return out + "]";
        };
        return "PointToPointReference(start=" + list(start) + ", goal=" + list(goal) +
               ", move_time=" + py::repr(py::float_(move)).cast<std::string>() +
               ", hold_time=" + py::repr(py::float_(hold)).cast<std::string>() + ")";
      });
  value_semantics(
      point_to_point,
      [p2p](const PointToPoint& a, const PointToPoint& b) {
        const auto x = p2p(a), y = p2p(b);
        return same(std::get<0>(x), std::get<0>(y)) && same(std::get<1>(x), std::get<1>(y)) &&
               std::get<2>(x) == std::get<2>(y) && std::get<3>(x) == std::get<3>(y);
      },
      [p2p](const PointToPoint& r) {
        const auto [start, goal, move, hold] = p2p(r);
        return py::make_tuple(floats(start), floats(goal), move, hold);
      });
}

}  // namespace neurocore::bind
