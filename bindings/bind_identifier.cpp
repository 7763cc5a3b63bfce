#include "either.hpp"
#include "fields.hpp"
#include "in_use.hpp"
#include "joints.hpp"
#include "neurocore/dnn_identifier.hpp"

namespace neurocore::bind {

void bind_identifier(py::module_& m) {
  py::enum_<IdentifierStructure>(m, "IdentifierStructure",
                                 "Which signal the identifier's sigma is evaluated on.")
      .value("parallel", IdentifierStructure::parallel, "sigma(xhat): the paper's choice")
      .value("series_parallel", IdentifierStructure::series_parallel, "sigma(qbar): Remark 2");
  py::enum_<GainSource>(m, "GainSource", "Where the learning gain K_bar comes from.")
      .value("direct", GainSource::direct, "K_bar as given (Remark 3)")
      .value("solved", GainSource::solved, "K_bar = K P, P from Riccati / Lyapunov");

  using C = IdentifierConfigT<Dynamic>;
  using D = AnyIdentifier;
  using Vec = VectorX;
  using VecOut = Eigen::VectorXd;
  using MatOut = Eigen::MatrixXd;
  value_type<C>(m, "IdentifierConfig",
                "Dynamic neural network identifier configuration (theory §3), paper defaults. "
                "Vectors (n,), matrices (n, n). ``Lambda`` is the diagonal of Lambda in eq. (3).");

  // the fixed-size identifier for a fixed joint count (2, 6, 7), the Dynamic one otherwise
  // (either.hpp)
  py::class_<D> cls(m, "DnnIdentifier",
                    "Parallel / series-parallel DNN identifier with dead-zone learning, of the "
                    "config's joint count n.");
  cls.def(py::init<const C&>(), py::arg_v("config", C(2), "IdentifierConfig()"));
  cls.def(
         "step",
         [](D& d, const Vec& q, const Vec& qd, const Vec& u, double dt, bool learn) {
           ensure_not_in_use(&d, "this identifier");
           expect_size(q, d.joints(), "q");
           expect_size(qd, d.joints(), "qd");
           expect_size(u, d.joints(), "u");
           return d.visit([&](auto& x) { return x.step(q, qd, u, dt, learn); });
         },
         py::arg("q"), py::arg("qd"), py::arg("u"), py::arg("dt"), py::arg("learn") = true,
         "One tick: measure(q, qd) then update(u, dt, learn). q [rad], qd [rad/s], applied "
         "input u [N m] (n,), dt [s]; returns Status.")
      .def(
          "measure",
          [](D& d, const Vec& q, const Vec& qd) {
            ensure_not_in_use(&d, "this identifier");
            expect_size(q, d.joints(), "q");
            expect_size(qd, d.joints(), "qd");
            return d.visit([&](auto& x) { return x.measure(q, qd); });
          },
          py::arg("q"), py::arg("qd"),
          "Form qbar = qd + Lambda q (eq. 3) from the measurement (n,); returns Status.")
      .def(
          "update",
          [](D& d, const Vec& u, double dt, bool learn) {
            ensure_not_in_use(&d, "this identifier");
            expect_size(u, d.joints(), "u");
            return d.visit([&](auto& x) { return x.update(u, dt, learn); });
          },
          py::arg("u"), py::arg("dt"), py::arg("learn") = true,
          "Advance xhat and W by dt [s] from the last measured qbar and applied u (n,) [N m]; "
          "learn=False freezes W; returns Status.")
      .def("reset",
           [](D& d) {
             ensure_not_in_use(&d, "this identifier");
             d.visit([](auto& x) {
               x.reset();
               return 0;
             });
           })
      .def(
          "qbar_of",
          [](const D& d, const Vec& q, const Vec& qd) {
            expect_size(q, d.joints(), "q");
            expect_size(qd, d.joints(), "qd");
            return d.visit([&](const auto& x) { return VecOut(x.qbar_of(q, qd)); });
          },
          py::arg("q"), py::arg("qd"),
          "qbar = qd + Lambda q (eq. 3) with this identifier's Lambda, without measuring.")
      .def(
          "sigma",
          [](const D& d, const Vec& z) {
            expect_size(z, d.joints(), "z");
            return d.visit([&](const auto& x) { return VecOut(x.sigma(z)); });
          },
          py::arg("z"), "sigma(z) of eq. (6), (n,).")
      .def(
          "neural_term",
          [](const D& d) { return d.visit([](const auto& x) { return VecOut(x.neural_term()); }); },
          "W sigma at the current state (sigma of qbar for series-parallel), (n,).")
      .def(
          "neural_term_xhat",
          [](const D& d) {
            return d.visit([](const auto& x) { return VecOut(x.neural_term_xhat()); });
          },
          "W sigma(xhat) whatever the structure, (n,): u1's neural term as the paper prints it "
          "(HybridConfig.u1_regressor = xhat).")
      .def_property_readonly("n_joints",
                             [](const D& d) { return static_cast<std::int64_t>(d.joints()); })
      .def_property_readonly(
          "qbar",
          [](const D& d) { return d.visit([](const auto& x) { return VecOut(x.qbar()); }); },
          "qbar = qd + Lambda q of the last measurement (n,) [rad/s]")
      .def_property_readonly(
          "xhat",
          [](const D& d) { return d.visit([](const auto& x) { return VecOut(x.xhat()); }); },
          "xhat (n,)")
      .def_property_readonly(
          "W", [](const D& d) { return d.visit([](const auto& x) { return MatOut(x.W()); }); },
          "W (n, n)")
      .def_property_readonly(
          "error",
          [](const D& d) { return d.visit([](const auto& x) { return VecOut(x.error()); }); },
          "Delta = xhat - qbar of the last update")
      .def_property_readonly(
          "learning_active",
          [](const D& d) { return d.visit([](const auto& x) { return x.learning_active(); }); },
          "dead-zone flag s of the last step")
      .def_property_readonly(
          "dead_zone_threshold",
          [](const D& d) { return d.visit([](const auto& x) { return x.dead_zone_threshold(); }); })
      .def_property_readonly(
          "gain",
          [](const D& d) { return d.visit([](const auto& x) { return MatOut(x.gain()); }); },
          "K_bar in use (n, n)")
      .def_property_readonly(
          "P", [](const D& d) { return d.visit([](const auto& x) { return MatOut(x.P()); }); },
          "Riccati / Lyapunov solution (n, n)")
      .def_property_readonly(
          "config",
          [](const D& d) {
            const C config = d.visit([](const auto& x) {
              return to_dynamic<IdentifierConfigT, count_of<decltype(x)>>(x.config());
            });
            return FieldValue<C>{read_only_copy(
                config,
                "build a new DnnIdentifier from a changed copy: c = copy.copy(identifier.config); "
                "...; DnnIdentifier(c) (or a new controller from its changed config)")};
          },
          "A read-only copy of the configuration the identifier was built with (a write raises "
          "AttributeError: build a new one from copy.copy(identifier.config)).");
}

}  // namespace neurocore::bind
