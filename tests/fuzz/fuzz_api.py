"""atheris fuzz target for the layers around the tick: the public Python API, TOML scenario
files, the command line (in-process) and result files, driven with hostile values (sizes, bools,
masked arrays, complex numbers, NaN, huge numbers, deep nesting, paths).

The contract each input must keep:
- the API refuses a bad value with ValueError or TypeError (ConfigError is a ValueError); a
  bool, complex or masked value where a number is meant is always refused;
- ``neurocore.cli.main`` returns 0 or 2 (argparse's own usage errors exit with 2), prints at
  most one ``neurocore: error:`` line, and writes only inside ``--out``;
- ``load_result`` returns a SimResult or raises ValueError, whatever the bytes;
- ``simulate`` of every controller kind (the model-based baselines pd_gravity, computed_torque
  and slotine_li among them) on every kind of arm (the paper's ArmParams, RobotArms of 1 to 7
  joints from URDF text and the shipped UR5 and Panda, MujocoArms, Python Plants of 1 to 8
  joints), with hostile model errors, payloads and gains, returns a SimResult whose torque is
  finite, or raises ValueError or TypeError (a kind that needs a nominal model on an arm
  without one: ValueError naming it).
A crash (a signal), another exception type or a broken contract is a finding. Run:
python tests/fuzz/fuzz_api.py -max_total_time=30 (make test-fuzz does).
"""

import contextlib
import io
import math
import os
import struct
import sys
import tempfile
import zipfile
from pathlib import Path

import atheris

with atheris.instrument_imports():
    import numpy as np

    import neurocore as nc
    from neurocore import cli

SPECIALS = (0.0, -0.0, 1.0, -1.0, 1e-300, 1e300, -1e300, math.inf, -math.inf, math.nan)
WORK = Path(tempfile.mkdtemp(prefix="neurocore-fuzz-api-"))
SANDBOX = WORK / "sandbox"  # the working directory; nothing but --out may appear in it
OUT = SANDBOX / "out"
SANDBOX.mkdir()  # the CLI runs in it (relative paths land there), the fuzzer where it started
KNOWN = {"sandbox", "seed.npz", "result.npz", "scenario.toml"}  # this file's own, in WORK
SEED_RESULT = WORK / "seed.npz"
nc.simulate(nc.Scenario.paper("pd", duration=0.01, log_every=1)).save(SEED_RESULT)
SEED_BYTES = SEED_RESULT.read_bytes()

#: the configs whose fields are fuzzed, and their fields
CONFIGS = [nc.SimConfig, nc.HybridConfig, nc.PDConfig, nc.IdentifierConfig, nc.ArmParams,
           nc.SafetyConfig, nc.Disturbance, nc.ModelErrors, nc.PDGravityConfig,
           nc.ComputedTorqueConfig, nc.SlotineLiConfig]
FIELDS = {cls: sorted(cls().__getstate__()) for cls in CONFIGS}
#: the fields a built config lets one assign (n_joints is given at construction only)
SETTABLE = {cls: {name for name in FIELDS[cls] if getattr(cls, name).fset is not None}
            for cls in CONFIGS}


def floats(fdp, n):
    out = []
    for _ in range(n):
        if fdp.ConsumeBool():
            out.append(SPECIALS[fdp.ConsumeIntInRange(0, len(SPECIALS) - 1)])
        else:
            out.append(struct.unpack("d", fdp.ConsumeBytes(8).ljust(8, b"\0"))[0])
    return out


def must_refuse(value) -> bool:
    """A value no numeric field may take: a bool, a complex or a masked one."""
    if isinstance(value, np.ma.MaskedArray):
        return True
    if isinstance(value, (bool, np.bool_, complex, np.complexfloating)):
        return True
    if isinstance(value, np.ndarray) and value.dtype.kind in "bc":
        return True
    return False


def hostile(fdp, depth=0):
    """One hostile Python value."""
    kind = fdp.ConsumeIntInRange(0, 17)
    n = fdp.ConsumeIntInRange(0, 3)
    if kind == 0:
        return fdp.ConsumeBool()
    if kind == 1:
        return np.bool_(fdp.ConsumeBool())
    if kind == 2:
        return complex(*floats(fdp, 2))
    if kind == 3:
        return np.ma.masked_array(floats(fdp, n), mask=[fdp.ConsumeBool() for _ in range(n)])
    if kind == 4:
        return np.array(floats(fdp, n)) + 1j
    if kind == 5:
        return np.ones(n, dtype=bool)
    if kind == 6:
        return floats(fdp, 1)[0]
    if kind == 7:
        return fdp.ConsumeIntInRange(-(2**70), 2**70)
    if kind == 8:
        return fdp.ConsumeUnicodeNoSurrogates(8)
    if kind == 9:
        return None
    if kind == 10:
        return np.array(floats(fdp, n * n)).reshape(n, n)
    if kind == 11:
        return floats(fdp, n)
    if kind == 12 and depth < 3:
        return [hostile(fdp, depth + 1) for _ in range(n)]
    if kind == 13:
        return np.array([object()] * n, dtype=object)
    if kind == 14:
        return np.zeros((n, n, n))
    if kind == 15:
        return b"\0" * n
    if kind == 16:
        return {"nu": hostile(fdp, depth + 1)} if depth < 3 else {}
    return np.ma.masked


def fuzz_field(fdp):
    cls = CONFIGS[fdp.ConsumeIntInRange(0, len(CONFIGS) - 1)]
    name = FIELDS[cls][fdp.ConsumeIntInRange(0, len(FIELDS[cls]) - 1)]
    value = hostile(fdp)
    if fdp.ConsumeBool() or name not in SETTABLE[cls]:
        cls(**{name: value})
    else:
        setattr(cls(), name, value)
    # accepted: it must not be one that is always refused (bool fields take bools)
    default = cls().__getstate__()[name]
    if not isinstance(default, bool):
        assert not must_refuse(value), f"{cls.__name__}.{name} accepted {value!r}"


def fuzz_solvers(fdp):
    A, R, Q = hostile(fdp), hostile(fdp), hostile(fdp)
    P = nc.solve_riccati(A, R, Q)
    assert not any(must_refuse(x) for x in (A, R, Q)), "solve_riccati took a bool/complex/mask"
    assert np.all(np.isfinite(P))


TOML_VALUES = ("1", "-1", "0", "1e400", "-1e400", "nan", "inf", "true", '"x"', "[]", "[1, 2]",
               "[[1, 2], [3, 4]]", "[true, false]", '"../../x"', '"/tmp/x"', "{}", "1e-300",
               "9999999999999999999999", '"pd_gravity"', '"computed_torque"', '"slotine_li"')
TOML_KEYS = ("name", "settle_time", "controller.k", "controller.delta", "controller.type",
             "sim.duration", "sim.dt", "sim.log_every", "sim.q0", "sim.seed", "sim.max_log_bytes",
             "arm.m1", "arm.nu", "observer.eta_bar", "reference.kind", "reference.q",
             "model_errors.mass_scale", "model_errors.payload_known",
             "model_errors.friction_scale", "controller.kp", "controller.Gamma", "unknown")


def toml_text(fdp) -> str:
    tables = {"": {}, "sim": {}}
    for _ in range(fdp.ConsumeIntInRange(0, 5)):
        key = TOML_KEYS[fdp.ConsumeIntInRange(0, len(TOML_KEYS) - 1)]
        value = TOML_VALUES[fdp.ConsumeIntInRange(0, len(TOML_VALUES) - 1)]
        table, _, field = key.rpartition(".")
        tables.setdefault(table, {})[field] = value
    if tables["sim"].get("duration") not in ("1e-300", "0", "-1", "nan", "true", '"x"'):
        tables["sim"]["duration"] = "0.01"  # bounded time per input
    lines = [f"{k} = {v}" for k, v in tables.pop("").items()]
    for table, values in tables.items():
        lines.append(f"[{table}]")
        lines += [f"{k} = {v}" for k, v in values.items()]
    text = "\n".join(lines) + "\n"
    if fdp.ConsumeBool():  # deeply nested
        depth = fdp.ConsumeIntInRange(1, 5000)
        text = "x = " + "[" * depth + "]" * depth + "\n" + text
    return text


def run_cli(argv) -> None:
    """cli.main in-process: 0 or 2, one error line at most, nothing outside --out."""
    err = io.StringIO()
    start = os.getcwd()
    os.chdir(SANDBOX)
    try:
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
            code = cli.main(argv)
    except SystemExit as e:  # argparse: a usage error
        code = e.code
    finally:
        os.chdir(start)
    assert code in (0, 2), (argv, code, err.getvalue())
    errors = [line for line in err.getvalue().splitlines() if line.startswith("neurocore:")]
    assert len(errors) <= 1 and "Traceback" not in err.getvalue(), err.getvalue()
    outside = (set(os.listdir(SANDBOX)) - {"out"}) | (set(os.listdir(WORK)) - KNOWN)
    assert not outside, f"the CLI wrote outside --out: {outside}"


def fuzz_toml_cli(fdp):
    path = WORK / "scenario.toml"
    path.write_text(toml_text(fdp))
    argv = ["simulate", "--config", str(path)]
    if fdp.ConsumeBool():
        argv += ["--out", str(OUT)]
    run_cli(argv)


CLI_VALUES = ("0", "-1", "nan", "inf", "1e300", "x", "", "0.01", "2", "True", "../x", "/",
              "pd_gravity", "computed_torque", "slotine_li")


def fuzz_cli_options(fdp):
    argv = ["simulate", "--duration", "0.01"]
    for _ in range(fdp.ConsumeIntInRange(0, 3)):
        option = ("--duration", "--k", "--delta", "--settle-time", "--log-every",
                  "--controller", "--structure", "--mass-scale",
                  "--friction-scale")[fdp.ConsumeIntInRange(0, 8)]
        value = CLI_VALUES[fdp.ConsumeIntInRange(0, len(CLI_VALUES) - 1)]
        if option == "--duration" and value not in ("0", "-1", "nan", "x", ""):
            value = "0.01"  # bounded time per input
        argv += [option, value]
    run_cli(argv)


def fuzz_load_result(fdp):
    data = bytearray(SEED_BYTES)
    for _ in range(fdp.ConsumeIntInRange(0, 8)):
        at = fdp.ConsumeIntInRange(0, len(data) - 1)
        data[at] = fdp.ConsumeIntInRange(0, 255)
    if fdp.ConsumeBool():
        data = data[:fdp.ConsumeIntInRange(0, len(data))]
    path = WORK / "result.npz"
    path.write_bytes(bytes(data))
    if fdp.ConsumeBool():  # a member swapped for a hostile array
        name = ("tau", "t", "ticks", "W", "status", "scenario")[fdp.ConsumeIntInRange(0, 5)]
        value = hostile(fdp)
        with zipfile.ZipFile(SEED_RESULT) as src, zipfile.ZipFile(path, "w") as dst:
            for info in src.infolist():
                if info.filename != f"{name}.npy":
                    dst.writestr(info, src.read(info))
            buffer = io.BytesIO()
            try:
                np.save(buffer, np.asarray(value), allow_pickle=False)
            except ValueError:
                return
            dst.writestr(f"{name}.npy", buffer.getvalue())
    try:
        nc.load_result(path)
    except ValueError:
        pass


KINDS = tuple(nc.registry.KINDS)  # pd, hybrid, ..., pd_gravity, computed_torque, slotine_li


def chain_urdf(n: int) -> str:
    """A serial arm of n revolute joints (alternating axes), links of 0.3 m and 1 kg."""
    links = ['<link name="base"/>']
    joints = []
    for i in range(n):
        links.append(
            f'<link name="l{i}"><inertial><origin xyz="0 0 0.15"/><mass value="1.0"/>'
            '<inertia ixx="0.01" iyy="0.01" izz="0.002" ixy="0" ixz="0" iyz="0"/></inertial>'
            '</link>')
        parent = "base" if i == 0 else f"l{i - 1}"
        axis = ("0 0 1", "0 1 0")[i % 2]
        joints.append(
            f'<joint name="j{i}" type="revolute"><parent link="{parent}"/><child link="l{i}"/>'
            f'<origin xyz="0 0 {0.3 if i else 0.0}"/><axis xyz="{axis}"/>'
            '<limit lower="-3" upper="3" effort="100" velocity="5"/></joint>')
    return f'<robot name="chain{n}">' + "".join(links + joints) + "</robot>"


class PythonJoints(nc.Plant):
    """n damped joints in Python: q'' = tau - q' (a plant without a nominal model)."""

    def __init__(self, n):
        super().__init__(n)

    def step(self, q, qd, tau, dt):
        qd = qd + dt * (tau - qd)
        return q + dt * qd, qd


def _arms():
    """name -> a function building that arm (payload: None or (mass, offset) for a RobotArm),
    for the arms this installation can build."""
    arms = {"paper": lambda payload: nc.ArmParams()}
    arms.update({f"python{n}": (lambda payload, n=n: PythonJoints(n)) for n in range(1, 9)})
    try:
        nc.robots._extension()
    except ImportError:
        return arms

    def robot(text):
        def build(payload):
            extra = {} if payload is None else {"payload": dict(mass=payload[0],
                                                                offset=payload[1])}
            return nc.RobotArm.from_urdf_string(text, **extra)
        return build

    arms.update({f"chain{n}": robot(chain_urdf(n)) for n in range(1, 8)})
    for name in ("two_link", "ur5", "panda"):
        try:
            arms[name] = robot(nc.robots.urdf_path(name).read_text())
        except ImportError:  # example-robot-data missing
            pass
    try:
        from neurocore import mujoco

        mujoco._extension()
        arms["mujoco_two_link"] = lambda payload: mujoco.load("two_link")
        if "ur5" in arms:
            arms["mujoco_ur5"] = lambda payload: mujoco.load("ur5")
    except ImportError:
        pass
    return arms


ARMS = _arms()
ARM_NAMES = sorted(ARMS)
_DESIGNS = {}  # arm name -> its RobotDesign (the design costs ~0.1 s: once per arm)


def _design(name, arm):
    if name not in _DESIGNS:
        _DESIGNS[name] = nc.design(arm, horizon=1.0, grid_step=0.1) \
            if nc.robot_design.designable(arm) and arm.n_joints != 2 else False
    return _DESIGNS[name]


def fuzz_controllers_on_arms(fdp):
    """Every controller kind on every kind of arm, with hostile model errors, payloads, gains."""
    kind = KINDS[fdp.ConsumeIntInRange(0, len(KINDS) - 1)]
    name = ARM_NAMES[fdp.ConsumeIntInRange(0, len(ARM_NAMES) - 1)]
    payload = None
    if (name.startswith("chain") or name in ("two_link", "ur5", "panda")) and fdp.ConsumeBool():
        mass, *offset = floats(fdp, 4)
        payload = (mass, offset)
    arm = ARMS[name](payload)
    n = getattr(arm, "n_joints", 2)
    errors = {}
    for field in ("mass_scale", "friction_scale"):
        if fdp.ConsumeBool():
            errors[field] = floats(fdp, 1)[0]
    if fdp.ConsumeBool():
        errors["payload_known"] = fdp.ConsumeBool()
    options = dict(duration=0.002 * fdp.ConsumeIntInRange(1, 5), log_every=1, settle_time=0.0)
    design = _design(name, arm) if fdp.ConsumeBool() else False
    scenario = nc.Scenario.paper(kind, arm=arm, design=design or False,
                                 model_errors=nc.ModelErrors(**errors), **options)
    if fdp.ConsumeBool():  # one gain of the controller set to a hostile value
        config = scenario.controller
        gains = sorted(k for k, v in config.__getstate__().items()
                       if isinstance(v, (float, np.ndarray)) and k != "n_joints")
        if gains:
            field = gains[fdp.ConsumeIntInRange(0, len(gains) - 1)]
            value = hostile(fdp) if fdp.ConsumeBool() else floats(fdp, 1)[0]
            setattr(config, field, value)
            scenario = nc.Scenario(**{f: getattr(scenario, f) for f in
                                      ("name", "controller", "arm", "reference", "observer",
                                       "sim", "settle_time", "model_errors")})
    result = nc.simulate(scenario)
    assert result.tau.shape == (len(result.t), n), (name, kind, result.tau.shape)
    assert np.all(np.isfinite(result.tau)), f"{kind} on {name} logged a non-finite torque"
    if not result.diverged and len(result.t):
        result.metrics()
    if fdp.ConsumeBool():  # a thread pool's run and its table, for every arm kind
        frame = nc.sweep([scenario], progress=False, on_error="keep").to_dataframe()
        assert len(frame) == 1


def one_input(data: bytes) -> None:
    fdp = atheris.FuzzedDataProvider(data)
    target = fdp.ConsumeIntInRange(0, 5)
    try:
        if target == 0:
            fuzz_field(fdp)
        elif target == 1:
            fuzz_solvers(fdp)
        elif target == 2:
            fuzz_toml_cli(fdp)
        elif target == 3:
            fuzz_cli_options(fdp)
        elif target == 4:
            fuzz_load_result(fdp)
        else:
            fuzz_controllers_on_arms(fdp)
    except (ValueError, TypeError):
        pass  # refused with a clear error: the wanted outcome for bad input


if __name__ == "__main__":
    atheris.Setup(sys.argv, one_input)
    atheris.Fuzz()
