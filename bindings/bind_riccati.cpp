#include "fields.hpp"
#include "neurocore/riccati.hpp"

namespace neurocore::bind {

void bind_riccati(py::module_& m) {
  // Matrix arguments go through the checked conversion of fields.hpp: complex input (whose
  // imaginary part the default caster would drop), bools and masked arrays are refused.
  using Matrix = FieldValue<Eigen::MatrixXd>;
  const auto real = [](const char* function) {
    return [function](const Matrix& v, const char* name) {
      return argument(v, std::string(function) + "." + name);
    };
  };
  const auto riccati = [m = real("solve_riccati")](const Matrix& A, const Matrix& R,
                                                   const Matrix& Q) {
    return solve_riccati(m(A, "A"), m(R, "R"), m(Q, "Q"));
  };
  const auto lyapunov = [m = real("solve_lyapunov")](const Matrix& A, const Matrix& Q) {
    return solve_lyapunov(m(A, "A"), m(Q, "Q"));
  };
  const auto residual = [m = real("riccati_residual")](const Matrix& A, const Matrix& R,
                                                       const Matrix& Q, const Matrix& P) {
    return riccati_residual(m(A, "A"), m(R, "R"), m(Q, "Q"), m(P, "P"));
  };
  const auto frequency = [m = real("frequency_condition")](const Matrix& A, const Matrix& R,
                                                           const Matrix& Q) {
    return frequency_condition(m(A, "A"), m(R, "R"), m(Q, "Q"));
  };
  // The examples are run by tests/python/test_bindings_solvers.py, so they stay true.
  m.def("solve_riccati", riccati, py::arg("A"), py::arg("R"), py::arg("Q"),
        R"doc(Solve  A^T P + P A + P R P + Q = 0  (paper eq. 11) for the symmetric P > 0 with
A + R P Hurwitz (the stabilizing solution). A, R, Q: (n, n); A Hurwitz, R and Q symmetric
positive semidefinite. O(n^3) (Hamiltonian sign function, Newton refinement). Raises ValueError
saying why when no stabilizing solution exists (for scalars: when a^2 <= r q) or it is not
positive definite.

Note the sign of P R P: this is not SciPy's CARE  a^T X + X a - X b r^-1 b^T X + q = 0, whose
argument names these resemble. The same equation is the CARE with b = B and r = -I for any
factor R = B B^T, or with b = I and r = -R^-1 when R is invertible; SciPy accepts such a
negative definite r and returns the stabilizing solution, the one neurocore returns:

>>> import numpy as np, scipy.linalg
>>> from neurocore import solve_riccati
>>> A = np.array([[-2.0, 0.3], [0.0, -2.0]]); R = np.eye(2); Q = 1.5 * np.eye(2)
>>> P = solve_riccati(A, R, Q)
>>> X = scipy.linalg.solve_continuous_are(A, np.eye(2), Q, -np.linalg.inv(R))
>>> np.allclose(P, X, rtol=1e-12, atol=0)
True
>>> B = np.array([[1.0], [0.5]])  # R = B B^T of rank 1
>>> X = scipy.linalg.solve_continuous_are(A, B, Q, -np.eye(1))
>>> np.allclose(solve_riccati(A, B @ B.T, Q), X, rtol=1e-12, atol=0)
True
)doc");
  m.def("solve_lyapunov", lyapunov, py::arg("A"), py::arg("Q"),
        R"doc(Solve  A^T P + P A = -Q  for P; A (n, n) Hurwitz, Q (n, n) symmetric (P > 0 when
Q > 0). O(n^3) (Bartels-Stewart). SciPy's solve_continuous_lyapunov(a, q) solves
a X + X a^H = q, so the same P is solve_continuous_lyapunov(A.T, -Q):

>>> import numpy as np, scipy.linalg
>>> from neurocore import solve_lyapunov
>>> A = np.array([[-1.0, 2.0], [0.0, -3.0]]); Q = np.array([[2.0, 0.5], [0.5, 1.0]])
>>> X = scipy.linalg.solve_continuous_lyapunov(A.T, -Q)
>>> np.allclose(solve_lyapunov(A, Q), X, rtol=1e-12, atol=0)
True
)doc");
  m.def("riccati_residual", residual, py::arg("A"), py::arg("R"), py::arg("Q"), py::arg("P"),
        "Relative Frobenius residual of the Riccati equation at P.");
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
  m.def("frequency_condition", frequency, py::arg("A"), py::arg("R"), py::arg("Q"),
        "Check A^T R^-1 A - Q >= 1/4 (A^T R^-1 - R^-1 A) R (A^T R^-1 - R^-1 A)^T, sufficient "
        "for a positive Riccati solution. R must be positive definite.");
}

}  // namespace neurocore::bind
