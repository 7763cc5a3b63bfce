"""neurocore.metrics.Metrics, the TypedDict of SimResult.metrics(), names exactly the keys
metrics() returns and types each value as metrics() computes it, with and without an
identifier; a key added to metrics() without it fails here."""

import typing

import pytest

import neurocore as nc
from neurocore.metrics import Metrics


def _conforms(value, hint) -> bool:
    origin = typing.get_origin(hint)
    if origin is typing.Union:
        return any(_conforms(value, h) for h in typing.get_args(hint))
    if hint is type(None):
        return value is None
    if origin is list:
        (item,) = typing.get_args(hint)
        return isinstance(value, list) and all(_conforms(v, item) for v in value)
    if origin is dict:
        key, item = typing.get_args(hint)
        return isinstance(value, dict) and all(
            _conforms(k, key) and _conforms(v, item) for k, v in value.items())
    if hint is float:
        return isinstance(value, float)
    return type(value) is hint  # bool, int: exactly (a bool is an int)


@pytest.mark.parametrize("kind", ["hybrid", "pd", "pd_gravity"])
def test_metrics_has_exactly_the_typed_keys_and_types(kind):
    result = nc.simulate(nc.Scenario.paper(kind, duration=0.2))
    metrics = result.metrics()
    hints = typing.get_type_hints(Metrics)
    assert set(metrics) == set(hints) == set(Metrics.__required_keys__)
    wrong = {k: (metrics[k], hints[k]) for k in hints if not _conforms(metrics[k], hints[k])}
    assert not wrong
    if kind == "pd_gravity":  # no identifier: the None branch of the Optional entries
        assert metrics["rms_identification_error"] is None
        assert metrics["max_weight_norm"] is None
    else:
        assert isinstance(metrics["rms_identification_error"], float)


def test_the_checker_refuses_a_wrong_type():
    # the test above is not vacuous: _conforms tells these apart
    assert not _conforms(1, float) and not _conforms(True, int) and not _conforms(None, float)
    assert not _conforms([1.0, "a"], typing.List[float])
    assert _conforms(None, typing.Optional[typing.List[float]])
