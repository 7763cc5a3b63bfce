#include "fields.hpp"
#include "in_use.hpp"
#include "joints.hpp"
#include "neurocore/dnn_identifier.hpp"

namespace neurocore::bind {

template <int N>
void bind_identifier(py::module_& m) {
  if constexpr (N == 2) {  // the enums once, in neurocore._core
    py::enum_<IdentifierStructure>(m, "IdentifierStructure",
                                   "Which signal the identifier's sigma is evaluated on.")
        .value("parallel", IdentifierStructure::parallel, "sigma(xhat): the paper's choice")
        .value("series_parallel", IdentifierStructure::series_parallel, "sigma(qbar): Remark 2");
    py::enum_<GainSource>(m, "GainSource", "Where the learning gain K_bar comes from.")
        .value("direct", GainSource::direct, "K_bar as given (Remark 3)")
        .value("solved", GainSource::solved, "K_bar = K P, P from Riccati / Lyapunov");
  }

  using C = IdentifierConfigT<N>;
  using D = DnnIdentifierT<N>;
  using Vec = Vector<N>;
  value_type<C>(m, "IdentifierConfig",
                sized_doc<N>("Dynamic neural network identifier configuration (theory §3), paper "
                             "defaults. Vectors (2,), matrices (2, 2). ``Lambda`` is the diagonal "
                             "of Lambda in eq. (3).")
                    .c_str(),
                field("structure", &C::structure), field("A", &C::A), field("sigma_a", &C::sigma_a),
                field("sigma_b", &C::sigma_b), field("sigma_c", &C::sigma_c),
                field("Lambda", &C::Lambda), field("gain_source", &C::gain_source),
                field("K_bar", &C::K_bar), field("K", &C::K), field("W_bar", &C::W_bar),
                field("Lambda_f", &C::Lambda_f), field("D_sigma", &C::D_sigma), field("Q0", &C::Q0),
                field("eta_bar", &C::eta_bar), field("xhat0", &C::xhat0), field("W0", &C::W0),
                field("leakage", &C::leakage), field("w_max", &C::w_max),
                field("xhat_bound", &C::xhat_bound), field("w_bound", &C::w_bound));

  py::class_<D> cls(m, "DnnIdentifier",
                    "Parallel / series-parallel DNN identifier with dead-zone learning.");
  if constexpr (N == Dynamic)
    cls.def(py::init<const C&>(), py::arg("config"));
  else
    cls.def(py::init<const C&>(), py::arg_v("config", C{}, "IdentifierConfig()"));
  cls.def(
         "step",
         [](D& d, const Vec& q, const Vec& qd, const Vec& u, double dt, bool learn) {
           ensure_not_in_use(&d, "this identifier");
           expect_size(q, d.joints(), "q");
           expect_size(qd, d.joints(), "qd");
           expect_size(u, d.joints(), "u");
           return d.step(q, qd, u, dt, learn);
         },
         py::arg("q"), py::arg("qd"), py::arg("u"), py::arg("dt"), py::arg("learn") = true,
         sized_doc<N>("One tick: measure(q, qd) then update(u, dt, learn). q [rad], qd [rad/s], "
                      "applied input u [N m] (2,), dt [s]; returns Status.")
             .c_str())
      .def(
          "measure",
          [](D& d, const Vec& q, const Vec& qd) {
            ensure_not_in_use(&d, "this identifier");
            expect_size(q, d.joints(), "q");
            expect_size(qd, d.joints(), "qd");
            return d.measure(q, qd);
          },
          py::arg("q"), py::arg("qd"),
          sized_doc<N>("Form qbar = qd + Lambda q (eq. 3) from the measurement (2,); returns "
                       "Status.")
              .c_str())
      .def(
          "update",
          [](D& d, const Vec& u, double dt, bool learn) {
            ensure_not_in_use(&d, "this identifier");
            expect_size(u, d.joints(), "u");
            return d.update(u, dt, learn);
          },
          py::arg("u"), py::arg("dt"), py::arg("learn") = true,
          sized_doc<N>("Advance xhat and W by dt [s] from the last measured qbar and applied u "
                       "(2,) [N m]; learn=False freezes W; returns Status.")
              .c_str())
      .def("reset",
           [](D& d) {
             ensure_not_in_use(&d, "this identifier");
             d.reset();
           })
      .def(
          "qbar_of",
          [](const D& d, const Vec& q, const Vec& qd) {
            expect_size(q, d.joints(), "q");
            expect_size(qd, d.joints(), "qd");
            return d.qbar_of(q, qd);
          },
          py::arg("q"), py::arg("qd"),
          "qbar = qd + Lambda q (eq. 3) with this identifier's Lambda, without measuring.")
      .def(
          "sigma",
          [](const D& d, const Vec& z) {
            expect_size(z, d.joints(), "z");
            return d.sigma(z);
          },
          py::arg("z"), sized_doc<N>("sigma(z) of eq. (6), (2,).").c_str())
      .def("neural_term", &D::neural_term,
           sized_doc<N>("W sigma at the current state (sigma of qbar for series-parallel), (2,).")
               .c_str())
      .def("neural_term_xhat", &D::neural_term_xhat,
           sized_doc<N>("W sigma(xhat) whatever the structure, (2,): u1's neural term as the "
                        "paper prints it (HybridConfig.u1_regressor = xhat).")
               .c_str())
      .def_property_readonly("n_joints",
                             [](const D& d) { return static_cast<std::int64_t>(d.joints()); })
      .def_property_readonly("qbar", &D::qbar,
                             sized_doc<N>("qbar = qd + Lambda q of the last measurement (2,) "
                                          "[rad/s]")
                                 .c_str())
      .def_property_readonly("xhat", &D::xhat, sized_doc<N>("xhat (2,)").c_str())
      .def_property_readonly("W", &D::W, sized_doc<N>("W (2, 2)").c_str())
      .def_property_readonly("error", &D::error, "Delta = xhat - qbar of the last update")
      .def_property_readonly("learning_active", &D::learning_active,
                             "dead-zone flag s of the last step")
      .def_property_readonly("dead_zone_threshold", &D::dead_zone_threshold)
      .def_property_readonly("gain", &D::gain, sized_doc<N>("K_bar in use (2, 2)").c_str())
      .def_property_readonly("P", &D::P, sized_doc<N>("Riccati / Lyapunov solution (2, 2)").c_str())
      .def_property_readonly(
          "config", [](const D& d) { return d.config(); },
          "A copy of the configuration the identifier was built with: changing it changes "
          "nothing.");
}

template void bind_identifier<2>(py::module_&);
template void bind_identifier<Dynamic>(py::module_&);

}  // namespace neurocore::bind
