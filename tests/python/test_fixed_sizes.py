"""Issue 27: a controller, identifier or reference built for a joint count the core is compiled
for at fixed size (2, 6 and 7: NEUROCORE_FOR_EACH_JOINT_COUNT in cpp/include/neurocore/types.hpp)
holds its fixed-size form, and simulate() of such a run takes the fixed-size loop simulate<N>,
a Dynamic plant (a RobotArm, a MujocoArm, a Python plant) seen through FixedSizePlant<N>; any
other count takes simulate<Dynamic>. SimLog.fixed_size says which loop ran. What Python sees
does not change: the same classes, the Dynamic value types, the same numbers (the C++ tests
check simulate<N> against simulate<Dynamic> bit for bit, tests/cpp/test_simulator.cpp)."""

import numpy as np
import pytest

from neurocore import _core
from robot_support import needs_data

FIXED = (2, 6, 7)
COUNTS = (1, 2, 3, 5, 6, 7, 8)


class Damped(_core.Plant):
    """n decoupled joints q_i'' = tau_i - c_i q_i', c_i = 0.5 + 0.1 i, semi-implicit Euler: a
    Python plant, which the loop steps through its Dynamic interface whatever its size."""

    def __init__(self, n):
        super().__init__(n)
        self.c = 0.5 + 0.1 * np.arange(n)

    def step(self, q, qd, tau, dt):
        qd = qd + dt * (tau - self.c * qd)
        return q + dt * qd, qd


def reference(n):
    i = np.arange(n)
    return _core.SinusoidReference(0.3 + 0.05 * i, 1.0 + 0.5 * i, 0.2 * i, -0.1 + 0.02 * i)


def sim(n, **kw):
    return _core.SimConfig(n, duration=0.05, q0=np.linspace(-0.2, 0.3, n),
                           qd0=np.linspace(0.5, -0.4, n), **kw)


@pytest.mark.parametrize("n", COUNTS)
@pytest.mark.parametrize("kind", ["pd", "pd+observer", "hybrid", "python"])
def test_the_listed_joint_counts_run_the_fixed_size_loop(kind, n):
    """Every kind of Any* object: the run of a listed count takes simulate<N> (a 6- or 7-joint
    object without its fixed-size form would make simulate raise, never run the Dynamic loop),
    any other count simulate<Dynamic>; either way the log replays through the per-tick call."""
    observer = None
    if kind == "hybrid":
        controller = _core.HybridController(_core.HybridConfig(n))
    elif kind == "python":
        kp = np.full(n, 20.0)
        controller = _core.PythonController(n, law=lambda q, qd, ref, dt: kp * (ref.q - q))
    else:
        controller = _core.PDController(_core.PDConfig(n))
        if kind == "pd+observer":
            observer = _core.DnnIdentifier(_core.IdentifierConfig(n))
    config = sim(n)
    log = _core.simulate(config, Damped(n), controller, reference(n), observer)
    assert log.fixed_size == (n in FIXED)
    assert log.joints == n and log.ticks == config.steps and not log.diverged
    if kind == "pd+observer":
        assert np.all(np.isfinite(log.W))  # logged from the observer, of the same count
    # the torques the loop applied are the per-tick call's on the logged measurements
    controller.reset()
    ref = reference(n)
    for k in range(log.samples):
        out = controller.step(log.q[k], log.qd[k], ref.sample(log.t[k]), config.dt)
        np.testing.assert_array_equal(out.tau, log.tau[k])


@pytest.mark.parametrize("n", [6, 7])
def test_a_fixed_size_run_is_the_dynamic_run_of_its_joints(n):
    """PD on decoupled joints is n scalar loops: the fixed-size run of n joints equals, to the
    bit, the first n joints of the Dynamic run of 8 (the same per-joint arithmetic, in the
    other loop); the extra joints' references and starts are zero: they stay at rest."""
    def run(m):
        i = np.arange(m)
        amplitude = np.where(i < n, 0.3 + 0.05 * i, 0.0)
        ref = _core.SinusoidReference(amplitude, 1.0 + 0.5 * i, 0.2 * i, np.zeros(m))
        q0 = np.pad(np.linspace(-0.2, 0.3, n), (0, m - n))
        config = _core.SimConfig(m, duration=0.2, q0=q0, qd0=np.zeros(m),
                                 integrator=_core.Integrator.semi_implicit_euler)
        controller = _core.PDController(_core.PDConfig(m, kp=20.0, kd=5.0))
        return _core.simulate(config, Damped(m), controller, ref)

    fixed, dynamic = run(n), run(8)  # 8 joints: a count of the Dynamic core
    assert fixed.fixed_size and not dynamic.fixed_size
    assert fixed.samples == dynamic.samples == 2000
    for name in ("q", "qd", "q_ref", "qd_ref", "tau"):
        np.testing.assert_array_equal(getattr(fixed, name), getattr(dynamic, name)[:, :n],
                                      err_msg=name)
    assert np.abs(fixed.q - fixed.q_ref).max() < 0.5  # tracking, not at rest
    assert np.ptp(fixed.q[:, 0]) > 0.05  # joint 1 moved (0.08 rad)


@needs_data
@pytest.mark.parametrize("name, n", [("ur5", 6), ("panda", 7)])
def test_a_robot_of_six_or_seven_joints_runs_the_fixed_size_loop(name, n):
    """A RobotArm is a Dynamic plant: its 6- and 7-joint runs take simulate<N> through
    FixedSizePlant<N>, model-based controllers included (their RobotNominalModel seen through
    the bindings' FixedSizeModel<N>); the torques are the per-tick call's."""
    from neurocore import robots
    from neurocore._robot import RobotNominalModel

    robot = robots.load(name)
    assert robot.n_joints == n
    model = RobotNominalModel.of(robot, _core.ModelErrors())
    q0 = np.linspace(-0.3, 0.3, n)
    i = np.arange(n)
    ref = _core.SinusoidReference(np.full(n, 0.1), 1.0 + 0.2 * i, np.zeros(n), q0)
    config = _core.SimConfig(n, duration=0.02, q0=q0)
    for make in (lambda: _core.HybridController(_core.HybridConfig(n)),
                 lambda: _core.PDGravityController(_core.PDGravityConfig(n), model),
                 lambda: _core.ComputedTorqueController(_core.ComputedTorqueConfig(n), model)):
        controller = make()
        log = _core.simulate(config, robot, controller, ref)
        assert log.fixed_size and log.joints == n and not log.diverged
        controller.reset()
        for k in range(log.samples):
            out = controller.step(log.q[k], log.qd[k], ref.sample(log.t[k]), config.dt)
            np.testing.assert_array_equal(out.tau, log.tau[k])
