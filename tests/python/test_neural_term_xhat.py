"""DnnIdentifier.neural_term_xhat() is W sigma(xhat) whatever the structure (u1's neural term as
the paper prints it), for two joints and for three; HybridConfig's docstring names every field."""

import numpy as np
import pytest

from neurocore import _core


def sigma(cfg, z):  # eq. (6): sigma_i(z) = a_i / (1 + exp(-b_i z)) - c_i
    a, b, c = (np.asarray(v) for v in (cfg.sigma_a, cfg.sigma_b, cfg.sigma_c))
    return a / (1 + np.exp(-b * z)) - c


FAMILIES = {
    "two_joints": (lambda: _core.IdentifierConfig(
        structure=_core.IdentifierStructure.series_parallel), _core.DnnIdentifier, 2),
    "three_joints": (lambda: _core.IdentifierConfig(
        3, structure=_core.IdentifierStructure.series_parallel), _core.DnnIdentifier, 3),
}


@pytest.mark.parametrize("family", FAMILIES)
def test_neural_term_xhat_is_W_sigma_of_xhat_for_series_parallel(family):
    make_config, make_identifier, n = FAMILIES[family]
    cfg = make_config()
    ident = make_identifier(cfg)
    rng = np.random.default_rng(3)
    for _ in range(5):
        assert ident.step(rng.normal(size=n), rng.normal(size=n), rng.normal(size=n),
                          1e-3) == _core.Status.ok
    W, xhat, qbar = np.asarray(ident.W), np.asarray(ident.xhat), np.asarray(ident.qbar)
    assert not np.allclose(W, 0.0)
    np.testing.assert_allclose(ident.neural_term_xhat(), W @ sigma(cfg, xhat), rtol=1e-13,
                               atol=1e-15)
    # series-parallel: neural_term() uses sigma(qbar), so the two differ here
    np.testing.assert_allclose(ident.neural_term(), W @ sigma(cfg, qbar), rtol=1e-13, atol=1e-15)
    assert np.max(np.abs(ident.neural_term_xhat() - ident.neural_term())) > 1e-3


def test_hybrid_config_docstring_names_every_field():
    config = _core.HybridConfig
    fields = [name for name in dir(config) if not name.startswith("_") and name != "n_joints"
              and isinstance(getattr(config, name), property)]  # n_joints: derived, read-only
    assert "u1_regressor" in fields
    missing = [name for name in fields if name not in config.__doc__]
    assert not missing, missing
