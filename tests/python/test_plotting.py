"""SimResult.plot: every kind, into the figure or axes it is given, or a new pyplot figure."""

import re

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.figure import Figure

import neurocore as nc
from neurocore import plotting

PANELS = {"overview": 8, "tracking": 2, "identification": 2}


@pytest.fixture(scope="module")
def result():
    return nc.simulate(nc.Scenario.paper("hybrid", duration=0.2, settle_time=0.1))


@pytest.fixture(autouse=True)
def close_pyplot_figures():
    yield
    plt.close("all")


@pytest.mark.parametrize("kind", plotting.KINDS)
def test_each_kind_draws_its_panels_into_a_new_pyplot_figure(result, kind):
    fig = result.plot(kind)
    assert len(fig.axes) == PANELS.get(kind, 1)
    assert all(len(ax.lines) > 0 for ax in fig.axes)
    assert fig.number in plt.get_fignums()  # pyplot's: plt.show() shows it


@pytest.mark.parametrize("kind", plotting.KINDS)
def test_each_kind_draws_into_the_figure_it_is_given(result, kind):
    fig = Figure()
    assert result.plot(kind, fig=fig) is fig
    assert len(fig.axes) == PANELS.get(kind, 1)
    assert all(len(ax.lines) > 0 for ax in fig.axes)
    assert plt.get_fignums() == []  # and makes no other


@pytest.mark.parametrize("kind", plotting.SINGLE_PANEL)
def test_single_panel_kinds_draw_into_the_axes_they_are_given(result, kind):
    fig = Figure()
    left, right = fig.subplots(1, 2)
    assert result.plot(kind, ax=right) is fig
    assert len(right.lines) > 0 and len(left.lines) == 0
    assert plt.get_fignums() == []


def test_plot_arguments_that_cannot_work_are_refused(result):
    with pytest.raises(ValueError, match="kind"):
        result.plot("bode")
    ax = Figure().subplots()
    with pytest.raises(ValueError, match="ax takes the single-panel kinds.*8 panels"):
        result.plot("overview", ax=ax)
    with pytest.raises(ValueError, match="fig or ax"):
        result.plot("torque", fig=Figure(), ax=ax)


def test_overview_has_a_tracking_error_panel_per_joint(result):
    # q and q* overlap in the tracking panels once the loop tracks: e = q - q* shows the error
    fig = result.plot(fig=Figure())
    for j in range(2):
        panel = fig.axes[2 + j]
        assert panel.get_ylabel() == f"e{j + 1} = q{j + 1} - q*{j + 1} [rad]"
        line, = [ln for ln in panel.lines if ln.get_label() == f"e{j + 1}"]
        np.testing.assert_array_equal(line.get_xdata(), result.t)
        np.testing.assert_array_equal(line.get_ydata(), result.q[:, j] - result.q_ref[:, j])
        # under the joint's tracking panel
        assert fig.axes[j].get_ylabel() == f"q{j + 1} [rad]"


@pytest.mark.parametrize("kind", plotting.KINDS)
def test_every_axis_says_its_unit(result, kind):
    unit = re.compile(r"\[[^\]]+\]|dimensionless")
    for ax in result.plot(kind, fig=Figure()).axes:
        for label in (ax.get_xlabel(), ax.get_ylabel()):
            assert unit.search(label), f"{kind}: axis label {label!r} has no unit"
