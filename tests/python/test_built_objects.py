"""A built object cannot be changed behind its validation (issue 20): the config of a built
controller, identifier or arm is a read-only copy, whose writes raise saying how to change the
object instead (issue 29), a simulate() run reads its own copy of its SimConfig,
and one live identifier cannot serve as the controller's and as the observer."""

import copy
import pickle
import threading

import numpy as np
import pytest

import neurocore as nc
from neurocore import _core

from robot_support import needs_data


def _tau(controller):
    ref = nc.ReferenceSample(q=[0.5, -0.2], qd=[0.0, 0.0], qdd=[0.0, 0.0])
    return controller.step(np.zeros(2), np.zeros(2), ref, 1e-4).tau


READ_ONLY = "is a read-only copy \\(writing it would change nothing\\)"


def test_a_built_pd_controllers_config_refuses_writes_and_says_what_to_do():
    pd = nc.PDController()
    before = _tau(pd)
    # was a live view (a 1e5 N m torque with Status.ok), then a copy that took the write and
    # changed nothing without a word (issue 29)
    with pytest.raises(AttributeError, match=f"PDConfig.kp: this PDConfig {READ_ONLY}: build a "
                                             r"new PDController from a changed copy"):
        pd.config.kp = -1e6
    with pytest.raises(AttributeError, match=f"SafetyConfig.torque_limit: .*{READ_ONLY}"):
        pd.config.safety.torque_limit = [1e-3, 1e-3]  # nested in the copy: read-only too
    assert pd.config == nc.PDConfig()
    np.testing.assert_array_equal(_tau(pd), before)
    # the way the message gives: a changed copy builds a new controller
    changed = copy.copy(pd.config)
    changed.kp = 20.0
    changed.safety.torque_limit = [1e-3, 1e-3]
    assert np.all(np.abs(_tau(nc.PDController(changed))) <= 1e-3)


def test_a_built_hybrid_controllers_configs_refuse_writes():
    hybrid = nc.HybridController()
    for write in (lambda: setattr(hybrid.config, "k", -1.0),
                  lambda: setattr(hybrid.config.identifier, "K_bar", -np.eye(2)),
                  lambda: setattr(hybrid.identifier.config, "A", np.eye(2))):
        with pytest.raises(AttributeError, match=READ_ONLY):
            write()
    assert hybrid.config == nc.HybridConfig()
    assert hybrid.identifier.config == nc.IdentifierConfig()
    np.testing.assert_array_equal(_tau(hybrid), _tau(nc.HybridController()))


def test_a_built_identifiers_config_refuses_writes():
    identifier = nc.DnnIdentifier()
    with pytest.raises(AttributeError, match=f"IdentifierConfig.W0: .*{READ_ONLY}"):
        identifier.config.W0 = np.full((2, 2), 1e9)
    with pytest.raises(ValueError, match="read-only"):  # its arrays are read-only views
        identifier.config.W0[0, 0] = 1e9
    identifier.reset()
    np.testing.assert_array_equal(identifier.W, nc.IdentifierConfig().W0)


def test_a_built_arms_params_refuse_writes():
    arm = nc.TwoLinkArm()
    with pytest.raises(AttributeError, match=f"ArmParams.m1: this ArmParams {READ_ONLY}: build "
                                             "a new TwoLinkArm"):
        arm.params.m1 = -5.0  # accepted before, skipping ArmParams.validate()
    assert arm.params == nc.ArmParams()
    q = np.array([0.3, -0.4])
    np.testing.assert_array_equal(arm.mass_matrix(q), nc.TwoLinkArm().mass_matrix(q))


def test_a_copy_of_a_read_only_config_and_a_fresh_config_are_writable():
    for config in (copy.copy(nc.PDController().config), copy.deepcopy(nc.TwoLinkArm().params),
                   pickle.loads(pickle.dumps(nc.HybridController().config)), nc.PDConfig()):
        fields = {"PDConfig": ("kp", 3.0), "ArmParams": ("m1", 2.0), "HybridConfig": ("k", 9.0)}
        name, value = fields[type(config).__name__]
        setattr(config, name, value)
        assert getattr(config, name) == value


@needs_data
def test_a_robots_config_cannot_be_resized_after_construction():
    robot = nc.robots.load("ur5")
    with pytest.raises(AttributeError, match=f"RobotArmConfig.nu: .*{READ_ONLY}"):
        robot.config.nu = np.zeros(0)  # was a SIGSEGV on the next simulate()
    assert robot.config.nu.shape == (6,)
    qd = np.linspace(-1.0, 1.0, 6)
    np.testing.assert_array_equal(robot.friction(qd), nc.robots.load("ur5").friction(qd))
    result = nc.simulate(nc.Scenario.paper("pd", arm=robot, duration=0.05, settle_time=0.0))
    assert np.all(np.isfinite(result.tau))


def test_the_controllers_own_identifier_is_refused_as_observer():
    controller = nc.HybridController()
    cfg = nc.SimConfig(duration=0.01)
    with pytest.raises(ValueError, match="observer: this is the controller's own identifier"):
        _core.simulate(cfg, nc.TwoLinkArm(), controller, nc.SinusoidReference.paper(),
                       controller.identifier)
    # a separate identifier is an observer like any other
    log = _core.simulate(cfg, nc.TwoLinkArm(), controller, nc.SinusoidReference.paper(),
                         nc.DnnIdentifier())
    assert log.ticks == cfg.steps


def test_a_run_reads_its_own_copy_of_the_sim_config():
    """Another thread rewriting dt, duration and log_every while the run lasts: the run keeps
    the values of the call (before, log_every = 1 wrote past the log buffers, a SIGSEGV, and dt
    stretched a 100 s run's t to 9990 s)."""
    cfg = nc.SimConfig(duration=3.0, log_every=1000)
    steps, samples, dt = cfg.steps, cfg.log_samples, cfg.dt
    logs = []
    worker = threading.Thread(target=lambda: logs.append(_core.simulate(
        cfg, nc.TwoLinkArm(), nc.PDController(), nc.SinusoidReference.paper())))
    worker.start()
    flip = 0
    while worker.is_alive():  # the run holds no GIL: these writes interleave with its ticks
        flip ^= 1
        cfg.log_every = 1 if flip else 1000
        cfg.dt = 1e-3 if flip else 1e-4
        cfg.duration = 100.0 if flip else 3.0
    worker.join()
    (log,) = logs
    assert (log.ticks, log.samples) == (steps, samples)
    np.testing.assert_allclose(log.t, np.arange(samples) * 1000 * dt, rtol=0, atol=1e-12)
