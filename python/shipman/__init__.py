"""shipman: prediction of the standard maneuvers of surface ships, from Python.

The engine is shipman's C++ library (nonlinear Abkowitz model, successor of DTMB XPMC,
1965), bound with pybind11; docs/python.md is the guide. In brief::

    import shipman
    ship = shipman.load_ship("data/ships/mariner.toml")
    print(shipman.imo(ship))                               # the IMO verdict table
    turn = shipman.turning_circle(ship, rudder_deg=35)     # a TurningCircle
    turn.tactical_diameter_m, turn.history.x0_m            # a measure, a NumPy array
    p = shipman.predict(ship, classic=True)                # the whole set, as `shipman predict --classic`
    stop = shipman.crash_stop(ship)                        # a CrashStop: stop.track_reach_l, stop.history.rpm
    faster = ship.with_overrides({"steering.rate": "5 deg/s"})
    study = shipman.run_study("examples/inertia/study.toml", jobs=2)
    study.summary                                          # a pandas DataFrame

Units: results carry their unit in their name (``_m``, ``_s``, ``_deg``, ``_kn``, as
results.json); arguments are in degrees, seconds and the ship file's units. Rudder
angles are positive to port; a port turn has negative transfer (docs/conventions.md).
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping

from . import _shipman
from ._results import (CrashStop, CrashStopHistory, History, ImoResult, Prediction, PullOut, ReverseSpiral,
                       Spiral, TurningCircle, Zigzag)
from ._toml import toml_value
from .errors import InputError, OutputError, Problem

__version__ = _shipman.library_version
Spec = _shipman.Spec
ZigzagSpec = _shipman.ZigzagSpec
SpiralSpec = _shipman.SpiralSpec
ReverseSpiralSpec = _shipman.ReverseSpiralSpec

__all__ = [
    "__version__", "load_ship", "Ship", "predict", "turning_circle", "zigzag", "spiral", "pull_out", "crash_stop",
    "imo", "run_study", "StudyResult", "standard_spec", "Spec", "ZigzagSpec", "SpiralSpec", "ReverseSpiralSpec",
    "Prediction", "TurningCircle", "Zigzag", "Spiral", "PullOut", "ReverseSpiral", "CrashStop", "ImoResult",
    "History", "CrashStopHistory", "InputError", "OutputError", "Problem", "tune_heap",
]


class Ship:
    """A ship file as the library's loader read and checked it, with overrides applied.

    Made by :func:`load_ship` or :meth:`with_overrides`; ``path``, ``overrides`` (dict of
    ship-file key to value), ``title``, ``warnings`` (plausible but suspicious data, with
    file and line), ``length_m``, ``beam_m``, ``approach_speed_m_s``, ``max_rudder_deg``,
    ``key_lines`` (the line of every key read).
    """

    def __init__(self, core, overrides: dict):
        self._core = core
        self.overrides = dict(overrides)

    path = property(lambda self: self._core.path)
    title = property(lambda self: self._core.title)
    warnings = property(lambda self: list(self._core.warnings))
    key_lines = property(lambda self: dict(self._core.key_lines))
    length_m = property(lambda self: self._core.length_m)
    beam_m = property(lambda self: self._core.beam_m)
    approach_speed_m_s = property(lambda self: self._core.approach_speed_m_s)
    max_rudder_deg = property(lambda self: self._core.max_rudder_deg)
    sha256 = property(lambda self: self._core.sha256)

    def with_overrides(self, overrides: Mapping) -> "Ship":
        """The same ship file read again with ``overrides`` (ship-file key -> value) set over
        it, after those this ship has (a key given again replaces its value).

        Keys are ship-file keys (``coefficients.NRDOT``, ``approach.speed``,
        ``maneuvers.zigzag[0].rudder_deg``; docs/ship-file.md) or ``options.NAME`` (a
        study's [options]: ``options.rtol``, ``options.classic`` ...). Values are written as
        in the file: quantities as strings with their unit (``"12 kn"``), coefficients as
        numbers in the file's ``model.coefficient_scale`` (the MARINER's is 1e-5, so
        ``{"coefficients.NRDOT": 92.7}`` means 92.7e-5). The library applies and checks them
        as ``shipman predict --set`` does; a bad value raises InputError naming
        ``with_overrides`` and the key."""
        if not isinstance(overrides, Mapping):
            raise TypeError("with_overrides takes a mapping of ship-file key to value")
        merged = {**self.overrides, **dict(overrides)}
        return _load(self.path, merged)

    @property
    def maneuvers(self) -> Spec:
        """The ship file's [maneuvers] (or the 1965 standard set when it has none), as a Spec."""
        return _shipman.ship_maneuvers(self._core)

    def __repr__(self):
        more = f", overrides={self.overrides!r}" if self.overrides else ""
        return f"Ship({self.path!r}{more}: {self.title!r})"


def _load(path, overrides: dict) -> Ship:
    settings = []
    for key, value in overrides.items():
        if not isinstance(key, str):
            raise TypeError(f"a ship-file key must be a str, not {type(key).__name__}")
        settings.append((key, toml_value(value)))
    return Ship(_shipman.load_ship(os.fspath(path), settings), overrides)


def load_ship(path) -> Ship:
    """Reads and validates a ship file (TOML, docs/ship-file.md). Raises InputError with
    every problem of the file, each with file, line and key."""
    return _load(path, {})


def standard_spec() -> Spec:
    """The 1965 standard set with the additions of shipman (PredictionSpec standard_1965_spec()):
    turning parameters 5..40 deg, the 35 deg turning circle, 20/20 and 10/10 zig-zags, the
    spiral, the IMO assessment, 20 deg pull-outs and the reverse spiral."""
    return _shipman.standard_1965_spec()


def _options(options: dict) -> list:
    return [(name, toml_value(value)) for name, value in options.items()]


def _ship(ship) -> Ship:
    if isinstance(ship, Ship):
        return ship
    if isinstance(ship, (str, os.PathLike)):
        return load_ship(ship)
    raise TypeError(f"expected a Ship (shipman.load_ship) or a path, found {type(ship).__name__}")


def _predict(ship, spec: Spec, classic: bool, options: dict) -> Prediction:
    ship = _ship(ship)
    if not isinstance(classic, bool):
        raise TypeError("classic must be True or False")
    return Prediction(_shipman.predict(ship._core, spec, classic, _options(options)))


def predict(ship, spec: Spec | None = None, *, classic: bool = False, **options) -> Prediction:
    """Predicts the maneuvers of ``spec`` (default: the ship file's [maneuvers], or the
    standard set; as ``shipman predict``), returning a :class:`Prediction`.

    ``classic=True`` is ``--classic`` (the 1965 program: fixed 1 s step, events at the step
    reached, neutral start). Other options are a study's [options] names, with the CLI's
    bounds and messages: ``integrator`` ("adaptive", "classic"), ``step_s``, ``rtol``,
    ``max_step_s``, ``initial_rudder`` ("exact", "rounded"), ``interpolation``, ``events``
    ("interpolated", "first_step_reached"), ``printed_distances`` (docs/study.md 1.2). The
    library runs with the GIL released."""
    ship = _ship(ship)
    return _predict(ship, ship.maneuvers if spec is None else spec, classic, options)


def turning_circle(ship, rudder_deg: float = 35.0, *, heading_change_deg: float = 450.0,
                   time_limit_s: float = 20000.0, classic: bool = False, **options) -> TurningCircle:
    """One turning circle, rudder ``rudder_deg`` (positive to port) held until the heading has
    changed by ``heading_change_deg`` or ``time_limit_s`` has passed. Options as predict()."""
    spec = Spec()
    spec.turning_circle_rudders = [math.radians(rudder_deg)]
    spec.turning_heading_change = math.radians(heading_change_deg)
    spec.turning_time_limit = float(time_limit_s)
    return _predict(ship, spec, classic, options).turning_circles[0]


def zigzag(ship, rudder_deg: float = 20.0, heading_deg: float | None = None, *, first: str = "starboard",
           duration_s: float = 550.0, classic: bool = False, **options) -> Zigzag:
    """One zig-zag ``rudder_deg``/``heading_deg`` (heading defaults to the rudder angle), the
    first order to ``first`` ("port" or "starboard"), run for ``duration_s``. Options as predict()."""
    if first not in ("port", "starboard"):
        raise ValueError(f'first must be "port" or "starboard", not {first!r}')
    z = ZigzagSpec()
    z.rudder = math.radians(rudder_deg)
    z.heading = math.radians(rudder_deg if heading_deg is None else heading_deg)
    z.first_side = 1 if first == "port" else -1
    z.duration = float(duration_s)
    spec = Spec()
    spec.zigzags = [z]
    return _predict(ship, spec, classic, options).zigzags[0]


def spiral(ship, dsm_deg=None, dsmd_deg=None, *, max_step_time_s: float | None = None, classic: bool = False,
           **options) -> Spiral:
    """The spiral: rudder from DSM1 down to DSM4 and back (``dsm_deg``, four angles,
    decreasing) in steps DSMD1..DSMD3 (``dsmd_deg``); defaults: the standard set's
    (25, 10, -10, -25) and (5, 1, 5). ``max_step_time_s`` ends each step (the 1965 sloped
    loop). Options as predict()."""
    s = standard_spec().spiral
    if dsm_deg is not None:
        s.dsm = [math.radians(a) for a in dsm_deg]
    if dsmd_deg is not None:
        s.dsmd = [math.radians(a) for a in dsmd_deg]
    if max_step_time_s is not None:
        s.max_step_time = float(max_step_time_s)
    spec = Spec()
    spec.spiral = s
    return _predict(ship, spec, classic, options).spiral


def pull_out(ship, rudder_deg: float = 20.0, *, classic: bool = False, **options) -> PullOut:
    """A pull-out test: a steady turn at ``rudder_deg`` (signed, port positive), then the
    rudder returned to neutral. Options as predict()."""
    spec = Spec()
    spec.pull_out_rudders = [math.radians(rudder_deg)]
    return _predict(ship, spec, classic, options).pull_outs[0]


def crash_stop(ship, *, classic: bool = False, **options) -> CrashStop:
    """The crash stop (docs/stopping.md): full astern ordered at the approach speed, the
    rudder at the ship file's ``stopping.rudder``, until the ship is dead in the water.
    Needs the ship file's [stopping] tables (docs/ship-file.md section 7); vary them with
    ``ship.with_overrides({"stopping.engine.astern_power": 0.5})``. The stop is integrated
    with its own fixed RK4 step (L / u0 / 200), so the integrator options do not change it;
    ``classic`` and ``options`` are predict()'s and set the approach (its neutral rudder).
    Raises ValueError for a ship file without [stopping]."""
    ship = _ship(ship)
    spec = Spec()
    spec.crash_stop = True
    stop = _predict(ship, spec, classic, options).crash_stop
    if stop is None:
        raise ValueError(f"{ship.path}: stopping: missing; the crash stop needs the ship file's [stopping], "
                         "[stopping.propeller] and [stopping.engine] tables (docs/ship-file.md section 7)")
    return stop


def imo(ship, *, classic: bool = False, **options) -> ImoResult:
    """The IMO manoeuvrability criteria (MSC.137(76)), as ``shipman imo``: ``print()`` it for
    the verdict table, ``to_dataframe()`` for value, limit, margin and verdict."""
    spec = Spec()
    spec.imo = True
    return _predict(ship, spec, classic, options).imo


def tune_heap() -> None:
    """Sets glibc's heap as the shipman CLI does (large blocks from the main heap, kept for
    reuse, transparent huge pages; apps/common/heap_tuning.hpp). It changes malloc for the
    whole Python process, so it is not done on import; a process that runs many predictions
    gains severalfold (bench/README.md). Call it once, before the first prediction."""
    _shipman.tune_heap()


from ._study import StudyResult, run_study  # noqa: E402  (uses the names above)
