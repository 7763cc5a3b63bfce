"""Scenarios to TOML and back: every field reachable, enums by name, bad keys refused by place."""

from pathlib import Path

import numpy as np
import pytest

import neurocore as nc
from neurocore import scenario_toml


def everything_changed() -> nc.Scenario:
    """A scenario none of whose fields keeps its default (checked by the test below)."""
    safety = nc.SafetyConfig(torque_limit=[50.0, 30.0], measurement_bound=500.0,
                             fault_torque=nc.FaultTorque.zero, max_hold_ticks=7,
                             safe_torque=[1.0, -1.0], recovery_ticks=9)
    identifier = nc.IdentifierConfig(
        structure=nc.IdentifierStructure.series_parallel, A=[[-3.0, 0.1], [0.0, -2.5]],
        gain_source=nc.GainSource.solved,
        sigma_a=[1.5, 2.5], sigma_b=[0.6, 0.7], sigma_c=[0.1, 0.2], Lambda=[2.0, 3.0],
        K_bar=[[2.0, 0.0], [0.0, 3.0]], K=[[2.0, 0.1], [0.1, 2.0]],
        W_bar=[[0.4, 0.0], [0.0, 0.4]], Lambda_f=[[3.0, 0.0], [0.0, 3.0]],
        D_sigma=[[0.1, 0.0], [0.0, 0.1]], Q0=[[2.0, 0.0], [0.0, 2.0]], eta_bar=0.5,
        xhat0=[0.1, -0.1], W0=[[0.1, 0.2], [0.3, 0.4]], leakage=0.01, w_max=100.0,
        xhat_bound=1e5, w_bound=1e5)
    controller = nc.HybridConfig(identifier=identifier, k=12.0, delta=0.05,
                                 Qc=[[2.0, 0.0], [0.0, 3.0]], switching=nc.SwitchingLaw.sign,
                                 learning=False, neural_term=False, safety=safety,
                                 u1_regressor=nc.U1Regressor.xhat)
    arm = nc.ArmParams(m1=1.1, m2=2.2, l1=1.2, l2=0.9, r1=0.6, r2=0.4, m_load=0.5, g=9.7,
                       nu=[0.3, 0.2], kappa=[0.1, 0.2], friction_model=nc.FrictionModel.smooth,
                       friction_epsilon=0.02)
    observer = nc.IdentifierConfig(leakage=0.02, W0=[[0.0, 0.1], [0.1, 0.0]])
    disturbance = nc.Disturbance(constant=[0.1, 0.2], sine_amplitude=[0.3, 0.4],
                                 sine_frequency=[2.0, 3.0], step=[0.5, 0.6], step_time=0.25,
                                 random_std=[0.1, 0.1], random_bandwidth=20.0)
    sim = nc.SimConfig(dt=2e-4, duration=0.5, log_every=3,
                       integrator=nc.Integrator.semi_implicit_euler, q0=[0.1, 0.2],
                       qd0=[0.3, 0.4], noise_std_q=[1e-3, 2e-3], noise_std_qd=[3e-3, 4e-3],
                       disturbance=disturbance, seed=2**63 + 5, max_log_bytes=2**30,
                       control_every=3, actuator_time_constant=1e-3,
                       torque_rate_limit=[1e3, 2e3])  # encoder_resolution: see ENCODER
    reference = nc.SampledReference([0.0, 0.5, 1.0], [[0.0, 0.0], [0.5, 0.1], [0.0, 0.2]])
    return nc.Scenario(name="everything", controller=controller, arm=arm, reference=reference,
                       observer=observer, sim=sim, settle_time=0.1,
                       model_errors=nc.ModelErrors(mass_scale=1.3, payload_known=False,
                                                   friction_scale=0.0))


# The one field everything_changed() cannot change: an encoder (its velocity the difference
# quotient of its counts) refuses velocity noise, which everything_changed() has; this scenario
# changes it instead, and the round trip below covers it.
def encoder_scenario():
    return nc.Scenario(sim=nc.SimConfig(encoder_resolution=2 * np.pi / 4096,
                                        noise_std_q=[1e-4, 1e-4]))


def leaves(data, prefix=""):
    for key, value in data.items():
        if isinstance(value, dict):
            yield from leaves(value, f"{prefix}{key}.")
        else:
            yield f"{prefix}{key}", value


def test_the_everything_scenario_changes_every_field():
    s = everything_changed()
    changed = dict(leaves(scenario_toml.scenario_to_dict(s)))
    default = dict(leaves(scenario_toml.scenario_to_dict(nc.Scenario())))  # no observer
    # a hybrid controller is the default kind (a PD one has fewer fields)
    assert [k for k, v in default.items() if changed.get(k) == v] == [
        "controller.type", "sim.encoder_resolution"]
    encoded = dict(leaves(scenario_toml.scenario_to_dict(encoder_scenario())))
    assert encoded["sim.encoder_resolution"] != default["sim.encoder_resolution"]
    assert s.observer is not None and s.observer != nc.IdentifierConfig()
    # and every field of every config is in the file
    def count(config):
        return sum(count(v) if scenario_toml.is_value_type(v) else 1
                   for k, v in config.__getstate__().items() if k != "n_joints")  # the arm's
    fields = (2 + 1 + count(s.controller) + count(s.arm) + 3 + count(s.observer)
              + count(s.sim) + count(s.model_errors))
    assert len(changed) == fields


@pytest.mark.parametrize("make", [
    lambda: everything_changed(),
    lambda: encoder_scenario(),
    *[lambda kind=kind: nc.Scenario.paper(kind) for kind in nc.scenario.PAPER_CONTROLLERS],
    lambda: nc.Scenario.paper("hybrid", structure="series_parallel", learning=False),
    lambda: nc.Scenario(controller=nc.HybridConfig(
        identifier=nc.IdentifierConfig(structure=nc.IdentifierStructure.series_parallel),
        u1_regressor=nc.U1Regressor.xhat)),
    lambda: nc.Scenario(reference=nc.ConstantReference([0.5, -0.5])),
    lambda: nc.Scenario(reference=nc.PointToPointReference([0.5, -0.5], [1.0, 0.25], 1.5, 0.5)),
    lambda: nc.Scenario(reference=nc.SinusoidReference([1, 2], [3, 4], [5, 6], [7, 8])),
])
def test_round_trip_gives_an_equal_scenario(make, tmp_path):
    s = make()
    text = s.to_toml()
    assert nc.Scenario.from_toml_string(text) == s
    s.to_toml(tmp_path / "s.toml")
    assert nc.Scenario.from_toml(tmp_path / "s.toml") == s
    assert nc.Scenario.from_toml(str(tmp_path / "s.toml")) == s


def test_enums_are_written_by_name_and_inf_as_inf():
    text = everything_changed().to_toml()
    assert 'switching = "sign"' in text and 'integrator = "semi_implicit_euler"' in text
    assert 'kind = "sampled"' in text and 'type = "hybrid"' in text
    assert 'u1_regressor = "xhat"' in text
    assert "torque_limit = [\n" in text or "torque_limit = [50.0, 30.0]" in text
    assert "inf" in nc.Scenario().to_toml()  # the default torque limit is off: inf


def test_keys_left_out_keep_their_defaults():
    s = nc.Scenario.from_toml_string('[sim]\nseed = 4\n[controller]\nk = 3.0\n')
    assert s.sim.seed == 4 and s.controller.k == 3.0
    assert s.controller.delta == nc.HybridConfig().delta and s.arm == nc.ArmParams()
    assert s.reference == nc.SinusoidReference.paper() and s.observer is None
    pd = nc.Scenario.from_toml_string('[controller]\ntype = "pd"\nkp = 10.0\n')
    assert pd.controller == nc.PDConfig(kp=10.0)
    ref = nc.Scenario.from_toml_string('[reference]\nkind = "sinusoid"\noffset = [1.0, 2.0]\n')
    assert ref.reference.offset.tolist() == [1.0, 2.0]
    assert ref.reference.amplitude.tolist() == nc.SinusoidReference.paper().amplitude.tolist()


@pytest.mark.parametrize("text, message", [
    ("[controller]\nkk = 1.0\n", "unknown key 'controller.kk'"),
    ("[controller.safety]\nlimit = 1.0\n", "unknown key 'controller.safety.limit'"),
    ("[controller.identifier]\nAA = 1.0\n", "unknown key 'controller.identifier.AA'"),
    ("[sim.disturbance]\nsine_hz = 1.0\n", "unknown key 'sim.disturbance.sine_hz'"),
    ("[observer]\nfoo = 1\n", "unknown key 'observer.foo'"),
    ("[arm]\nmass = 1\n", "unknown key 'arm.mass'"),
    ("durationn = 3\n", "unknown key 'durationn'"),
    ('[reference]\nkind = "constant"\nvalue = [0, 0]\n', "unknown key 'reference.value'"),
    ('[reference]\nkind = "square"\n', "reference.kind must be one of"),
    ('[reference]\nkind = "sampled"\nt = [0.0, 1.0]\n', "a sampled reference needs q"),
    ('[controller]\ntype = "mpc"\n', "controller.type must be one of pd, hybrid"),
    ('[sim]\nintegrator = "rk5"\n', "sim.integrator: 'rk5' is no Integrator (rk4, "),
    ('[controller]\nswitching = "Sign"\n', "controller.switching: 'Sign' is no SwitchingLaw"),
    ('[controller]\nu1_regressor = "qbar"\n',
     "controller.u1_regressor: 'qbar' is no U1Regressor (identifier, xhat)"),
    ("[sim]\ndt = -1.0\n", "SimConfig.dt"),
    ("[arm]\nm1 = -1.0\n", "ArmParams.m1"),
    ("[sim]\nq0 = 1.0\n", "sim: SimConfig.q0: expected 2 values"),
    ("settle_time = -1.0\n", "Scenario.settle_time"),
])
def test_bad_files_are_refused_with_the_place_and_value(text, message):
    with pytest.raises(ValueError) as err:
        nc.Scenario.from_toml_string(text)
    assert message in str(err.value)


@pytest.mark.parametrize("text, message", [
    ('[sim]\ndt = "fast"\n', "SimConfig.dt: expected a real number, got 'fast'"),
    ("[sim]\nintegrator = 1\n", "sim.integrator: expected the name of a Integrator"),
    ("[controller]\nu1_regressor = 1\n",
     "controller.u1_regressor: expected the name of a U1Regressor"),
    ("sim = 3\n", "sim: expected a table"),
    ('[controller.safety]\nmax_hold_ticks = 1.5\n', "SafetyConfig.max_hold_ticks"),
])
def test_wrong_types_are_refused_naming_the_field(text, message):
    with pytest.raises(TypeError) as err:
        nc.Scenario.from_toml_string(text)
    assert message in str(err.value)


def test_from_toml_refuses_text_for_a_path():
    with pytest.raises(ValueError, match="from_toml_string"):
        nc.Scenario.from_toml(nc.Scenario().to_toml())


def test_a_file_runs_like_the_scenario_it_holds(tmp_path):
    s = nc.Scenario.paper("hybrid", duration=0.3, noise_std_q=[1e-3, 1e-3], seed=11,
                          settle_time=0.1, disturbance=nc.Disturbance(random_std=[0.5, 0.5]))
    s.to_toml(tmp_path / "s.toml")
    a, b = nc.simulate(s), nc.simulate(nc.Scenario.from_toml(tmp_path / "s.toml"))
    np.testing.assert_array_equal(a.q, b.q)
    assert a.metrics() == b.metrics()


def test_scenario_repr_shows_only_what_differs_from_the_defaults():
    paper = repr(nc.Scenario.paper("hybrid"))
    assert len(paper) < 300, paper
    assert "controller=HybridConfig()" in paper and "sim=SimConfig(log_every=10)" in paper
    assert "observer=None" in paper and "reference=SinusoidReference(" in paper
    pd = repr(nc.Scenario.paper("pd", seed=4, k=None))
    assert "observer=IdentifierConfig()" in pd and "seed=4" in pd
    full = repr(everything_changed())
    for part in ("k=12.0", "switching=SwitchingLaw.sign", "torque_limit=[50.0, 30.0]",
                 "max_hold_ticks=7", "structure=IdentifierStructure.series_parallel",
                 "disturbance=Disturbance(constant=[0.1, 0.2]", "SampledReference(3 samples"):
        assert part in full, part


# a scenario file names its model relative to its own folder: the folder can move

def _robot_support():
    from robot_support import HAVE_MUJOCO, HAVE_ROBOTS

    return HAVE_ROBOTS, HAVE_MUJOCO


def _arm_of(engine, path):
    if engine == "mujoco":
        from neurocore import mujoco

        return mujoco.MujocoArm.from_file(path)
    return nc.robots.RobotArm.from_urdf(path)


@pytest.mark.parametrize("engine, key", [("pinocchio", "urdf"), ("mujoco", "mjcf")])
@pytest.mark.parametrize("model_dir, written", [(".", "arm.urdf"),
                                                ("../models", "../models/arm.urdf")])
def test_a_saved_scenario_survives_a_move_of_its_folder(tmp_path, engine, key, model_dir,
                                                        written):
    import shutil

    have_robots, have_mujoco = _robot_support()
    if not (have_robots and (engine == "pinocchio" or have_mujoco)):
        pytest.skip(f"no {engine} arm here")
    project = tmp_path / "project"
    (project / "scenarios").mkdir(parents=True)
    model = (project / "scenarios" / model_dir / "arm.urdf").resolve()
    model.parent.mkdir(parents=True, exist_ok=True)
    model.write_text(nc.robots.urdf_path("two_link").read_text())
    s = nc.Scenario.paper("hybrid", arm=_arm_of(engine, model), duration=0.2, settle_time=0.1)
    text = s.to_toml(project / "scenarios" / "s.toml")
    table = scenario_toml.tomllib.loads(text)["arm"]
    assert table[key] == written  # relative to the file's folder, with /
    assert scenario_toml.tomllib.loads(s.to_toml())["arm"][key] == str(model)  # text: absolute
    before = nc.simulate(s).metrics()

    moved = tmp_path / "elsewhere" / "moved"
    moved.parent.mkdir()
    shutil.move(str(project), str(moved))
    assert not model.exists()
    loaded = nc.Scenario.from_toml(moved / "scenarios" / "s.toml")
    path = loaded.arm.xml_path if engine == "mujoco" else loaded.arm.urdf_path
    assert Path(path).resolve() == (moved / "scenarios" / model_dir / "arm.urdf").resolve()
    after = nc.simulate(loaded).metrics()
    assert after == before and after["ticks"] == 2000  # the same run


def test_a_model_path_through_a_symlinked_folder_is_relative_to_the_real_one(tmp_path):
    """load() resolves the file's folder, so the relative path is taken between resolved
    paths: through a symlink, '..' leads where the file is read from."""
    real = tmp_path / "real" / "scenarios"
    real.mkdir(parents=True)
    (tmp_path / "link").symlink_to(tmp_path / "real")
    model = tmp_path / "models" / "arm.urdf"
    model.parent.mkdir()
    model.write_text("<robot/>")
    text = scenario_toml.model_path_text(model, tmp_path / "link" / "scenarios")
    assert text == "../../models/arm.urdf"
    assert ((tmp_path / "link" / "scenarios").resolve() / text).resolve() == model
    assert scenario_toml.model_path_text(model) == str(model)  # no base: absolute


def test_an_error_in_a_scenario_file_names_the_file_and_the_place(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("[controller]\nkk = 1.0\n")
    with pytest.raises(ValueError, match=r"bad\.toml: unknown key 'controller\.kk'"):
        nc.Scenario.from_toml(path)
    path.write_text("[sim]\ndt = 'fast'\n")
    with pytest.raises(TypeError, match=r"bad\.toml: sim: .*dt"):
        nc.Scenario.from_toml(path)
