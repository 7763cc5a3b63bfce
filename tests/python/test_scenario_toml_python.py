"""A scenario file whose controller is written in Python (issue 31): ``[controller] type =
"python"`` names a factory, ``package.module:function``, with optional keyword ``args``.
Loading imports the module and calls the factory, so it is refused unless asked
(``allow_code=True``, ``--allow-code``); a scenario whose controller a factory made writes its
factory back; one built in code refuses to be written; every way a factory can be wrong is a
ValueError naming the file, the factory and what was wrong."""

import dataclasses
import json
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import neurocore as nc
from neurocore import cli, controller_factory

MODULE = "nc_test_factories"

FACTORIES = '''
import neurocore as nc

IMPORTED = True


class PD(nc.PythonController):
    def __init__(self, kp=10.0, kd=5.0):
        super().__init__(2)
        self.kp, self.kd = kp, kd

    def law(self, q, qd, ref, dt):
        return -self.kp * (q - ref.q) - self.kd * (qd - ref.qd)


def make(kp=10.0, kd=5.0):
    return PD(kp, kd)


def make_function(kp=10.0, kd=5.0):
    return nc.PythonController(
        2, law=lambda q, qd, ref, dt: -kp * (q - ref.q) - kd * (qd - ref.qd))


class Compared(PD):
    """A controller whose __eq__ compares gains: unhashable (no __hash__), and equal to
    another made with the same gains."""

    def __eq__(self, other):
        return isinstance(other, Compared) and (self.kp, self.kd) == (other.kp, other.kd)


def make_compared(kp=10.0, kd=5.0):
    return Compared(kp, kd)


class Holder:
    @staticmethod
    def make():
        return PD()


def not_a_controller():
    return nc.PDConfig()


def broken():
    raise RuntimeError("the factory broke")


NOT_CALLABLE = 3
'''


@pytest.fixture
def factories(tmp_path, monkeypatch):
    """A module of factories on sys.path (and on PYTHONPATH for a subprocess), unloaded after
    the test: each test sees whether loading imported it."""
    folder = tmp_path / "code"
    folder.mkdir()
    (folder / f"{MODULE}.py").write_text(FACTORIES)
    (folder / "nc_test_raises_on_import.py").write_text("raise RuntimeError('import broke')\n")
    (folder / "nc_test_missing_dependency.py").write_text("import nc_no_such_dependency\n")
    monkeypatch.syspath_prepend(str(folder))
    for name in (MODULE, "nc_test_raises_on_import", "nc_test_missing_dependency"):
        monkeypatch.delitem(sys.modules, name, raising=False)
    yield folder
    for name in (MODULE, "nc_test_raises_on_import", "nc_test_missing_dependency"):
        sys.modules.pop(name, None)


def scenario_file(tmp_path, controller: str, name="mine.toml"):
    path = tmp_path / name
    path.write_text('name = "mine"\n[sim]\nduration = 0.5\n[controller]\n'
                    + textwrap.dedent(controller))
    return path


GAINS = f'type = "python"\nfactory = "{MODULE}:make"\nargs = {{ kp = 30.0, kd = 7.0 }}\n'


def test_loading_calls_the_factory_with_its_args(factories, tmp_path):
    s = nc.Scenario.from_toml(scenario_file(tmp_path, GAINS), allow_code=True)
    c = s.controller
    assert type(c).__name__ == "PD" and (c.kp, c.kd) == (30.0, 7.0)
    assert controller_factory.factory_of(c) == (f"{MODULE}:make", {"kp": 30.0, "kd": 7.0})
    r = nc.simulate(s)
    # the law with the file's gains, on every logged sample (no noise, no torque limit)
    np.testing.assert_allclose(r.tau, -30.0 * (r.q - r.q_ref) - 7.0 * (r.qd - r.qd_ref),
                               rtol=1e-12, atol=1e-12)
    # the same run as the controller built in code
    built = nc.simulate(dataclasses.replace(s, controller=sys.modules[MODULE].PD(30.0, 7.0)))
    np.testing.assert_array_equal(r.tau, built.tau)


@pytest.mark.parametrize("factory", [f"{MODULE}:make_function", f"{MODULE}:Holder.make"])
def test_a_function_law_and_a_dotted_attribute(factories, tmp_path, factory):
    s = nc.Scenario.from_toml(scenario_file(tmp_path, f'type = "python"\nfactory = "{factory}"\n'),
                              allow_code=True)
    assert isinstance(s.controller, nc.PythonController)
    r = nc.simulate(s)
    np.testing.assert_allclose(r.tau, -10.0 * (r.q - r.q_ref) - 5.0 * (r.qd - r.qd_ref),
                               rtol=1e-12, atol=1e-12)


def test_loading_without_allow_code_is_refused_and_imports_nothing(factories, tmp_path):
    path = scenario_file(tmp_path, GAINS)
    for load in (lambda: nc.Scenario.from_toml(path),
                 lambda: nc.Scenario.from_toml_string(path.read_text())):
        with pytest.raises(ValueError) as err:
            load()
        text = str(err.value)
        assert f"controller.factory = '{MODULE}:make' names Python code" in text
        assert "allow_code=True" in text and "--allow-code" in text
        assert MODULE not in sys.modules  # refused before the import
    with pytest.raises(ValueError, match=f"^{path}: controller.factory"):
        nc.Scenario.from_toml(path)
    assert nc.Scenario.from_toml_string(path.read_text(), allow_code=True).controller.kp == 30.0


BAD = [
    ('type = "python"\nfactory = "nc_no_such_module_xyz:make"\n',
     "controller.factory = 'nc_no_such_module_xyz:make': no module named "
     "'nc_no_such_module_xyz'"),
    ('type = "python"\nfactory = "nc_no_such_package_xyz.sub:make"\n',
     "controller.factory = 'nc_no_such_package_xyz.sub:make': no module named "
     "'nc_no_such_package_xyz'"),
    (f'type = "python"\nfactory = "{MODULE}:nothing"\n',
     f"controller.factory = '{MODULE}:nothing': '{MODULE}' has no attribute 'nothing'"),
    (f'type = "python"\nfactory = "{MODULE}:Holder.nothing"\n',
     f"controller.factory = '{MODULE}:Holder.nothing': '{MODULE}.Holder' has no attribute "
     "'nothing'"),
    (f'type = "python"\nfactory = "{MODULE}:NOT_CALLABLE"\n',
     f"controller.factory = '{MODULE}:NOT_CALLABLE': 'NOT_CALLABLE' is a int, not a callable "
     "factory"),
    (f'type = "python"\nfactory = "{MODULE}:not_a_controller"\n',
     f"controller.factory = '{MODULE}:not_a_controller': the factory returned a PDConfig, not "
     "a neurocore.PythonController"),
    (f'type = "python"\nfactory = "{MODULE}:broken"\n',
     f"controller.factory = '{MODULE}:broken': {MODULE}:broken() raised RuntimeError: the "
     "factory broke"),
    (f'type = "python"\nfactory = "{MODULE}:make"\nargs = {{ gain = 1.0 }}\n',
     f"controller.factory = '{MODULE}:make': {MODULE}:make(gain=1.0) raised TypeError"),
    ('type = "python"\nfactory = "nc_test_raises_on_import:make"\n',
     "controller.factory = 'nc_test_raises_on_import:make': importing "
     "'nc_test_raises_on_import' raised RuntimeError: import broke"),
    ('type = "python"\nfactory = "nc_test_missing_dependency:make"\n',
     "controller.factory = 'nc_test_missing_dependency:make': importing "
     "'nc_test_missing_dependency' failed: No module named 'nc_no_such_dependency'"),
    (f'type = "python"\nfactory = "{MODULE}.make"\n',
     f"controller.factory = '{MODULE}.make': expected 'package.module:function'"),
    ('type = "python"\nfactory = 3\n', "controller.factory must be a string"),
    (f'type = "python"\nfactory = "{MODULE}:make"\nargs = 3\n',
     "controller.args must be a table of keyword arguments"),
    (f'type = "python"\nfactory = "{MODULE}:make"\nkp = 3.0\n',
     "unknown key 'controller.kp' (a type = \"python\" controller has factory, args)"),
    ('type = "python"\n', "a type = \"python\" controller needs factory"),
    ('type = "mpc"\n', "controller.type must be one of pd, hybrid"),
]


@pytest.mark.parametrize("table, message", BAD)
def test_a_wrong_factory_is_a_value_error_naming_the_file_and_what_is_wrong(factories, tmp_path,
                                                                             table, message):
    path = scenario_file(tmp_path, table)
    with pytest.raises(ValueError) as err:
        nc.Scenario.from_toml(path, allow_code=True)
    text = str(err.value)
    assert text.startswith(f"{path}: ") and message in text, text


def test_the_factorys_own_error_is_kept_as_the_cause(factories, tmp_path):
    path = scenario_file(tmp_path, f'type = "python"\nfactory = "{MODULE}:broken"\n')
    with pytest.raises(ValueError) as err:
        nc.Scenario.from_toml(path, allow_code=True)
    assert isinstance(err.value.__cause__, RuntimeError)


def test_the_type_python_error_lists_python_among_the_types(tmp_path):
    with pytest.raises(ValueError, match="or python, got 'mpc'"):
        nc.Scenario.from_toml_string('[controller]\ntype = "mpc"\n')


def test_a_factory_scenario_writes_its_factory_back_and_round_trips(factories, tmp_path):
    s = nc.Scenario.from_toml(scenario_file(tmp_path, GAINS), allow_code=True)
    text = s.to_toml()
    assert 'type = "python"' in text and f'factory = "{MODULE}:make"' in text
    again = nc.Scenario.from_toml_string(text, allow_code=True)
    assert again.controller is not s.controller and again.to_toml() == text
    assert dataclasses.replace(again, controller=s.controller) == s
    np.testing.assert_array_equal(nc.simulate(again).tau, nc.simulate(s).tau)
    # copies and replacements hold the same controller, and write it the same way
    assert dataclasses.replace(s, name="copy").to_toml() == text.replace('"mine"', '"copy"')
    # to a file and back
    path = tmp_path / "written.toml"
    s.to_toml(path)
    assert nc.Scenario.from_toml(path, allow_code=True).to_toml() == text
    # no args: no args key
    plain = nc.Scenario(controller=controller_factory.controller_from_factory(f"{MODULE}:make"))
    table = plain.to_toml().split("[controller]")[1].split("\n[")[0]
    assert table.split() == ['type', '=', '"python"', 'factory', '=', f'"{MODULE}:make"']


def test_a_controller_with_its_own_eq_is_remembered_as_itself(factories):
    # unhashable (its class defines __eq__ without __hash__), and equal to one built in code
    made = controller_factory.controller_from_factory(f"{MODULE}:make_compared", {"kp": 3.0})
    assert controller_factory.factory_of(made) == (f"{MODULE}:make_compared", {"kp": 3.0})
    text = nc.Scenario(controller=made).to_toml()
    assert f'factory = "{MODULE}:make_compared"' in text
    twin = sys.modules[MODULE].Compared(3.0)
    assert twin == made and controller_factory.factory_of(twin) is None


def test_the_record_goes_with_the_controller(factories):
    import gc

    made = controller_factory.controller_from_factory(f"{MODULE}:make")
    key = id(made)
    assert key in controller_factory._MADE
    del made
    gc.collect()
    assert key not in controller_factory._MADE


def test_a_python_controller_built_in_code_refuses_to_be_written(factories):
    s = nc.Scenario(controller=nc.PythonController(2, law=lambda q, qd, ref, dt: -q))
    with pytest.raises(ValueError, match=r"controller: a PythonController \(PythonController\) "
                                         r"is code.*controller_from_factory"):
        s.to_toml()


def test_args_a_file_cannot_hold_are_refused_on_writing(factories):
    c = controller_factory.controller_from_factory(f"{MODULE}:make",
                                                   {"kp": np.int64(3), "kd": 1.0})
    assert c.kp == 3
    with pytest.raises(ValueError, match=r"controller.args.kp = .*3.*cannot hold a int64"):
        nc.Scenario(controller=c).to_toml()


def test_the_record_is_not_changed_by_the_callers_args(factories):
    args = {"kp": 30.0, "kd": 7.0}
    c = controller_factory.controller_from_factory(f"{MODULE}:make", args)
    args["kp"] = 1.0
    assert controller_factory.factory_of(c) == (f"{MODULE}:make", {"kp": 30.0, "kd": 7.0})
    assert controller_factory.factory_of(nc.PythonController(2, law=lambda *a: [0, 0])) is None
    assert controller_factory.factory_of(nc.PDConfig()) is None


def test_cli_simulate_runs_such_a_file_only_with_allow_code(factories, tmp_path, capsys):
    path = scenario_file(tmp_path, GAINS)
    assert cli.main(["simulate", "--config", str(path), "--json"]) == 2
    err = capsys.readouterr().err
    assert "--allow-code" in err and f"{MODULE}:make" in err and "Traceback" not in err
    assert MODULE not in sys.modules
    assert cli.main(["simulate", "--config", str(path), "--allow-code", "--json"]) == 0
    metrics = json.loads(capsys.readouterr().out)
    expected = nc.simulate(nc.Scenario.from_toml(path, allow_code=True)).metrics()
    assert metrics["rms_tracking_error"] == expected["rms_tracking_error"]
    assert cli.main(["simulate", "--allow-code"]) == 2
    assert "--allow-code applies to a --config file" in capsys.readouterr().err


def test_the_command_imports_the_factory_as_import_finds_it(factories, tmp_path):
    path = scenario_file(tmp_path, GAINS)
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(factories)] + [p for p in sys.path if p])
    done = subprocess.run([sys.executable, "-m", "neurocore", "simulate", "--config", str(path),
                           "--allow-code", "--json"], capture_output=True, text=True, env=env,
                          cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    metrics = json.loads(done.stdout)
    expected = nc.simulate(nc.Scenario.from_toml(path, allow_code=True)).metrics()
    assert metrics["rms_tracking_error"] == expected["rms_tracking_error"]
    # the scenario file's folder is not searched: without PYTHONPATH the module is not found
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p and p != str(factories))
    (tmp_path / f"{MODULE}.py").write_text(FACTORIES)  # beside the file (cwd elsewhere:
    done = subprocess.run([sys.executable, "-m", "neurocore", "simulate", "--config", str(path),
                           "--allow-code", "--json"], capture_output=True, text=True, env=env,
                          cwd=tmp_path.parent)  # python -m searches the working directory)
    assert done.returncode == 2 and f"no module named '{MODULE}'" in done.stderr, done.stderr


def test_a_result_of_such_a_run_loads_without_running_code(factories, tmp_path):
    s = nc.Scenario.from_toml(scenario_file(tmp_path, GAINS), allow_code=True)
    r = nc.simulate(s)
    r.save(tmp_path / "run.npz")
    sys.modules.pop(MODULE)
    loaded = nc.load_result(tmp_path / "run.npz")
    assert MODULE not in sys.modules  # the arrays and metrics need no code
    np.testing.assert_array_equal(loaded.tau, r.tau)
    assert loaded.metrics()["rms_tracking_error"] == r.metrics()["rms_tracking_error"]
    assert not loaded.scenario_built and loaded.scenario_toml == s.to_toml()
    with pytest.raises(ValueError, match="names Python code.*allow_code=True"):
        _ = loaded.scenario
    assert MODULE not in sys.modules
    built = nc.Scenario.from_toml_string(loaded.scenario_toml, allow_code=True)
    assert built.to_toml() == s.to_toml()
