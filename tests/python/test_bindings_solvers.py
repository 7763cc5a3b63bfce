"""Riccati (paper eq. 11: Aᵀ P + P A + P R P + Q = 0), Lyapunov and the frequency condition
(eq. 10) against independent SciPy / NumPy computations (docs/theory.md section 3)."""

import doctest
import math

import numpy as np
import pytest
import scipy.linalg as sla

from neurocore import _core


def random_hurwitz(rng, n, margin=0.5):
    """A random non-normal matrix shifted so its spectral abscissa is -margin."""
    A = rng.normal(size=(n, n))
    return A - (np.linalg.eigvals(A).real.max() + margin) * np.eye(n)


def random_psd(rng, n, scale, rank=None):
    B = rng.normal(size=(n, rank or n))
    return scale * B @ B.T / n


def scipy_riccati(A, R, Q):
    """Stabilizing solution from the ordered real Schur form of the Hamiltonian: the first n
    Schur vectors span its stable invariant subspace [I; P] U11, so P = U21 U11⁻¹."""
    n = A.shape[0]
    H = np.block([[A, R], [-Q, -A.T]])
    _, U, sdim = sla.schur(H, sort="lhp")
    assert sdim == n  # n stable eigenvalues: no eigenvalue on the imaginary axis
    P = U[n:, :n] @ np.linalg.inv(U[:n, :n])
    return 0.5 * (P + P.T)


def hamiltonian_gap(A, R, Q):
    H = np.block([[A, R], [-Q, -A.T]])
    return np.abs(np.linalg.eigvals(H).real).min()


def riccati_cases(seed=7, per_n=4):
    """Seeded random cases with a stabilizing solution well away from the boundary."""
    rng = np.random.default_rng(seed)
    cases = []
    for n in range(1, 7):
        found = 0
        while found < per_n:
            A = random_hurwitz(rng, n, margin=rng.uniform(0.5, 2.0))
            R = random_psd(rng, n, rng.uniform(0.05, 0.5), rank=rng.integers(1, n + 1))
            Q = random_psd(rng, n, rng.uniform(0.1, 1.0)) + 0.1 * np.eye(n)
            if hamiltonian_gap(A, R, Q) > 1e-2:
                cases.append(pytest.param(A, R, Q, id=f"n{n}-{found}"))
                found += 1
    return cases


@pytest.mark.parametrize("A,R,Q", riccati_cases())
def test_riccati_matches_scipy_schur_solution(A, R, Q):
    P = _core.solve_riccati(A, R, Q)
    assert P.shape == A.shape
    # the residual, computed here rather than trusted from riccati_residual
    F = A.T @ P + P @ A + P @ R @ P + Q
    scale = 2 * np.linalg.norm(A.T @ P) + np.linalg.norm(P @ R @ P) + np.linalg.norm(Q)
    assert np.linalg.norm(F) / scale < 1e-10
    assert _core.riccati_residual(A, R, Q, P) == pytest.approx(np.linalg.norm(F) / scale,
                                                               rel=1e-6, abs=1e-15)
    P_ref = scipy_riccati(A, R, Q)
    assert np.linalg.norm(P - P_ref) <= 1e-9 * np.linalg.norm(P_ref)
    assert np.abs(P - P.T).max() <= 1e-15 * np.abs(P).max()
    assert np.linalg.eigvalsh(P).min() > 0
    assert np.linalg.eigvals(A + R @ P).real.max() < 0  # the stabilizing one


def scaled_hurwitz(rng, n, margin):
    """Entries of variance 1/n, so the spectrum stays O(1) as n grows (well-conditioned at 50)."""
    A = rng.normal(size=(n, n)) / math.sqrt(n)
    return A - (np.linalg.eigvals(A).real.max() + margin) * np.eye(n)


def relative_riccati_residual(A, R, Q, P):
    F = A.T @ P + P @ A + P @ R @ P + Q
    scale = 2 * np.linalg.norm(A.T @ P) + np.linalg.norm(P @ R @ P) + np.linalg.norm(Q)
    return np.linalg.norm(F) / scale


@pytest.mark.parametrize("n", range(1, 51))
def test_riccati_matches_scipy_schur_solution_up_to_n50(n):
    """O(n³) solver against the ordered-Schur solution on random well-conditioned problems (R of
    random rank, Hamiltonian eigenvalues at least 0.1 from the imaginary axis). Measured: the two
    agree to 1.4e-14 and neurocore's relative residual is at most 5e-16 (that of SciPy's Schur
    solution up to 7e-15); the bounds leave room for other platforms' rounding."""
    rng = np.random.default_rng([2024, n])
    A = scaled_hurwitz(rng, n, rng.uniform(0.5, 2.0))
    R = random_psd(rng, n, rng.uniform(0.05, 0.5), rank=rng.integers(1, n + 1))
    Q = random_psd(rng, n, rng.uniform(0.1, 1.0)) + 0.1 * np.eye(n)
    while hamiltonian_gap(A, R, Q) < 0.1:
        R *= 0.5
    P = _core.solve_riccati(A, R, Q)
    P_ref = scipy_riccati(A, R, Q)
    assert np.linalg.norm(P - P_ref) <= 1e-11 * np.linalg.norm(P_ref)
    assert relative_riccati_residual(A, R, Q, P) < 1e-14
    assert np.array_equal(P, P.T)
    assert np.linalg.eigvalsh(P).min() > 0
    assert np.linalg.eigvals(A + R @ P).real.max() < 0


@pytest.mark.parametrize("n", range(1, 51))
def test_lyapunov_matches_scipy_up_to_n50(n):
    """Bartels-Stewart against SciPy, Q positive definite for odd n and indefinite for even n.
    Measured: agreement to 7e-15 relative, residual at most 4e-16 relative."""
    rng = np.random.default_rng([2025, n])
    A = scaled_hurwitz(rng, n, rng.uniform(0.2, 1.0))
    S = rng.normal(size=(n, n))
    Q = S @ S.T / n + 0.1 * np.eye(n) if n % 2 else (S + S.T) / 2
    P = _core.solve_lyapunov(A, Q)
    # SciPy solves a X + X aᴴ = q: with a = Aᵀ and q = -Q that is Aᵀ P + P A = -Q
    P_ref = sla.solve_continuous_lyapunov(A.T, -Q)
    assert np.linalg.norm(P - P_ref) <= 1e-11 * np.linalg.norm(P_ref)
    residual = np.linalg.norm(A.T @ P + P @ A + Q) / (2 * np.linalg.norm(A) * np.linalg.norm(P)
                                                      + np.linalg.norm(Q))
    assert residual < 1e-14
    assert np.array_equal(P, P.T)
    if n % 2:
        assert np.linalg.eigvalsh(P).min() > 0


def test_riccati_solution_is_exactly_symmetric():
    rng = np.random.default_rng(3)
    # R small enough for a stabilizing solution (at 0.2 this draw has none)
    A, R, Q = random_hurwitz(rng, 4), random_psd(rng, 4, 0.05), random_psd(rng, 4, 1.0) + np.eye(4)
    P = _core.solve_riccati(A, R, Q)
    np.testing.assert_array_equal(P, P.T)


@pytest.mark.parametrize("a,r,q", [(-2.0, 1.0, 1.5), (-1.0, 1.0, 0.5), (-0.3, 0.01, 2.0),
                                   (-5.0, 3.0, 8.0), (-1.0, 1.0, 0.99)])
def test_riccati_scalar_closed_form(a, r, q):
    p = (-a - math.sqrt(a * a - r * q)) / r  # the smaller root of 2 a p + r p² + q = 0
    P = _core.solve_riccati([[a]], [[r]], [[q]])
    assert P[0, 0] == pytest.approx(p, rel=1e-12)
    assert 2 * a * p + r * p * p + q == pytest.approx(0, abs=1e-12)


def test_riccati_with_r_zero_is_the_lyapunov_equation():
    A = np.array([[-1.0, 2.0], [0.0, -3.0]])
    Q = np.array([[2.0, 0.5], [0.5, 1.0]])
    np.testing.assert_allclose(_core.solve_riccati(A, np.zeros((2, 2)), Q),
                               _core.solve_lyapunov(A, Q), rtol=1e-12, atol=1e-14)
    assert _core.solve_riccati([[-2.0]], [[0.0]], [[3.0]])[0, 0] == pytest.approx(0.75, rel=1e-14)


def test_paper_identifier_riccati():
    """A = -2I, R = W̄ + Λf⁻¹ = I, Q = Q0 + Dσ = 1.5 I: P = (2 - sqrt(2.5)) I."""
    P = _core.solve_riccati(-2 * np.eye(2), np.eye(2), 1.5 * np.eye(2))
    np.testing.assert_allclose(P, (2 - math.sqrt(2.5)) * np.eye(2), rtol=1e-13, atol=1e-15)


@pytest.mark.parametrize("a,r,q", [
    (-1e-10, 0.0, 1.0),     # the case: p = -q / (2a) = 5e9
    (-1e-10, 1e-30, 1.0),   # the same slow time scale with r > 0
    (-1e-10, 5e-21, 1.0),
    (-1.0, 1e-12, 1e11),    # R and Q in units 1e23 apart: ‖H‖ = 1e11, eigenvalues ±0.95
    (-3e7, 1e9, 0.5),
])
def test_riccati_imaginary_axis_test_is_relative_to_the_problem_scale(a, r, q):
    p = q / (-a + math.sqrt(a * a - r * q))  # the smaller root, without cancellation
    P = _core.solve_riccati([[a]], [[r]], [[q]])
    assert P[0, 0] == pytest.approx(p, rel=1e-13)
    assert 2 * a * P[0, 0] + r * P[0, 0] ** 2 + q == pytest.approx(0, abs=1e-13 * q)


SCALES = [(t, s) for t in (1e-10, 1.0, 1e10) for s in (1e-8, 1.0, 1e8)]


@pytest.mark.parametrize("t,s", SCALES)
def test_riccati_solution_scales_with_time_and_units(t, s):
    """(t A, t s R, t Q / s) has the solution P / s: time and unit scales change nothing else."""
    for A, R, Q in (c.values for c in riccati_cases(seed=8, per_n=1)):
        P = _core.solve_riccati(A, R, Q)
        Ps = _core.solve_riccati(t * A, t * s * R, t / s * Q)
        assert np.linalg.norm(Ps - P / s) <= 1e-12 * np.linalg.norm(P) / s


NO_SOLUTION = [
    ([[-1.0]], [[1.0]], [[2.0]]),      # a² < r q: complex roots
    ([[-1.0]], [[1.0]], [[1.0]]),      # a² = r q: double root, A + R P = 0 is not Hurwitz
    (-np.eye(2), np.eye(2), 2 * np.eye(2)),
    ([[-1.0, 0.0], [0.0, -3.0]], np.diag([0.1, 2.0]), np.diag([1.0, 5.0])),  # second mode only
]


@pytest.mark.parametrize("A,R,Q", NO_SOLUTION)
def test_riccati_without_stabilizing_solution_raises(A, R, Q):
    with pytest.raises(ValueError, match="no stabilizing solution"):
        _core.solve_riccati(A, R, Q)


@pytest.mark.parametrize("t,s", SCALES)
def test_riccati_without_stabilizing_solution_raises_at_every_scale(t, s):
    for A, R, Q in NO_SOLUTION:
        A, R, Q = (np.asarray(x, dtype=float) for x in (A, R, Q))
        with pytest.raises(ValueError, match="no stabilizing solution.*imaginary axis"):
            _core.solve_riccati(t * A, t * s * R, t / s * Q)


@pytest.mark.parametrize("A,R,Q,match", [
    ([[1.0]], [[1.0]], [[0.5]], "A must be Hurwitz"),
    ([[-1.0]], [[-1.0]], [[0.5]], "R must be positive semidefinite"),
    ([[-1.0]], [[1.0]], [[-0.5]], "Q must be positive semidefinite"),
    (-np.eye(2), [[1.0, 0.5], [0.0, 1.0]], np.eye(2), "R must be symmetric"),
    (-np.eye(2), np.eye(3), np.eye(2), "R must be 2x2"),
    ([[-1.0, 0.0]], [[1.0]], [[1.0]], "A must be square"),
    (np.zeros((0, 0)), np.zeros((0, 0)), np.zeros((0, 0)), "non-empty"),
    ([[math.nan]], [[1.0]], [[1.0]], "A must be finite"),
    ([[-1.0]], [[math.inf]], [[1.0]], "R must be"),
    ([[-1.0]], [[1.0]], [[1.0]], "no stabilizing solution"),
])
def test_riccati_bad_inputs_say_what_is_wrong(A, R, Q, match):
    with pytest.raises(ValueError, match=match):
        _core.solve_riccati(A, R, Q)


def test_riccati_wrong_types_raise_type_error():
    with pytest.raises(TypeError):
        _core.solve_riccati("A", [[1.0]], [[1.0]])
    with pytest.raises(TypeError):
        _core.solve_riccati([[-1.0]], None, [[1.0]])
    # a shape error is a ValueError naming the argument, as for every config field
    with pytest.raises(ValueError, match="solve_riccati.A: expected a matrix"):
        _core.solve_riccati(np.zeros((2, 2, 2)), np.eye(2), np.eye(2))


def lyapunov_cases(seed=11):
    rng = np.random.default_rng(seed)
    cases = []
    for n in range(1, 7):
        for i in range(3):
            A = random_hurwitz(rng, n, margin=rng.uniform(0.1, 2.0))
            S = rng.normal(size=(n, n))
            Q = S + S.T if i == 2 else S @ S.T + 0.1 * np.eye(n)  # one indefinite Q per n
            cases.append(pytest.param(A, Q, id=f"n{n}-{i}"))
    return cases


@pytest.mark.parametrize("A,Q", lyapunov_cases())
def test_lyapunov_matches_scipy(A, Q):
    P = _core.solve_lyapunov(A, Q)
    # SciPy solves a X + X aᴴ = q: with a = Aᵀ and q = -Q that is Aᵀ P + P A = -Q
    P_ref = sla.solve_continuous_lyapunov(A.T, -Q)
    assert np.linalg.norm(P - P_ref) <= 1e-10 * np.linalg.norm(P_ref)
    assert np.linalg.norm(A.T @ P + P @ A + Q) <= 1e-11 * (np.linalg.norm(A) * np.linalg.norm(P)
                                                          + np.linalg.norm(Q))
    if np.linalg.eigvalsh(Q).min() > 0:
        assert np.linalg.eigvalsh(P).min() > 0


def test_lyapunov_controller_default_gives_quarter_identity():
    np.testing.assert_allclose(_core.solve_lyapunov(-2 * np.eye(2), np.eye(2)), np.eye(2) / 4,
                               atol=1e-15)


@pytest.mark.parametrize("A,Q,match", [
    ([[0.0, 1.0], [-1.0, 0.0]], np.eye(2), "Hurwitz"),
    (-np.eye(2), [[1.0, 2.0], [0.0, 1.0]], "symmetric"),
    (-np.eye(2), np.eye(3), "Q must be 2x2"),
])
def test_lyapunov_bad_inputs(A, Q, match):
    with pytest.raises(ValueError, match=match):
        _core.solve_lyapunov(A, Q)


def frequency_lhs_minus_rhs(A, R, Q):
    Ri = np.linalg.inv(R)
    S = A.T @ Ri - Ri @ A
    return A.T @ Ri @ A - Q - 0.25 * S @ R @ S.T


def test_frequency_condition_matches_numpy_and_is_sufficient():
    rng = np.random.default_rng(5)
    satisfied = 0
    for trial in range(60):
        n = 1 + trial % 4
        A = random_hurwitz(rng, n, margin=rng.uniform(0.2, 3.0))
        R = random_psd(rng, n, rng.uniform(0.1, 1.0)) + 0.05 * np.eye(n)
        Q = random_psd(rng, n, rng.uniform(0.05, 2.0)) + 0.01 * np.eye(n)
        L = frequency_lhs_minus_rhs(A, R, Q)
        lam = np.linalg.eigvalsh(0.5 * (L + L.T)).min()
        fc = _core.frequency_condition(A, R, Q)
        assert fc.min_eigenvalue == pytest.approx(lam, rel=1e-9, abs=1e-12)
        if abs(lam) > 1e-9:
            assert fc.satisfied == (lam > 0) == bool(fc)
        if fc.satisfied:  # docs/theory.md: sufficient for a positive solution of eq. (11)
            satisfied += 1
            P = _core.solve_riccati(A, R, Q)
            assert np.linalg.eigvalsh(P).min() > 0
    assert 5 <= satisfied <= 55  # both outcomes were exercised


def test_frequency_condition_on_scalars():
    # a² / r - q - 0 ≥ 0 is exactly the scalar existence condition a² ≥ r q
    assert _core.frequency_condition([[-2.0]], [[1.0]], [[1.5]]).min_eigenvalue == \
        pytest.approx(2.5)
    assert not _core.frequency_condition([[-1.0]], [[1.0]], [[2.0]])
    with pytest.raises(ValueError, match="R must be positive definite"):
        _core.frequency_condition(-np.eye(2), np.zeros((2, 2)), np.eye(2))


@pytest.mark.parametrize("fn", [_core.solve_riccati, _core.solve_lyapunov],
                         ids=["solve_riccati", "solve_lyapunov"])
def test_docstring_examples_hold(fn):
    """The SciPy correspondences the docstrings state are run here, so they cannot rot."""
    test = doctest.DocTestParser().get_doctest(fn.__doc__, {}, fn.__name__, None, 0)
    assert any("scipy.linalg.solve_continuous_" in e.source for e in test.examples)
    assert sum(e.want == "True\n" for e in test.examples) >= 1
    result = doctest.DocTestRunner().run(test)  # prints any failing example
    assert result.attempted == len(test.examples) and result.failed == 0
