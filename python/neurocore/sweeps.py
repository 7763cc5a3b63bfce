"""Many scenarios at once: a thread pool by default, or any concurrent.futures.Executor
(a ProcessPoolExecutor, a Dask ``distributed.Client(...).get_executor()``, ...).

Threads are enough on one machine: the C++ loop releases the GIL, so the simulations of a
thread pool run on every core at the same time. Scenarios go to the workers by pickle, and the
metrics (or whole results) come back the same way.
"""

from __future__ import annotations

import copy
import dataclasses
import itertools
import os
import sys
import time
from concurrent.futures import Executor, ThreadPoolExecutor, as_completed
from dataclasses import dataclass, fields
from typing import (Any, Callable, Dict, Iterable, Iterator, List, Mapping, Optional, Sequence,
                    Union, overload)

import numpy as np

from neurocore import _core
from neurocore.config_data import is_value_type
from neurocore.engines import check_picklable_arm
from neurocore.parameters import (  # noqa: F401  (their home before)
    arm_parameters, flatten, scenario_parameters)
from neurocore.registry import check_picklable_controller
from neurocore.results import SimResult, simulate
from neurocore.scenario import Scenario

KEEP = ("metrics", "results")
ON_ERROR = ("raise", "keep")

#: a study's own metrics of one run, computed on the worker beside SimResult.metrics()
Measure = Callable[[SimResult], Dict[str, object]]

#: sweeps longer than this show a progress bar by default (when stderr is a terminal)
PROGRESS_THRESHOLD = 20


@dataclass
class SweepItem:
    """One scenario of a sweep: what ran, with which seed, and what came out."""

    index: int  # position in the input
    scenario: Scenario
    seed: int
    metrics: Dict[str, object]
    result: Optional[SimResult] = None  # None when the sweep kept metrics only
    #: what the run raised (``on_error="keep"``): its type and message; metrics are then empty
    error: Optional[str] = None

    @property
    def failed(self) -> bool:
        return self.error is not None


class SweepError(RuntimeError):
    """A scenario of a sweep failed (``on_error="raise"``). ``index`` and ``scenario`` say which;
    ``completed`` holds the items that finished before it, so nothing already run is lost."""

    def __init__(self, index: int, scenario: Scenario, error: str, completed: "SweepResult"):
        super().__init__(f"scenario {index} ({scenario.name!r}) failed: {error}")
        self.index, self.scenario, self.error, self.completed = index, scenario, error, completed


@dataclass
class SweepResult(Sequence):
    """The items of a sweep in input order; indexable and iterable like a list."""

    items: List[SweepItem]
    wall_seconds: float = 0.0
    executor: str = ""

    @overload
    def __getitem__(self, i: int) -> SweepItem: ...
    @overload
    def __getitem__(self, i: slice) -> List[SweepItem]: ...
    def __getitem__(self, i):
        return self.items[i]

    def __len__(self) -> int:
        return len(self.items)

    def __iter__(self) -> Iterator[SweepItem]:
        return iter(self.items)

    def metric(self, name: str) -> np.ndarray:
        """One scalar metric over the sweep as an array (None, and failed items, give NaN)."""
        return np.array([np.nan if it.metrics.get(name) is None else it.metrics[name]
                         for it in self.items], dtype=float)

    @property
    def failures(self) -> List[SweepItem]:
        return [it for it in self.items if it.failed]

    @property
    def results(self) -> List[Optional[SimResult]]:
        return [it.result for it in self.items]

    def to_dataframe(self):
        """A pandas DataFrame, one row per scenario: the flattened metrics, then the scenario's
        parameters (``arm.m_load``, ``controller.k``, ``sim.noise_std_q_1``, ...)."""
        import pandas as pd  # a dependency of neurocore, loaded on first use
        rows = []
        for it in self.items:
            row = {"index": it.index, "seed": it.seed, "error": it.error}
            row.update(flatten(it.metrics))
            row.update(scenario_parameters(it.scenario))
            rows.append(row)
        return pd.DataFrame(rows)


def scenario_grid(base: Scenario, values: Mapping[str, Sequence[Any]]) -> List[Scenario]:
    """``base`` with every combination of ``values`` (the last key varying fastest, as in
    :func:`itertools.product`). A key is a parameter's dotted name, as the columns of
    :meth:`SweepResult.to_dataframe` give it: ``"controller.kp"``,
    ``"controller.safety.torque_limit"``, ``"model_errors.mass_scale"``, ``"arm.m_load"``,
    ``"sim.seed"``, ``"settle_time"``; its values are whole field values (a vector field takes
    vectors). Each scenario is checked as it is built: a bad value raises ValueError or
    TypeError naming its key; a robot's parameters (a RobotArm's) are refused: build a scenario
    for each robot."""
    if not isinstance(base, Scenario):
        raise TypeError(f"base must be a Scenario, got {type(base).__name__}")
    if not isinstance(values, Mapping):
        raise TypeError(f"values must be a dict of parameter name -> values, got "
                        f"{type(values).__name__}")
    keys = list(values)
    for key in keys:
        if not isinstance(key, str):
            raise TypeError(f"a parameter name must be a string, got {key!r}")
        if isinstance(values[key], (str, bytes)) or not isinstance(values[key], Iterable):
            raise TypeError(f"{key}: expected a sequence of values, got {values[key]!r}")
    out = []
    for combination in itertools.product(*(list(values[key]) for key in keys)):
        scenario = base
        for key, value in zip(keys, combination):
            scenario = _with_parameter(scenario, key, value)
        out.append(scenario)
    return out


def _with_parameter(scenario: Scenario, key: str, value) -> Scenario:
    top, *path = key.split(".")
    names = [f.name for f in fields(scenario)]
    if top not in names:
        raise ValueError(f"{key}: {top!r} is no Scenario field ({', '.join(names)})")
    try:
        if path:
            holder = getattr(scenario, top)
            if not is_value_type(holder):  # a robot: its parameters live in its URDF and config
                raise ValueError(f"Scenario.{top} is a {type(holder).__name__}, whose "
                                 "parameters a sweep cannot set: build a scenario for each")
            value = _set_path(copy.copy(holder), path, key, value)
        return dataclasses.replace(scenario, **{top: value})
    except (TypeError, ValueError) as err:
        raise type(err)(f"{key}: {err}") from None


def _set_path(holder, path: List[str], key: str, value):
    """``holder`` with the field at ``path`` set; nested configs are values: each level is got,
    changed and set back."""
    name, *rest = path
    if name not in holder.__getstate__() or name == "n_joints":
        raise ValueError(f"{type(holder).__name__} has no field {name!r}")
    if rest:
        child = getattr(holder, name)
        if not is_value_type(child):
            raise ValueError(f"{type(holder).__name__}.{name} has no fields")
        value = _set_path(child, rest, key, value)
    setattr(holder, name, value)
    return holder


def _run_batch(scenarios: List[Scenario], keep: str, measure: Optional[Measure]) -> List[tuple]:
    """Worker side (module level, so that process pools and Dask can pickle it). A scenario
    that raises gives (None, None, error text): one bad run must not take its batch along."""
    out = []
    for scenario in scenarios:
        try:
            result = simulate(scenario)
            metrics = result.metrics()
            if measure is not None:
                metrics.update(measure(result))
        except Exception as e:
            out.append((None, None, f"{type(e).__name__}: {e}"))
            continue
        out.append((metrics, result if keep == "results" else None, None))
    return out


def sweep(
    scenarios: Union[Iterable[Scenario], Scenario],
    executor: Optional[Executor] = None,
    keep: str = "metrics",
    progress: Optional[bool] = None,
    *,
    grid: Optional[Mapping[str, Sequence[Any]]] = None,
    batch_size: Optional[int] = None,
    measure: Optional[Measure] = None,
    on_error: str = "raise",
    label: str = "neurocore sweep",
) -> SweepResult:
    """Run every scenario; results in input order, each with its scenario, seed and metrics.

    ``sweep(base, grid={"model_errors.mass_scale": [0.8, 1.0, 1.2]})``, one Scenario and a
    dict of parameter values, runs :func:`scenario_grid(base, grid) <scenario_grid>` (every
    combination, the last key varying fastest), on any executor like a list does.

    ``executor``: any :class:`concurrent.futures.Executor`; default a thread pool over every
    core, shut down afterwards (an executor passed in is left running). ``keep="results"``
    also returns each :class:`SimResult` (all its arrays: mind the memory on big sweeps).
    ``progress``: True/False forces the tqdm bar on/off; None shows it for sweeps of more
    than 20 scenarios when stderr is a terminal; ``label`` is the bar's name (a study names what
    its sweep runs: ``"benchmark 1/2: tuning"``). ``batch_size``: scenarios per task (default 1 on
    a thread pool, else enough for about 256 tasks, to cut the per-task overhead of processes
    or a cluster).
    ``measure(result) -> dict``: extra metrics computed where the run ran, merged into each
    item's metrics, so that a big sweep need not ship its arrays back (with a process pool or
    Dask it must be picklable: a module-level function).
    ``on_error``: ``"raise"`` (default) stops at the first scenario that raises and raises
    :class:`SweepError` naming it (index and name), with the items completed so far on
    ``.completed``; ``"keep"`` runs everything and returns every item, failures marked
    (``item.error``, empty metrics, NaN in :meth:`SweepResult.metric`).
    Ctrl-C (KeyboardInterrupt) cancels the scenarios not started and raises KeyboardInterrupt
    once the running ones have stopped; what stops them depends on the executor:

    - a thread pool (the default, or a ThreadPoolExecutor passed in): the runs of this process
      stop within milliseconds (:func:`neurocore._core.cancel_runs`); the pool stays usable;
    - a :class:`~concurrent.futures.ProcessPoolExecutor`: its worker processes are terminated
      (a C++ run in another process cannot be reached otherwise), within a second; the pool
      is then broken and cannot take more work: make a new one;
    - a Dask ``Client.get_executor()``: its pending and running futures are cancelled on the
      cluster, which stops a task's process only as the cluster does (the workers stay up).
    """
    if grid is not None:
        if not isinstance(scenarios, Scenario):
            raise TypeError("sweep(base, grid=...): the base must be one Scenario, got "
                            f"{type(scenarios).__name__}")
        scenarios = scenario_grid(scenarios, grid)
    elif isinstance(scenarios, Scenario):
        raise TypeError("sweep() of one Scenario needs grid= (a dict of parameter values, "
                        "sweep(base, grid={'controller.k': [10, 20]})); a list runs as it is")
    if keep not in KEEP:
        raise ValueError(f"keep must be 'metrics' or 'results', got {keep!r}")
    if on_error not in ON_ERROR:
        raise ValueError(f"on_error must be 'raise' or 'keep', got {on_error!r}")
    if executor is not None and not isinstance(executor, Executor):
        raise TypeError(
            f"executor must be a concurrent.futures.Executor, got {type(executor).__name__}"
        )
    if measure is not None and not callable(measure):
        raise TypeError(f"measure must be callable, got {type(measure).__name__}")
    if progress is not None and not isinstance(progress, bool):
        raise TypeError(f"progress must be True, False or None, got {progress!r}")
    if not isinstance(label, str):
        raise TypeError(f"label must be a str, got {type(label).__name__}")
    scenarios = list(scenarios)
    for i, s in enumerate(scenarios):
        if not isinstance(s, Scenario):
            raise TypeError(f"scenarios[{i}] must be a Scenario, got {type(s).__name__}")
    if executor is not None and _sends_by_pickle(executor):
        # before anything runs: a Python Plant that does not pickle cannot go there
        for i, s in enumerate(scenarios):
            check_picklable_arm(s.arm, f"scenarios[{i}].arm")
            check_picklable_controller(s.controller, f"scenarios[{i}].controller")
    if batch_size is None:
        # threads share memory: one scenario per task balances best. Elsewhere each task costs
        # a round trip (pickling, scheduling); ~256 tasks keep that small and still spread
        batch_size = 1 if executor is None or isinstance(executor, ThreadPoolExecutor) \
            else max(1, -(-len(scenarios) // 256))
    if isinstance(batch_size, bool) or not isinstance(batch_size, int) or batch_size < 1:
        raise ValueError(f"batch_size must be a positive int, got {batch_size!r}")
    if progress is None:
        progress = len(scenarios) > PROGRESS_THRESHOLD and sys.stderr.isatty()

    start = time.perf_counter()
    own = executor is None
    pool = ThreadPoolExecutor(max_workers=os.cpu_count() or 1) if own else executor
    bar = _progress_bar(len(scenarios), label) if progress and scenarios else None
    outputs: List[Optional[tuple]] = [None] * len(scenarios)

    def items() -> List[SweepItem]:  # what has finished, in input order
        return [SweepItem(i, s, s.sim.seed, out[0] or {}, out[1], out[2])
                for i, (s, out) in enumerate(zip(scenarios, outputs)) if out is not None]

    futures = {}
    try:
        for first in range(0, len(scenarios), batch_size):
            batch = scenarios[first:first + batch_size]
            futures[pool.submit(_run_batch, batch, keep, measure)] = first
        for future in as_completed(futures):
            first = futures[future]
            batch_out = future.result()  # an executor's own failure (a dead worker) raises here
            outputs[first:first + len(batch_out)] = batch_out
            if bar is not None:
                bar.update(len(batch_out))
            failed = [first + j for j, out in enumerate(batch_out) if out[2] is not None]
            if failed and on_error == "raise":
                i = failed[0]
                _cancel(futures)
                raise SweepError(i, scenarios[i], outputs[i][2],
                                 SweepResult([it for it in items() if not it.failed],
                                             time.perf_counter() - start, type(pool).__name__))
    except KeyboardInterrupt:
        _cancel(futures)
        _core.cancel_runs()  # the runs under way in this process stop within milliseconds
        if _is_process_pool(pool):
            _stop_workers(pool)  # runs in other processes: cancel_runs() cannot reach them
        raise
    finally:
        if bar is not None:
            bar.close()
        if own:
            pool.shutdown(wait=True, cancel_futures=True)
    return SweepResult(items(), time.perf_counter() - start, type(pool).__name__)


def _progress_bar(total: int, label: str = "neurocore sweep"):
    from tqdm.auto import tqdm  # on first use: tqdm.auto costs a tenth of a second to import

    return tqdm(total=total, desc=label, unit="run", file=sys.stderr)


def _sends_by_pickle(pool) -> bool:
    """The executor runs its tasks in other processes, sent by pickle: a ProcessPoolExecutor
    or a Dask (distributed) executor."""
    return _is_process_pool(pool) or type(pool).__module__.split(".")[0] == "distributed"


def _is_process_pool(pool) -> bool:
    # without importing concurrent.futures.process (multiprocessing: a tenth of a second at
    # import): a pool can only be a ProcessPoolExecutor once that module is loaded
    process = sys.modules.get("concurrent.futures.process")
    return process is not None and isinstance(pool, process.ProcessPoolExecutor)


def _stop_workers(pool, timeout: float = 1.0) -> None:
    """Cancel a process pool's pending work and terminate its workers (SIGTERM, then SIGKILL
    for any still there after ``timeout`` seconds)."""
    processes = list((getattr(pool, "_processes", None) or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for p in processes:
        p.terminate()
    deadline = time.monotonic() + timeout
    for p in processes:
        p.join(max(0.0, deadline - time.monotonic()))
        if p.is_alive():
            p.kill()
            p.join()


def _cancel(futures) -> None:
    for f in futures:
        f.cancel()  # those not started; a running one finishes (or stops on cancel_runs)
