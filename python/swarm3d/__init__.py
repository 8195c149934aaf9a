"""swarm3d: decentralized 3D mobile robotic sensor networks on Bullet, from Python.

The same C++ engine as the ``swarm3d`` program, with the same determinism: a scenario and a
seed give the same metrics, summary and state hash here as on the command line.

    import swarm3d
    scenario = swarm3d.load("scenarios/coverage_truncated_octahedron.yaml", seed=3)
    result = swarm3d.run(scenario)
    print(result.summary["occupancy"], result.metrics["occupancy"][-5:])

Controllers can be written in Python: subclass :class:`Agent` and hand instances to
:class:`World`; they see what a C++ agent sees (an :class:`Observation`) and fly the same
vehicles through the same guidance and collision avoidance.
"""

import math as _math
import warnings as _warnings

from . import _core
from ._core import (  # noqa: F401  (the package's API)
    BatchResult,
    Context,
    Decision,
    Lattice,
    LoadError,
    Observation,
    Result,
    Scenario,
    UsageError,
    assign_station,
    station_point,
)

__version__ = _core.__version__
__all__ = [
    "Agent", "BatchResult", "Context", "Decision", "Lattice", "LoadError", "Observation",
    "Result", "Scenario", "ScenarioWarning", "Snapshot", "UsageError", "World",
    "assign_station", "batch", "load", "run", "station_point",
]


class ScenarioWarning(UserWarning):
    """A remark on a scenario that loads but is doubtful (the CLI prints the same lines)."""


def _yaml(value):
    """A Python value as the YAML text a --set takes."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if _math.isnan(value):
            return ".nan"
        if _math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)
    if isinstance(value, str):
        return value
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_yaml(v)}" for k, v in value.items()) + "}"
    if hasattr(value, "tolist"):  # NumPy scalars and arrays
        return _yaml(value.tolist())
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_yaml(v) for v in value) + "]"
    raise TypeError(f"set: cannot write {type(value).__name__} {value!r} as a scenario value")


def _sets(overrides):
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        return [f"{key}={_yaml(value)}" for key, value in overrides.items()]
    return [str(s) for s in overrides]  # "key=value" strings, as --set takes them


def load(path, set=None, seed=None, trial=None):  # noqa: A002  (the CLI's --set)
    """Loads and validates a scenario file.

    ``set`` is ``{"comms.range": 30, ...}`` (or ``["comms.range=30", ...]``), applied before
    validation like the CLI's ``--set``; ``seed`` and ``trial`` set the scenario's ``seed:`` and
    ``trial:``. A bad scenario raises :class:`LoadError` with the CLI's one line,
    ``file:line: key: reason``; doubtful ones warn with :class:`ScenarioWarning`.
    """
    sets = _sets(set)
    if seed is not None:
        sets.append(f"seed={int(seed)}")
    if trial is not None:
        sets.append(f"trial={int(trial)}")
    scenario = _core._load(str(path), sets)
    for line in scenario.warnings:
        _warnings.warn(line, ScenarioWarning, stacklevel=2)
    return scenario


def _threads(threads, default):
    if threads is None:
        return default
    if isinstance(threads, bool) or not isinstance(threads, int) or not 1 <= threads <= 1024:
        raise ValueError(f"threads: must be an int in 1..1024 (got {threads!r})")
    return threads


def run(scenario, out=None, frames=False, threads=None):
    """Runs a scenario to its stop rule and returns its :class:`Result`.

    Without ``out`` or ``frames`` nothing is written. With ``out`` (or ``frames=True``, whose
    folder defaults to the CLI's ``out/<name>/``) the folder ``swarm3d run`` writes is written,
    as one unit: ``metrics.csv``, ``summary.json``, ``frames/`` and, when the scenario asks,
    ``metrics.png`` and ``run.mp4``. A tick's per-vehicle stages run on ``threads`` threads
    (default, as ``swarm3d run``: the machine's cores, one fewer when frames are drawn); the results
    are the same for any count. The GIL is released while the run goes; Ctrl-C stops it.
    """
    threads = _threads(threads, 0)  # 0: the C++ default, which knows whether frames are drawn
    return _core._run(scenario, "" if out is None else str(out), bool(frames), threads)


def batch(scenario, trials=10, jobs=1, vary=None, threads=1):
    """Runs ``trials`` seeded trials (the scenario's trial + 0, 1, ...) of every variant on ``jobs``
    threads (each trial on ``threads``); results never depend on ``jobs`` or ``threads``.

    ``vary`` is ``{"comms.range": [20, 60], "algorithm.grid": ["cube", "truncated_octahedron"]}``
    (the CLI's ``--vary``: the cartesian product, the first key varying slowest). Returns a
    :class:`BatchResult` whose ``trials`` maps every summary key to one value per trial.
    """
    specs = []
    for key, values in (vary or {}).items():
        if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
            values = [values]
        specs.append(f"{key}=" + ",".join(_yaml(v) for v in values))
    return _core._batch(scenario, int(trials), int(jobs), _threads(threads, 1), specs)


class Agent:
    """Base of a controller written in Python; one instance drives one vehicle.

    ``reset(context)`` is called once before the first tick with a :class:`Context`;
    ``step(observation)`` returns a :class:`Decision` (or None: hold still). Set the class
    attribute ``every_tick = False`` to be called only at round starts, the vehicle flying the
    last decision between them (grid algorithms decide once a round; it is much cheaper).
    ``guidance`` may set the guidance's ``arrival_tolerance_m``, ``heading_gain``,
    ``loiter_radius_m`` and ``cruise_speed_m_s``.
    """

    every_tick = True
    guidance = {}

    def reset(self, context):
        self.context = context

    def step(self, observation):
        raise NotImplementedError("an Agent must define step(observation)")


class Snapshot(dict):
    """The world after a tick, as read-only NumPy arrays (copies: later ticks do not change
    them), by key or attribute: time_s, tick, round, region (min, max), positions (n, 3),
    headings (n, 3, unit centrelines), yaw, pitch, speeds, path_lengths, alive (n,), links
    (k, 2 vehicle ids), target_positions (t, 3), targets_found (t,), collisions, wall_contacts,
    min_separation_m."""

    def __getattr__(self, key):
        try:
            return self[key]
        except KeyError:
            raise AttributeError(key) from None


class World(_core.World):
    """A scenario's world stepped from Python.

    ``agents`` replaces the scenario's C++ agents where given: a list (one per vehicle, None to
    keep the C++ agent), a dict ``{vehicle id: agent}``, or a callable ``id -> agent or None``.
    The scenario's algorithm still delimits rounds, judges the run and stops it.
    """

    def __init__(self, scenario, agents=None):
        super().__init__(scenario, agents)

    def snapshot(self):
        """The world now, as a :class:`Snapshot`."""
        return Snapshot(super().snapshot())

    def __iter__(self):
        """Rounds: yields the snapshot after each round until the run stops."""
        while True:
            stopped = self.round()
            yield self.snapshot()
            if stopped:
                return
