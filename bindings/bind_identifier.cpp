#include "fields.hpp"
#include "in_use.hpp"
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

  using C = IdentifierConfig;
  value_type<C>(m, "IdentifierConfig",
                "Dynamic neural network identifier configuration (theory §3), paper defaults. "
                "Vectors (2,), matrices (2, 2). ``Lambda`` is the diagonal of Lambda in eq. (3).",
                field("structure", &C::structure), field("A", &C::A), field("sigma_a", &C::sigma_a),
                field("sigma_b", &C::sigma_b), field("sigma_c", &C::sigma_c),
                field("Lambda", &C::Lambda), field("gain_source", &C::gain_source),
                field("K_bar", &C::K_bar), field("K", &C::K), field("W_bar", &C::W_bar),
                field("Lambda_f", &C::Lambda_f), field("D_sigma", &C::D_sigma), field("Q0", &C::Q0),
                field("eta_bar", &C::eta_bar), field("xhat0", &C::xhat0), field("W0", &C::W0),
                field("leakage", &C::leakage), field("w_max", &C::w_max),
                field("xhat_bound", &C::xhat_bound), field("w_bound", &C::w_bound));

  py::class_<DnnIdentifier>(m, "DnnIdentifier",
                            "Parallel / series-parallel DNN identifier with dead-zone learning.")
      .def(py::init<const IdentifierConfig&>(),
           py::arg_v("config", IdentifierConfig{}, "IdentifierConfig()"))
      .def(
          "step",
          [](DnnIdentifier& d, const Vector2& q, const Vector2& qd, const Vector2& u, double dt,
             bool learn) {
            ensure_not_in_use(&d, "this identifier");
            return d.step(q, qd, u, dt, learn);
          },
          py::arg("q"), py::arg("qd"), py::arg("u"), py::arg("dt"), py::arg("learn") = true,
          "One tick: measure(q, qd) then update(u, dt, learn). q [rad], qd [rad/s], applied "
          "input u [N m] (2,), dt [s]; returns Status.")
      .def(
          "measure",
          [](DnnIdentifier& d, const Vector2& q, const Vector2& qd) {
            ensure_not_in_use(&d, "this identifier");
            return d.measure(q, qd);
          },
          py::arg("q"), py::arg("qd"),
          "Form qbar = qd + Lambda q (eq. 3) from the measurement (2,); returns Status.")
      .def(
          "update",
          [](DnnIdentifier& d, const Vector2& u, double dt, bool learn) {
            ensure_not_in_use(&d, "this identifier");
            return d.update(u, dt, learn);
          },
          py::arg("u"), py::arg("dt"), py::arg("learn") = true,
          "Advance xhat and W by dt [s] from the last measured qbar and applied u (2,) "
          "[N m]; learn=False freezes W; returns Status.")
      .def("reset",
           [](DnnIdentifier& d) {
             ensure_not_in_use(&d, "this identifier");
             d.reset();
           })
      .def("qbar_of", &DnnIdentifier::qbar_of, py::arg("q"), py::arg("qd"),
           "qbar = qd + Lambda q (eq. 3) with this identifier's Lambda, without measuring.")
      .def("sigma", &DnnIdentifier::sigma, py::arg("z"), "sigma(z) of eq. (6), (2,).")
      .def("neural_term", &DnnIdentifier::neural_term,
           "W sigma at the current state (sigma of qbar for series-parallel), (2,).")
      .def_property_readonly("qbar", &DnnIdentifier::qbar,
                             "qbar = qd + Lambda q of the last measurement (2,) [rad/s]")
      .def_property_readonly("xhat", &DnnIdentifier::xhat, "xhat (2,)")
      .def_property_readonly("W", &DnnIdentifier::W, "W (2, 2)")
      .def_property_readonly("error", &DnnIdentifier::error,
                             "Delta = xhat - qbar of the last update")
      .def_property_readonly("learning_active", &DnnIdentifier::learning_active,
                             "dead-zone flag s of the last step")
      .def_property_readonly("dead_zone_threshold", &DnnIdentifier::dead_zone_threshold)
      .def_property_readonly("gain", &DnnIdentifier::gain, "K_bar in use (2, 2)")
      .def_property_readonly("P", &DnnIdentifier::P, "Riccati / Lyapunov solution (2, 2)")
      .def_property_readonly("config", &DnnIdentifier::config);
}

}  // namespace neurocore::bind
