"""Mutation check: does the test suite notice when a safety guard, an error check or an erratum
is removed? Each mutant below is one small edit of the core. For each, this script applies it to
a scratch copy of the tree, rebuilds incrementally, runs the C++ suite (ctest: GoogleTest, the
randomized robustness program, the real-time loop tests) and then the Python suite against the
mutated extension, and records which suite killed it. Every mutant must be killed.

    python tests/mutants.py [--python PATH] [--only NAME ...] [--keep DIR] [--installed]

--installed runs mutants of the Python layer (python/) without a C++ build, against the
compiled modules the interpreter has installed.

`make mutants` runs it with the project's virtual environment (not part of `make test`: a full
run takes a while). Prints a table and exits 1 if any mutant survived.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class Mutant:
    name: str
    path: str
    old: str
    new: str


MUTANTS = [
    Mutant("non-finite torque guard removed", "cpp/src/controllers.cpp",
           "  if (!tau.allFinite()) {", "  if (false) {"),
    Mutant("every tick flagged as a fault", "cpp/src/controllers.cpp",
           "ok &= std::abs((*v)[i]) <= bound;\n  return ok;",
           "ok &= std::abs((*v)[i]) <= bound;\n  return false;"),
    Mutant("measurement bound ignored", "cpp/src/controllers.cpp",
           "std::min(measurement_bound, std::numeric_limits<double>::max())",
           "std::numeric_limits<double>::max()"),
    Mutant("no torque clipping", "cpp/src/controllers.cpp",
           "tau.cwiseMax(-c_.torque_limit).cwiseMin(c_.torque_limit)", "tau"),
    Mutant("zero-torque policy ignored", "cpp/src/controllers.cpp",
           "    if (c_.fault_torque == FaultTorque::hold_last) {", "    if (true) {"),
    Mutant("hold forever (no fault timeout)", "cpp/src/controllers.cpp",
           "if (!latched_ && fault_run_ < c_.max_hold_ticks) {", "if (true) {"),
    Mutant("timeout clears on the first valid tick", "cpp/src/controllers.cpp",
           "if (latched_ && ++valid_run_ < c_.recovery_ticks) {", "if (false) {"),
    Mutant("Qc overflow check removed", "cpp/src/controllers.cpp",
           "  if (!k_Pc_inv.allFinite() || k_Pc_inv.cwiseAbs().maxCoeff() > kMaxSwitchingGain)\n",
           "  if (false)\n"),
    Mutant("dead zone off", "cpp/src/dnn_identifier.cpp",
           "const bool s = learn && std::sqrt(detail::squared_norm(delta_)) > threshold_;",
           "const bool s = learn;"),
    Mutant("learning law transposed (Erratum 2)", "cpp/src/dnn_identifier.cpp",
           "subtract_outer(W_next, dt, K_bar_, delta_, sig, scratch)",
           "subtract_outer(W_next, dt, K_bar_, sig, delta_, scratch)"),
    Mutant("dead-zone threshold sqrt(eta * lambda) (Erratum 3)", "cpp/src/dnn_identifier.cpp",
           "std::sqrt(config_.eta_bar / detail::min_symmetric_eigenvalue(config_.Q0))",
           "std::sqrt(config_.eta_bar * detail::min_symmetric_eigenvalue(config_.Q0))"),
    Mutant("identifier ignores its Lambda", "cpp/include/neurocore/dnn_identifier.hpp",
           "out = qd + config_.Lambda.cwiseProduct(q);", "out = qd + q;"),
    Mutant("identifier divergence guard removed", "cpp/src/dnn_identifier.cpp",
           "      xhat_next.cwiseAbs().maxCoeff() > config_.xhat_bound ||\n"
           "      std::sqrt(detail::squared_frobenius(W_next)) > config_.w_bound)",
           "      false)"),
    Mutant("sliding variable on q instead of qbar (Erratum 5)", "cpp/src/controllers.cpp",
           "out.delta_star = identifier_.qbar() - x_star;", "out.delta_star = q - ref.q;"),
    Mutant("u1_regressor ignored (always the identifier's sigma)", "cpp/src/controllers.cpp",
           "    if (config_.u1_regressor == U1Regressor::xhat)\n", "    if (false)\n"),
    Mutant("printed u1 term on the identifier's regressor", "cpp/src/dnn_identifier.cpp",
           "  detail::mat_vec(W_, sigma_xhat_, out);\n", "  neural_term_into(out);\n"),
    Mutant("plant keeps a non-finite state", "cpp/include/neurocore/integrator.hpp",
           "if (!(w.q_next.allFinite() && w.v_next.allFinite())) return Status::plant_fault;", ""),
    Mutant("plant integrates a bad dt", "cpp/include/neurocore/integrator.hpp",
           "if (!(std::isfinite(dt) && dt > 0)) return Status::plant_fault;", ""),
    Mutant("duplicated M11 term (Erratum 1)", "cpp/src/two_link_arm.cpp",
           "m11_const_ = m1 * (p_.r1 * p_.r1 / 4 + l1 * l1 / 3) + m2 * l1 * l1 + mL * l1 * l1 "
           "+ m22_;",
           "m11_const_ = m1 * (p_.r1 * p_.r1 / 4 + l1 * l1 / 3) + m2 * l1 * l1 + mL * l1 * l1 "
           "+ m22_ + m2 * (l1 * l1 + 0.75 * l2 * l2);"),
    Mutant("arm overflow check removed", "cpp/src/two_link_arm.cpp",
           "    if (!(M.allFinite() && det > 1e-12 * M(0, 0) * M(1, 1) && "
           "std::isfinite(1.0 / det)))",
           "    if (false)"),
    Mutant("log byte cap removed", "cpp/src/simulator.cpp",
           "  if (log_samples() > fits) {", "  if (false) {"),
    Mutant("simulator joint counts unchecked", "cpp/src/simulator.cpp",
           "  check_joints(config, plant.joints(), controller, reference, observer);", ""),
    Mutant("SimConfig.q0 size unchecked", "cpp/src/simulator.cpp",
           '  check::vector_size("SimConfig.q0", q0.size(), n);', ""),
    Mutant("stop flag ignored", "cpp/src/simulator.cpp",
           "    if (stop && stop->load(std::memory_order_relaxed)) {", "    if (false) {"),
    # the bindings: the one checked conversion of Python values (bindings/fields.hpp)
    Mutant("bools accepted as numbers", "bindings/fields.hpp",
           "      is_bool(v) || is_masked(v) || (kind && (!real_kind(kind) || ndim > 0)))",
           "      is_masked(v) || (kind && (!real_kind(kind) || ndim > 0)))"),
    Mutant("bools accepted as joint counts", "bindings/fields.hpp",
           "  if (is_bool(v) || is_masked(v))  // bool is an int",
           "  if (false)  // bool is an int"),
    Mutant("masked arrays read without their mask", "bindings/fields.hpp",
           "PyBytes_Check(v.ptr()) || is_masked(v))\n    throw py::type_error(field + "
           "\": expected \" + expected",
           "PyBytes_Check(v.ptr()))\n    throw py::type_error(field + \": expected \" + expected"),
    Mutant("solvers take complex matrices (imaginary part dropped)", "bindings/bind_riccati.cpp",
           "      return argument(v, std::string(function) + \".\" + name);",
           "      return v.object.cast<Eigen::MatrixXd>();"),
    Mutant("RobotArm.step takes any tau size from Python", "bindings/bind_robot_arm.cpp",
           "argument(tau, \"RobotArm.step.tau\", n)", "argument(tau, \"RobotArm.step.tau\")"),
    Mutant("tampered RobotArm pickle accepted", "bindings/bind_robot_arm.cpp",
           "py::module_::import(\"neurocore.robots\").attr(\"_checked_attributes\")(s[0], s[2]);",
           "s[2].cast<py::dict>();"),
    # the Python layer: files, folders, the command line, cancellation
    Mutant("path sanitiser off", "python/neurocore/report.py",
           "    safe = _UNSAFE.sub(\"_\", name).lstrip(\".\")[:_MAX_NAME]", "    safe = name"),
    Mutant("output-folder guard off (a user's file replaced)", "python/neurocore/report.py",
           "        if target.exists() and relative not in owned and not legacy:",
           "        if False:"),
    Mutant("manifest entries outside the folder followed", "python/neurocore/report.py",
           "        if tab and not line.startswith(\"#\") and _inside(out, relative):",
           "        if tab and not line.startswith(\"#\"):"),
    Mutant("atomic save made non-atomic", "python/neurocore/data.py",
           "    _write_atomically(path, lambda f: np.savez(f, **members))",
           "    np.savez(path, **members)"),
    Mutant("result member sizes unchecked", "python/neurocore/data.py",
           "    if header + nbytes != info.file_size:", "    if False:"),
    Mutant("zip bomb check removed", "python/neurocore/data.py",
           "    if info.file_size > MAX_EXPANSION * max(info.compress_size, 1):\n",
           "    if False:\n"),
    Mutant("a member's claimed stored bytes past the file's end trusted",
           "python/neurocore/data.py",
           "    if archive is not None and info.header_offset + info.compress_size > archive:\n",
           "    if False:\n"),
    Mutant("SIGTERM left to kill the process", "python/neurocore/cli.py",
           "    previous = signal.signal(signal.SIGTERM, _raise_terminated)\n",
           "    previous = signal.getsignal(signal.SIGTERM)\n"),
    Mutant("NaN written into metrics JSON", "python/neurocore/report.py",
           "        return float(value) if math.isfinite(value) else None",
           "        return float(value)"),
    Mutant("Ctrl-C gives a traceback", "python/neurocore/cli.py",
           "        return 130\n", "        raise\n"),
    Mutant("process-pool workers left running on Ctrl-C", "python/neurocore/sweeps.py",
           "            _stop_workers(pool)  # runs in other processes", "            pass  #"),
    Mutant("Slotine-Li adapts on a tick the guard turned into a fault",
           "cpp/src/baseline_controllers.cpp",
           "  if (!adapting_ || is_fault(status) || has(status, Status::torque_limited)) return;",
           "  if (!adapting_ || has(status, Status::torque_limited)) return;"),
    Mutant("Slotine-Li adapts on a tick whose torque the guard clipped",
           "cpp/src/baseline_controllers.cpp",
           "  if (!adapting_ || is_fault(status) || has(status, Status::torque_limited)) return;",
           "  if (!adapting_ || is_fault(status)) return;"),
    Mutant("computed torque compensates friction at the measured velocity",
           "cpp/src/baseline_controllers.cpp",
           "  model_->inverse_dynamics_into(q, qd, a_, ref.qd, out.tau);",
           "  model_->inverse_dynamics_into(q, qd, a_, qd, out.tau);"),
    Mutant("the encoder's velocity divided by the plant step, not the control period",
           "cpp/src/simulator.cpp",
           "        qd_count = (q_count - q_count_last) / control_dt;",
           "        qd_count = (q_count - q_count_last) / config.dt;"),
    Mutant("the rate limit ignored", "cpp/src/simulator.cpp",
           "        actuator[i] += std::clamp(target - actuator[i], -max_step[i], max_step[i]);",
           "        actuator[i] = target;"),
    Mutant("Slotine-Li accepts a non-finite adaptation step", "cpp/src/baseline_controllers.cpp",
           "  if (!theta_next_.allFinite()) {", "  if (false) {"),
    # issue 30
    Mutant("two-joint baselines on a URDF robot left Dynamic", "bindings/model_based.hpp",
           "    const Eigen::Index n = config.joints() == model.joints() ? config.joints() : -1;",
           "    const Eigen::Index n = -1;"),
    # issue 27: the fixed counts of NEUROCORE_FOR_EACH_JOINT_COUNT, not 2 alone
    Mutant("6- and 7-joint objects and runs left Dynamic", "bindings/either.hpp",
           "    if (n == N) return f(std::integral_constant<int, N>{});",
           "    if (n == N && N == 2) return f(std::integral_constant<int, N>{});"),
    Mutant("MuJoCo warning counters kept across steps", "cpp/src/mujoco_arm.cpp",
           "  for (int i = 0; i < mjNWARNING; ++i) d->warning[i].number = 0;\n", ""),
    Mutant("MuJoCo substeps unbounded", "cpp/src/mujoco_arm.cpp",
           "!(k >= 1 && k <= MujocoArm::kMaxSubsteps)", "!(k >= 1)"),
    Mutant("simulate does not ask the plant about dt", "cpp/src/simulator.cpp",
           "  plant.check_step(config.dt);\n", ""),
    Mutant("MuJoCo model numbers not checked finite", "cpp/src/mujoco_arm.cpp",
           "  check_model_finite(m.get(), source);\n", ""),
    Mutant("MuJoCo opens any path (FIFO, device)", "cpp/src/mujoco_arm.cpp",
           '  check::model_file("MujocoArm", "model file", path);\n', ""),
    # issue 31: the environments' loop (VectorEnvT)
    Mutant("an environment passes a NaN torque to the plant", "cpp/src/vector_env.cpp",
           "        c.tau[j] = std::isfinite(c.tau[j]) ? std::clamp(c.tau[j], -limit_[j], "
           "limit_[j]) : 0.0;",
           "        c.tau[j] = std::clamp(c.tau[j], -limit_[j], limit_[j]);"),
    Mutant("an environment ends on the state beyond the bound", "cpp/src/vector_env.cpp",
           "        c.x.q = c.before.q;\n        c.x.qd = c.before.qd;\n", ""),
    Mutant("an environment's reset keeps the last episode's noise", "cpp/src/vector_env.cpp",
           "  c.noise.reseed(seed);\n", ""),
    Mutant("an environment accepts a slower base controller", "cpp/src/vector_env.cpp",
           "  if (sim_.control_every != 1)", "  if (false)"),
    Mutant("an environment step that left the box on its first tick rewards 0 / 0",
           "cpp/src/vector_env.cpp",
           "ticks > 0 ? effort / static_cast<double>(ticks) : 0.0;",
           "effort / static_cast<double>(ticks);"),
    Mutant("a scenario file's Python factory runs without allow_code",
           "python/neurocore/controller_factory.py", "    if not allow_code:\n", "    if False:\n"),
    # issue 29
    Mutant("simulate does not ask the plant about its integrator", "cpp/src/simulator.cpp",
           "  plant.check_integrator(config.integrator);\n", ""),
    Mutant("MuJoCo step ignores its method", "cpp/src/mujoco_arm.cpp",
           "  if (method != s.method) return Status::plant_fault;\n", ""),
    Mutant("URDF inertial values urdfdom cannot read pass as zero", "cpp/src/robot_arm.cpp",
           "check_inertials_readable(*robot, what);", "(void)robot;"),
]


def run(cmd, cwd, log, env=None, timeout=1800) -> bool:
    with open(log, "a") as out:
        out.write(f"\n$ {' '.join(map(str, cmd))}\n")
        out.flush()
        try:
            return subprocess.run(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, env=env,
                                  timeout=timeout).returncode == 0
        except subprocess.TimeoutExpired:
            out.write("timed out\n")
            return False


def extensions(folder: Path) -> list:
    """The package's compiled modules in folder: _core, and _robot and _mujoco where built."""
    return [so for name in ("_core", "_robot", "_mujoco") for so in folder.glob(f"{name}*.so")]


def copy_tree(dest: Path) -> None:
    """The tracked files as they are in the working tree (uncommitted edits included)."""
    files = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, check=True,
                           capture_output=True).stdout.decode().split("\0")
    for name in filter(None, files):
        src = ROOT / name
        if src.is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / name)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--python", default=sys.executable,
                        help="interpreter with the test dependencies and pybind11")
    parser.add_argument("--only", nargs="*", help="run only mutants whose name contains these")
    parser.add_argument("--keep", help="scratch folder to use and keep (default: a temporary one)")
    parser.add_argument("--installed", action="store_true",
                        help="mutants of the Python layer only: no C++ build, the Python suite "
                             "runs against the compiled modules --python has installed")
    args = parser.parse_args(argv)

    mutants = [m for m in MUTANTS if not args.only or any(o in m.name for o in args.only)]
    if args.installed and any(not m.path.startswith("python/") for m in mutants):
        print("--installed runs mutants of python/ only (the others need a build)")
        return 2
    scratch = Path(args.keep or tempfile.mkdtemp(prefix="neurocore-mutants-"))
    tree, build, log = scratch / "tree", scratch / "build", scratch / "log.txt"
    if tree.exists():
        shutil.rmtree(tree)
    tree.mkdir(parents=True)
    copy_tree(tree)
    pybind11_dir = subprocess.run([args.python, "-m", "pybind11", "--cmakedir"], check=True,
                                  capture_output=True, text=True).stdout.strip()
    jobs = str(os.cpu_count() or 2)
    configure = ["cmake", "-S", tree, "-B", build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                 "-DNEUROCORE_BUILD_TESTS=ON", "-DNEUROCORE_BUILD_PYTHON=ON",
                 f"-DPython_EXECUTABLE={args.python}", f"-Dpybind11_DIR={pybind11_dir}"]
    compiled = []  # --installed: the compiled modules the interpreter has
    if args.installed:
        installed = Path(subprocess.run(
            [args.python, "-c", "import neurocore, os; print(os.path.dirname(neurocore.__file__))"],
            check=True, capture_output=True, text=True).stdout.strip())
        compiled = extensions(installed)
    elif not (run(configure, tree, log) and run(["cmake", "--build", build, "-j", jobs], tree,
                                                log)):
        print(f"the unmutated tree does not build; see {log}")
        return 2
    pkg = scratch / "pkg"

    def python_suite() -> bool:
        if pkg.exists():
            shutil.rmtree(pkg)
        shutil.copytree(tree / "python" / "neurocore", pkg / "neurocore")
        for so in compiled if args.installed else extensions(build / "bindings"):
            shutil.copy2(so, pkg / "neurocore")
        env = dict(os.environ, PYTHONPATH=str(pkg))
        return run([args.python, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider", "-n", jobs,
                    str(tree / "tests" / "python"), "-k", "not studies and not sweep"],
                   scratch, log, env=env)

    def suites(python_only: bool = False) -> str:
        """The first suite that fails, or '' if all pass. python_only: a mutant of the
        bindings or the Python layer, which the C++ suite cannot see (it is not run)."""
        if args.installed:  # the Python layer only: nothing to build, no C++ suite
            return "" if python_suite() else "pytest"
        if not run(["cmake", "--build", build, "-j", jobs], tree, log):
            return "build"
        if not python_only and not run(["ctest", "--test-dir", build, "--stop-on-failure", "-j",
                                        jobs], tree, log):
            return "ctest"
        return "" if python_suite() else "pytest"

    print(f"baseline: unmutated suites on {tree} ...", flush=True)
    if suites():
        print(f"the unmutated tree fails its own suites; see {log}")
        return 2

    rows = []
    for m in mutants:
        target = tree / m.path
        original = target.read_text()
        if original.count(m.old) != 1:
            rows.append((m.name, "NOT APPLIED (pattern not found once)", 0.0))
            continue
        target.write_text(original.replace(m.old, m.new))
        start = time.monotonic()
        killed_by = suites(python_only=m.path.startswith(("bindings/", "python/")))
        rows.append((m.name, f"killed by {killed_by}" if killed_by else "SURVIVED",
                     time.monotonic() - start))
        target.write_text(original)
        print(f"  {rows[-1][0]:55s} {rows[-1][1]}", flush=True)
    if not args.installed:
        run(["cmake", "--build", build, "-j", jobs], tree, log)  # leave the scratch build clean

    print("\n| mutant | result | seconds |\n| --- | --- | --- |")
    for name, result, seconds in rows:
        print(f"| {name} | {result} | {seconds:.0f} |")
    survivors = [r for r in rows if not r[1].startswith("killed")]
    print(f"\n{len(rows) - len(survivors)} of {len(rows)} mutants killed; log: {log}")
    if not args.keep:
        shutil.rmtree(scratch / "build", ignore_errors=True)
    return 1 if survivors else 0


if __name__ == "__main__":
    sys.exit(main())
