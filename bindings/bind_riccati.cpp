#include "fields.hpp"
#include "neurocore/riccati.hpp"

namespace neurocore::bind {

void bind_riccati(py::module_& m) {
  m.def("solve_riccati", &solve_riccati, py::arg("A"), py::arg("R"), py::arg("Q"),
        R"doc(Solve A^T P + P A + P R P + Q = 0 (paper eq. 11) for the symmetric P > 0 with
A + R P Hurwitz. A, R, Q: (n, n). A Hurwitz, R and Q symmetric positive semidefinite.
Raises ValueError saying why when no stabilizing solution exists.)doc");
  m.def("solve_lyapunov", &solve_lyapunov, py::arg("A"), py::arg("Q"),
        "Solve A^T P + P A = -Q for P; A (n, n) Hurwitz, Q (n, n) symmetric.");
  m.def("riccati_residual", &riccati_residual, py::arg("A"), py::arg("R"), py::arg("Q"),
        py::arg("P"), "Relative Frobenius residual of the Riccati equation at P.");
  py::class_<FrequencyCondition>(m, "FrequencyCondition",
                                 "Result of the frequency condition (paper eq. 10).")
      .def_readonly("satisfied", &FrequencyCondition::satisfied)
      .def_readonly("min_eigenvalue", &FrequencyCondition::min_eigenvalue)
      .def("__bool__", [](const FrequencyCondition& f) { return f.satisfied; })
      .def("__repr__", [](const FrequencyCondition& f) {
        return "FrequencyCondition(satisfied=" + std::string(f.satisfied ? "True" : "False") +
               ", min_eigenvalue=" + py::repr(py::float_(f.min_eigenvalue)).cast<std::string>() +
               ")";
      });
  m.def("frequency_condition", &frequency_condition, py::arg("A"), py::arg("R"), py::arg("Q"),
        "Check A^T R^-1 A - Q >= 1/4 (A^T R^-1 - R^-1 A) R (A^T R^-1 - R^-1 A)^T, sufficient "
        "for a positive Riccati solution. R must be positive definite.");
}

}  // namespace neurocore::bind
