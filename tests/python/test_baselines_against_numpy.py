"""The baseline controllers (PD + gravity, computed torque, Slotine-Li; docs/theory.md section
10) against the NumPy oracle of tests/python/oracle_baselines.py, on the same plant states: the
C++ controller drives the true two-link arm in neurocore's simulator over 5 s (5·10⁴ ticks),
every tick logged, and the oracle's law is evaluated on the logged states. Norm: the largest
absolute difference of τ over every tick and joint, at most 1e-9 N m; for Slotine-Li also θ̂
after the last tick. The nominal model is wrong (masses +20 %, the truth's 0.5 kg payload
unknown, friction halved), so that every model term matters; then the config errors."""

import numpy as np
import pytest

import oracle_baselines as ob
import neurocore as nc
from neurocore import _core
from robot_support import needs_robots

DT, DURATION, TOL = 1e-4, 5.0, 1e-9
TRUTH = dict(ob.PAPER_ARM, m_load=0.5)
ERRORS = dict(mass_scale=1.2, payload_known=False, friction_scale=0.5)
# a general symmetric positive definite Γ (its off-diagonal entries couple the parameters)
_G = np.diag([2.0, 1.0, 1.0, 0.5, 0.5, 0.2, 0.2, 0.2, 0.2])
_G[0, 1] = _G[1, 0] = 0.3
_G[3, 4] = _G[4, 3] = 0.1
GAMMA = _G


def nominal_model():
    truth = nc.ArmParams(m_load=TRUTH["m_load"])
    return nc.TwoLinkNominalModel.with_errors(truth, nc.ModelErrors(**ERRORS))


def run(controller):
    """The C++ closed loop; returns (log, states) with states = (q, qd, q*, q*', q*'') (K, 2)."""
    arm = nc.TwoLinkArm(nc.ArmParams(m_load=TRUTH["m_load"]))
    config = nc.SimConfig(dt=DT, duration=DURATION, log_every=1)
    log = _core.simulate(config, arm, controller, nc.SinusoidReference.paper())
    assert log.ticks == round(DURATION / DT) and not log.diverged
    q_ref, qd_ref, qdd_ref = ob.sinusoid_reference(np.asarray(log.t))
    # the simulator's reference is the oracle's, to rounding; the laws are evaluated on the
    # samples the controller saw, since the sign of q*' = 0 is where rounding shows: computed
    # torque's friction compensation F̂(q*') takes it, and at t = 0 the C++ phase form gives
    # q*2' = 6e-17 where -sin(0) = -0
    np.testing.assert_allclose(log.q_ref, q_ref, rtol=0, atol=1e-12)
    np.testing.assert_allclose(log.qd_ref, qd_ref, rtol=0, atol=1e-12)
    return log, (np.asarray(log.q), np.asarray(log.qd), np.asarray(log.q_ref),
                 np.asarray(log.qd_ref), qdd_ref)


def max_dev(a, b) -> float:
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))))


@pytest.fixture(scope="module")
def model_params():
    return ob.with_errors(TRUTH, **ERRORS)


def test_the_oracles_model_is_the_cpp_nominal_model(model_params):
    """θ, ĝ, the inverse dynamics and the regressor of TwoLinkNominalModel against the oracle's,
    on random states; and the oracle's structured form against theory §2's printed M, V, G, F."""
    model = nominal_model()
    np.testing.assert_allclose(model.parameters, ob.theta_of(model_params), rtol=1e-14)
    rng = np.random.default_rng(19)
    q, qd, v, a = (rng.uniform(-3, 3, (50, 2)) for _ in range(4))
    theta = ob.theta_of(model_params)
    rigid = (np.einsum("zij,zj->zi", ob.mass_matrix(model_params, q), a)
             + np.einsum("zij,zj->zi", ob.paper_V(model_params, q, qd), qd)
             + ob.gravity(model_params, q))
    printed = rigid + ob.friction(model_params, qd)
    at_v = rigid + ob.friction(model_params, v)  # the friction at another velocity v
    assert max_dev(ob.structured_dynamics(theta, q, qd, qd, a), printed) < 1e-12
    # the Christoffel C differs from the paper's V, but not in C q'; and Ṁ - 2C is skew
    C = ob.coriolis_matrix(model_params, q, qd)
    assert max_dev(np.einsum("zij,zj->zi", C, qd),
                   np.einsum("zij,zj->zi", ob.paper_V(model_params, q, qd), qd)) < 1e-12
    h = 1e-6
    Mdot = (ob.mass_matrix(model_params, q + h * qd)
            - ob.mass_matrix(model_params, q - h * qd)) / (2 * h)
    N = Mdot - 2 * C
    assert max_dev(N, -np.swapaxes(N, 1, 2)) < 1e-7
    Y = ob.regressor(q, qd, v, a)
    assert max_dev(np.einsum("zij,j->zi", Y, theta),
                   np.einsum("zij,zj->zi", ob.mass_matrix(model_params, q), a)
                   + np.einsum("zij,zj->zi", C, v) + ob.gravity(model_params, q)
                   + ob.friction(model_params, v)) < 1e-12  # friction at q'r = v
    for i in range(len(q)):
        assert max_dev(model.gravity(q[i]), ob.gravity(model_params, q[i:i + 1])[0]) < 1e-12
        assert max_dev(model.inverse_dynamics(q[i], qd[i], a[i]), printed[i]) < 1e-12
        assert max_dev(model.inverse_dynamics(q[i], qd[i], a[i], v[i]), at_v[i]) < 1e-12
        assert max_dev(model.regressor(q[i], qd[i], v[i], a[i]), Y[i]) < 1e-12


def test_pd_gravity_matches_the_oracle_over_5_s(model_params):
    kp, kd = np.array([30.0, 20.0]), np.array([8.0, 5.0])
    log, (q, qd, q_ref, qd_ref, _) = run(nc.PDGravityController(
        nc.PDGravityConfig(kp=kp, kd=kd), nominal_model()))
    tau = ob.pd_gravity(model_params, kp, kd, q, qd, q_ref, qd_ref)
    assert max_dev(log.tau, tau) <= TOL
    # not trivial: the model's gravity is most of the torque, and it is the wrong one
    assert np.mean(np.abs(ob.gravity(model_params, q))) > 5
    assert max_dev(ob.gravity(model_params, q), ob.gravity(TRUTH, q)) > 1


def test_computed_torque_matches_the_oracle_over_5_s(model_params):
    kp, kd = np.array([100.0, 64.0]), np.array([20.0, 16.0])
    log, (q, qd, q_ref, qd_ref, qdd_ref) = run(nc.ComputedTorqueController(
        nc.ComputedTorqueConfig(kp=kp, kd=kd), nominal_model()))
    tau = ob.computed_torque(model_params, kp, kd, q, qd, q_ref, qd_ref, qdd_ref)
    assert max_dev(log.tau, tau) <= TOL
    # the inertial and Coriolis terms are in it: it is not PD + gravity with these gains
    assert max_dev(tau, ob.pd_gravity(model_params, kp, kd, q, qd, q_ref, qd_ref)) > 1
    # and its friction is at q*': at the measured q' the torque differs by the held Coulomb
    # term wherever the signs of q' and q*' differ (the run starts at q'(0) = (3.14, 0.6),
    # q*'(0) = (1, 0): joint 2's signs differ at once)
    measured = tau - ob.friction(model_params, qd_ref) + ob.friction(model_params, qd)
    assert max_dev(log.tau, measured) > 0.3


@pytest.mark.parametrize("box", [False, True], ids=["free", "projected"])
def test_slotine_li_matches_the_oracle_over_5_s(model_params, box):
    Lambda, k = np.array([5.0, 4.0]), np.array([20.0, 15.0])
    theta0 = ob.theta_of(model_params)
    bounds = {}
    Gamma = GAMMA
    if box:  # a box the adaptation runs into (the Euclidean projection needs a diagonal Γ)
        Gamma = np.diag(np.diag(GAMMA))
        bounds = dict(theta_min=theta0 - 0.05 * np.abs(theta0) - 0.01,
                      theta_max=theta0 + 0.05 * np.abs(theta0) + 0.01)
    controller = nc.SlotineLiController(
        nc.SlotineLiConfig(Lambda=Lambda, k=k, Gamma=Gamma, **bounds), nominal_model())
    log, states = run(controller)
    tau, theta, clipped = ob.slotine_li(model_params, Lambda, k, Gamma, DT, *states,
                                        **bounds)
    assert max_dev(log.tau, tau) <= TOL
    assert max_dev(controller.theta_hat, theta[-1]) <= TOL
    # not trivial: θ̂ moved, and the box (when there is one) was hit
    assert max_dev(theta[-1], theta0) > 0.05
    if box:
        assert clipped > 100
        assert np.all(theta[-1] >= bounds["theta_min"]) and np.all(
            theta[-1] <= bounds["theta_max"])
        assert np.any(theta[-1] == bounds["theta_min"]) or np.any(
            theta[-1] == bounds["theta_max"])


def test_slotine_li_with_gamma_zero_is_the_fixed_model_law(model_params):
    Lambda, k = np.array([5.0, 5.0]), np.array([20.0, 20.0])
    controller = nc.SlotineLiController(
        nc.SlotineLiConfig(Lambda=Lambda, k=k, Gamma=np.zeros((9, 9))), nominal_model())
    log, states = run(controller)
    tau, theta, _ = ob.slotine_li(model_params, Lambda, k, np.zeros((9, 9)), DT, *states)
    assert max_dev(log.tau, tau) <= TOL
    np.testing.assert_array_equal(controller.theta_hat, ob.theta_of(model_params))


# ---------------------------------------------------------------------------------------------
# Config errors (ValueError naming the field), for two joints and for n


@pytest.mark.parametrize("cls", ["PDGravityConfig", "ComputedTorqueConfig"])
@pytest.mark.parametrize("field", ["kp", "kd"])
@pytest.mark.parametrize("bad", [-1.0, np.nan, np.inf])
def test_pd_gravity_and_computed_torque_refuse_bad_gains(cls, field, bad):
    with pytest.raises(ValueError, match=f"{cls}.{field}"):
        getattr(nc, cls)(**{field: [1.0, bad]})
    with pytest.raises(ValueError, match=f"{cls}.{field}"):
        getattr(nc, cls)(3, **{field: [1.0, 2.0, bad]})


@pytest.mark.parametrize("field", ["Lambda", "k"])
def test_slotine_li_refuses_bad_gains(field):
    config = nc.SlotineLiConfig(**{field: [1.0, -2.0]}, Gamma=np.eye(9))
    with pytest.raises(ValueError, match=f"SlotineLiConfig.{field}"):
        nc.SlotineLiController(config, nominal_model())
    with pytest.raises(ValueError, match=f"SlotineLiConfig.{field}"):
        config.validate(9)


def test_slotine_li_gamma_must_be_the_models_size_and_psd():
    with pytest.raises(ValueError, match="SlotineLiConfig.Gamma"):  # the default: empty
        nc.SlotineLiController(nc.SlotineLiConfig(), nominal_model())
    with pytest.raises(ValueError, match="SlotineLiConfig.Gamma"):
        nc.SlotineLiController(nc.SlotineLiConfig(Gamma=np.eye(8)), nominal_model())
    indefinite = np.eye(9)
    indefinite[2, 2] = -1.0
    with pytest.raises(ValueError, match="SlotineLiConfig.Gamma"):
        nc.SlotineLiController(nc.SlotineLiConfig(Gamma=indefinite), nominal_model())
    # Γ is p x p, not joint-sized, in the n-joint family too
    config = nc.SlotineLiConfig(2, Gamma=np.eye(9))
    assert config.Gamma.shape == (9, 9)
    with pytest.raises(ValueError, match="SlotineLiConfig.Gamma"):
        config.validate(12)
    config.validate(9)


def test_slotine_li_box_must_hold_the_models_parameters():
    theta = nominal_model().parameters
    ok = dict(Gamma=np.eye(9), theta_min=theta - 1, theta_max=theta + 1)
    nc.SlotineLiController(nc.SlotineLiConfig(**ok), nominal_model())
    for bad, field in ((dict(ok, theta_min=theta[:8] - 1), "theta_min"),
                       (dict(ok, theta_max=np.full(9, np.nan)), "theta_min"),
                       (dict(ok, theta_min=theta + 0.5), "theta_min, theta_max")):
        with pytest.raises(ValueError, match=f"SlotineLiConfig.{field}"):
            nc.SlotineLiController(nc.SlotineLiConfig(**bad), nominal_model())


@pytest.mark.parametrize("kind", ["PDGravity", "ComputedTorque", "SlotineLi"])
def test_the_two_link_model_takes_two_joint_configs_only(kind):
    """The closed-form model is a fixed-size two-joint one: a config of another joint count is
    refused, naming the model and the count, before any controller is built."""
    config = getattr(nc, f"{kind}Config")(3)
    message = "model: a two-joint model, but the config has n_joints = 3"
    with pytest.raises(ValueError, match=message):
        getattr(nc, f"{kind}Controller")(config, nominal_model())
    assert isinstance(nominal_model(), nc.TwoJointNominalModel)
    assert not isinstance(nominal_model(), nc.NominalModel)  # the fixed-size family's base


def test_model_errors_are_checked():
    truth = nc.ArmParams()
    for field, bad in (("mass_scale", 0.0), ("mass_scale", np.nan), ("friction_scale", -1.0)):
        with pytest.raises(ValueError, match=f"ModelErrors.{field}"):
            nc.ModelErrors(**{field: bad})
    errors = nc.ModelErrors()
    errors.mass_scale = -2.0  # attributes are not checked as they are set: the model checks
    with pytest.raises(ValueError, match="ModelErrors.mass_scale"):
        nc.TwoLinkNominalModel.with_errors(truth, errors)


@needs_robots
def test_robot_nominal_model_binds_and_a_wrong_joint_count_is_refused():
    from neurocore import _robot, robots

    arm = robots.load("two_link")
    model = _robot.RobotNominalModel.of(arm, nc.ModelErrors(mass_scale=1.2))
    assert isinstance(model, nc.NominalModel)
    n = arm.n_joints
    assert model.n_joints == n and model.parameter_count == 12 * n
    # exact errors: the model's inverse dynamics is the robot's
    exact = _robot.RobotNominalModel.of(arm)
    q, qd, a = np.array([0.3, -0.5]), np.array([1.0, 0.4]), np.array([-2.0, 0.7])
    assert max_dev(exact.inverse_dynamics(q, qd, a), arm.inverse_dynamics(q, qd, a)) < 1e-9
    assert max_dev(model.gravity(q), 1.2 * exact.gravity(q)) < 1e-9
    with pytest.raises(ValueError, match="PDGravity model"):
        nc.PDGravityController(nc.PDGravityConfig(n + 1), model)
    with pytest.raises(ValueError, match="ModelErrors.mass_scale"):
        _robot.RobotNominalModel.of(arm, nc.ModelErrors(mass_scale=-1.0))
    c = nc.PDGravityController(nc.PDGravityConfig(n), model)
    assert isinstance(c.model, _robot.RobotNominalModel)  # a copy, of the derived type


def test_the_docs_example_runs_and_adaptation_pays_under_model_error(capsys):
    """docs/baselines.md's example, as printed there: under its model error (masses +20 %,
    payload unknown) the adaptive law tracks best and PD + gravity worst over the last 2.5 s."""
    from pathlib import Path

    page = (Path(__file__).resolve().parents[2] / "docs" / "baselines.md").read_text()
    # the page's second example: the low-level one (the first is the Scenario kinds')
    code = page.split("## The controllers themselves", 1)[1].split("```python\n", 1)[1] \
        .split("```", 1)[0]
    namespace = {}
    exec(compile(code, "docs/baselines.md", "exec"), namespace)
    assert capsys.readouterr().out == "True\n"
    rms = namespace["rms"]
    assert set(rms) == {"pd_gravity", "computed_torque", "slotine_li"}
    assert 0.005 < rms["slotine_li"] < 0.02 and 0.1 < rms["pd_gravity"] < 0.3  # the page's words
    assert rms["slotine_li"] < rms["computed_torque"] < rms["pd_gravity"]
