"""The result objects of shipman: plain Python objects over the library's Prediction.

Measures are attributes named as results.json names them, the unit in the name (``_m``,
``_s``, ``_deg``, ``_kn``; docs/results.md); a measure a run did not reach is None.
Histories are NumPy arrays that view the library's samples without a copy (read-only,
SI units and radians as the library computes: ``t_s``, ``u_m_s``, ``v_m_s``,
``r_rad_s``, ``psi_rad``, ``x0_m``, ``y0_m``, ``rudder_rad``); the converted columns
(``heading_deg``, ``speed_kn`` ...) are computed from them on request. ``to_dataframe()``
gives a pandas table with the unit in every column name.
"""

from __future__ import annotations

import json

import numpy as np

_KNOT = 1852.0 / 3600.0  # [m/s], as shipman::units::kKnot


def _pandas():
    import pandas  # imported on use: the module needs NumPy only

    return pandas


class _Columns:
    """A history: the library's columns named in ``_SI`` as attributes, and the columns
    computed from the pose and rudder views."""

    _SI: tuple = ()

    def __init__(self, columns: dict):
        for name in self._SI:
            setattr(self, name, columns[name])

    def __len__(self) -> int:
        return len(self.t_s)

    @property
    def advance_m(self):
        """Earth-axis position along the initial course [m] (a view of x0_m)."""
        return self.x0_m

    @property
    def transfer_m(self):
        """Earth-axis position to starboard of it [m] (a view of y0_m; a port turn is negative)."""
        return self.y0_m

    @property
    def speed_kn(self):
        return np.hypot(self.u_m_s, self.v_m_s) / _KNOT

    @property
    def heading_deg(self):
        return np.degrees(self.psi_rad)

    @property
    def rudder_deg(self):
        """Rudder angle [deg], positive to port."""
        return np.degrees(self.rudder_rad)


class History(_Columns):
    """The time history of one run. Arrays are views of the library's samples (no copy)."""

    _SI = ("t_s", "u_m_s", "v_m_s", "r_rad_s", "psi_rad", "x0_m", "y0_m", "rudder_rad", "rudder_rate_rad_s")

    # The columns of results.json's histories (docs/results.md section 5), computed
    # (advance_m, transfer_m, speed_kn, heading_deg, rudder_deg: _Columns).
    @property
    def yaw_rate_deg_s(self):
        return np.degrees(self.r_rad_s)

    @property
    def drift_deg(self):
        """Drift angle beta = atan2(-v, u) [deg]."""
        return np.degrees(np.arctan2(-self.v_m_s, self.u_m_s))

    def to_dataframe(self):
        """One row per sample: results.json's history columns, then u_m_s and v_m_s."""
        pd = _pandas()
        return pd.DataFrame({
            "t_s": self.t_s, "rudder_deg": self.rudder_deg, "advance_m": self.advance_m,
            "transfer_m": self.transfer_m, "speed_kn": self.speed_kn, "heading_deg": self.heading_deg,
            "yaw_rate_deg_s": self.yaw_rate_deg_s, "drift_deg": self.drift_deg,
            "u_m_s": self.u_m_s, "v_m_s": self.v_m_s,
        })


def _measures(text: str) -> dict:
    """A run's object of results.json (JSON text from the library's own builder,
    shipman/io/results_json.hpp), its "run" flattened to ``status`` and ``message``."""
    data = json.loads(text)
    run = data.pop("run")
    data["status"] = run["status"]
    data["message"] = run.get("message", "")
    return data


class _Run:
    """A run's measures as attributes (results.json's names), its status and its history."""

    def __init__(self, core: dict):
        # {"measures": JSON text, "history": columns (absent for the turning-parameter table)}
        self._measures = _measures(core["measures"])
        history = core.get("history")
        self.history = History(history) if history is not None else None

    def __getattr__(self, name):
        measures = self.__dict__.get("_measures", {})
        if name in measures:
            return measures[name]
        raise AttributeError(f"{type(self).__name__} has no measure {name!r}; it has {', '.join(measures)}")

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self._measures))

    @property
    def ok(self) -> bool:
        """False when the run failed (diverged); ``message`` says when and why."""
        return self._measures.get("status") != "failed"

    def measures(self) -> dict:
        """The measures as a dict (results.json's keys; ``status``, ``message``)."""
        return dict(self._measures)

    def to_dataframe(self):
        """The time history as a pandas table (History.to_dataframe)."""
        if self.history is None:
            raise ValueError(f"this {type(self).__name__} has no history")
        return self.history.to_dataframe()

    def __repr__(self):
        shown = ", ".join(f"{k}={_short(v)}" for k, v in self._measures.items() if k != "message")
        return f"{type(self).__name__}({shown})"


def _short(v):
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, list) and len(v) > 4:
        return "[" + ", ".join(_short(x) for x in v[:4]) + ", ...]"
    return repr(v)


class TurningCircle(_Run):
    """A turning circle: rudder_deg, advance_90_m, transfer_90_m, max_advance_m,
    tactical_diameter_m, time_90_s, time_180_s, max_transfer_m, steady_radius_m,
    steady_drift_deg, steady_speed_kn; status and message; history."""


class Zigzag(_Run):
    """A zig-zag: rudder_deg, heading_deg, first_rudder_deg, overshoots_deg,
    overshoot_times_s, execute_times_s, reach_times_s, period_s; history."""


class PullOut(_Run):
    """A pull-out: rudder_deg, release_time_s, release_yaw_rate_deg_s,
    residual_yaw_rate_deg_s; history."""


class Spiral(_Run):
    """A spiral: ``steps`` (one dict per rudder setting: rudder_deg, steady_yaw_rate_deg_s,
    time_to_steady_s, speed_kn, drift_deg, radius_m, steady); history of the whole run.
    ``to_dataframe()`` is the steps table; ``history.to_dataframe()`` the time history."""

    def to_dataframe(self):
        return _pandas().DataFrame(self._measures["steps"])


class ReverseSpiral(_Run):
    """A reverse spiral: ``points`` (commanded_yaw_rate_deg_s, mean_yaw_rate_deg_s,
    mean_rudder_deg, speed_kn, time_s, steady, rudder_limited); ``to_dataframe()`` is that table."""

    def to_dataframe(self):
        return _pandas().DataFrame(self._measures["points"])


class CrashStopHistory(_Columns):
    """The crash stop's time history, every integration step from the order to the stop.
    Arrays are views of the library's samples (no copy), SI units and radians:
    ``t_s``, ``u_m_s``, ``v_m_s``, ``r_rad_s``, ``psi_rad``, ``x0_m``, ``y0_m``,
    ``track_m`` (distance run along the track), ``revolutions_rev_s``, ``rudder_rad``,
    ``rudder_rate_rad_s`` (the steering gear's, as in every history),
    ``thrust_N``, ``torque_N_m`` (of one propeller), ``engine_torque_N_m``,
    ``resistance_N``, ``blend`` (weight of the manoeuvring model, 0..1),
    ``pitch_angle_rad`` (beta); ``engine_phase`` is a list of names (reversing, coasting,
    braking, starting, astern)."""

    _SI = ("t_s", "u_m_s", "v_m_s", "r_rad_s", "psi_rad", "x0_m", "y0_m", "track_m", "revolutions_rev_s",
           "rudder_rad", "rudder_rate_rad_s", "thrust_N", "torque_N_m", "engine_torque_N_m", "resistance_N", "blend",
           "pitch_angle_rad")

    def __init__(self, columns: dict):
        super().__init__(columns)
        self.engine_phase = list(columns["engine_phase"])

    @property
    def rpm(self):
        """Shaft revolutions [1/min], negative astern."""
        return 60.0 * self.revolutions_rev_s

    @property
    def power_W(self):
        """2 pi n Q of one propeller [W], negative when the water drives the shaft."""
        return 2.0 * np.pi * self.revolutions_rev_s * self.torque_N_m

    def to_dataframe(self):
        """One row per sample, the columns of results.json's crash_stop history (docs/results.md)."""
        pd = _pandas()
        return pd.DataFrame({
            "t_s": self.t_s, "u_m_s": self.u_m_s, "speed_kn": self.speed_kn, "advance_m": self.advance_m,
            "transfer_m": self.transfer_m, "track_m": self.track_m, "heading_deg": self.heading_deg,
            "rudder_deg": self.rudder_deg, "revolutions_rev_s": self.revolutions_rev_s, "thrust_N": self.thrust_N,
            "torque_N_m": self.torque_N_m, "engine_torque_N_m": self.engine_torque_N_m, "power_W": self.power_W,
            "engine_phase": self.engine_phase,
        })


class CrashStop(_Run):
    """A crash stop (docs/stopping.md): rudder_deg, stopped, time_to_stop_s, track_reach_m,
    track_reach_l, head_reach_m, lateral_deviation_m, largest_lateral_deviation_m,
    heading_change_deg, shaft_reversal_time_s, approach_revolutions_rev_s,
    approach_torque_N_m, approach_power_W, assumptions (and assumptions_engine,
    assumptions_propeller), large_ship_allowance, time_limit_s, time_step_s; status and
    message; ``history`` a CrashStopHistory. The measures of the stop are None when the
    ship did not stop within time_limit_s."""

    def __init__(self, core: dict):
        # results.json's crash_stop (without its history), its "run" flattened as the
        # other maneuvers' status and message.
        super().__init__({"measures": core["measures"]})
        self.history = CrashStopHistory(core["history"])

    @property
    def ok(self) -> bool:
        """True when the ship stopped; False when it diverged or was still moving at time_limit_s."""
        return bool(self._measures.get("stopped"))


class ImoResult:
    """The IMO assessment (MSC.137(76), docs/imo.md).

    ``verdict`` is "pass", "fail" or "incomplete"; ``criteria`` a list of dicts and
    ``to_dataframe()`` a table of them: name, paragraph, unit, value, limit, margin
    (limit - value, > 0 passes), verdict, note. ``print(result)`` prints the verdict table
    as ``shipman imo`` does.
    """

    def __init__(self, data: dict, table: str, title: str):
        self._data = data
        self._table = table
        self.title = title
        self.length_m = data["length_m"]
        self.speed_m_s = data["speed_m_s"]
        self.l_over_v_s = data["l_over_v_s"]
        self.verdict = data["verdict"]
        self.passes = data["passes"]
        self.summary = data["summary"]
        self.criteria = data["criteria"]
        self.initial_turning = data["initial_turning"]
        self.turns = data["turns"]
        self.zigzags = data["zigzags"]

    def to_dataframe(self):
        pd = _pandas()
        columns = ["name", "paragraph", "unit", "value", "limit", "margin", "verdict", "note"]
        return pd.DataFrame([{c: k[c] for c in columns} for k in self.criteria], columns=columns)

    def to_dict(self) -> dict:
        """results.json's "imo" section (``shipman imo --json``)."""
        return json.loads(json.dumps(self._data))

    def __str__(self):
        return f"{self.title}\n{'=' * len(self.title)}\n\n{self._table.rstrip()}"

    def __repr__(self):
        return f"ImoResult(verdict={self.verdict!r}, summary={self.summary!r})"


class Prediction:
    """Everything a prediction gives (shipman::Prediction), built on access.

    ``turning_parameters`` (the page-4 table: a TurningCircle per turn, without history),
    ``turning_circles``, ``zigzags``, ``pull_outs`` (lists), ``spiral``, ``reverse_spiral``,
    ``crash_stop``, ``imo`` (or None when not run), ``stability`` (dict), ``warnings``,
    ``initial_rudder_deg``; ``results_json()`` is results.json as ``shipman predict --json``
    prints it, ``text_report()`` report.txt. ``to_dataframe()`` is the turning-parameter table.
    """

    def __init__(self, core):
        self._core = core
        self._cache = {}

    def _get(self, name, make):
        if name not in self._cache:
            self._cache[name] = make()
        return self._cache[name]

    title = property(lambda self: self._core.title)
    warnings = property(lambda self: list(self._core.warnings))
    initial_rudder_deg = property(lambda self: self._core.initial_rudder_deg)
    length_m = property(lambda self: self._core.length_m)
    beam_m = property(lambda self: self._core.beam_m)
    approach_speed_m_s = property(lambda self: self._core.approach_speed_m_s)

    @property
    def stability(self) -> dict:
        """results.json's stability; sigma12_imag None when the roots are real (results.json leaves it out)."""
        def make():
            data = json.loads(self._core.stability())
            if "sigma12_imag" in data:
                return data
            items = list(data.items())
            at = list(data).index("sigma3") + 1  # where results.json puts it for complex roots
            return dict(items[:at] + [("sigma12_imag", None)] + items[at:])
        return self._get("stability", make)

    @property
    def turning_parameters(self):
        return self._get("tp", lambda: [TurningCircle(d) for d in self._core.turning_parameters()])

    @property
    def turning_circles(self):
        return self._get("tc", lambda: [TurningCircle(d) for d in self._core.turning_circles()])

    @property
    def zigzags(self):
        return self._get("zz", lambda: [Zigzag(d) for d in self._core.zigzags()])

    @property
    def pull_outs(self):
        return self._get("po", lambda: [PullOut(d) for d in self._core.pull_outs()])

    @property
    def spiral(self):
        return self._get("sp", lambda: _maybe(Spiral, self._core.spiral()))

    @property
    def reverse_spiral(self):
        return self._get("rs", lambda: _maybe(ReverseSpiral, self._core.reverse_spiral()))

    @property
    def crash_stop(self):
        return self._get("cs", lambda: _maybe(CrashStop, self._core.crash_stop()))

    @property
    def imo(self):
        def make():
            text = self._core.imo_json()
            if text is None:
                return None
            return ImoResult(json.loads(text), self._core.imo_table(), self.title)
        return self._get("imo", make)

    def results_json(self) -> dict:
        """results.json (docs/results.md), as a dict."""
        return json.loads(self._core.results_json())

    def text_report(self) -> str:
        return self._core.text_report()

    def to_dataframe(self):
        """The turning-parameter table (page 4), one row per turn."""
        return _pandas().DataFrame([t.measures() for t in self.turning_parameters])

    def __repr__(self):
        return (f"Prediction({self.title!r}: {len(self._core.turning_parameters())} turning parameters, "
                f"{len(self.turning_circles)} turning circles, {len(self.zigzags)} zig-zags, "
                f"spiral {'yes' if self.spiral else 'no'}, IMO {self.imo.verdict if self.imo else 'not run'})")


def _maybe(cls, data):
    return None if data is None else cls(data)

