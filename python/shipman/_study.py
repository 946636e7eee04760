"""Studies from Python: a study file, or cases given as overrides of one ship file, run
by the library on N threads with the GIL released (docs/study.md), or as shards on a
dask.distributed cluster, merged as `shipman merge` merges them (docs/python.md 5.1)."""

from __future__ import annotations

import io
import json
import numbers
import os
import uuid
import zlib
from collections.abc import Mapping

from . import _shipman
from ._results import Prediction, _pandas
from ._toml import toml_key, toml_value
from .errors import InputError

#: The most shards a study takes: the most cases a study has (docs/study.md 1, [monte_carlo] count).
MAX_SHARDS = 1000000


class StudyResult:
    """A study's results: ``summary`` (pandas DataFrame of summary.csv: index, name, role,
    status, message, each input varied with its unit in the name, each key parameter;
    docs/study.md section 6) and ``summary_csv`` (its text, the file ``shipman study``
    writes), ``statistics`` (Monte-Carlo: statistics.csv as a DataFrame, else None) and
    ``statistics_csv`` (its text; only the header when not a Monte-Carlo), ``report``
    (report.txt), ``to_dict()`` (study.json), ``predictions`` (each case's Prediction when
    run with keep_predictions=True)."""

    def __init__(self, core):
        self._core = core
        self.title = core.title
        self.kind = core.kind
        self.warnings = list(core.warnings)
        self.summary_csv = core.summary_csv()
        self.summary = _pandas().read_csv(io.StringIO(self.summary_csv), keep_default_na=False,
                                          na_values=[""])
        self.statistics_csv = statistics = core.statistics_csv()
        self.statistics = (_pandas().read_csv(io.StringIO(statistics))
                           if statistics.count("\n") > 1 else None)
        self.report = core.report()

    def to_dict(self) -> dict:
        return json.loads(self._core.study_json())

    @property
    def predictions(self):
        return [None if p is None else Prediction(p) for p in self._core.predictions()]

    def pass_rate(self, metric: str = "imo_all_pass") -> float:
        """The share of the cases that ran whose ``metric`` column is 1 (default: the IMO verdict)."""
        column = self.summary[metric].dropna()
        return float((column == 1).mean()) if len(column) else float("nan")

    def __repr__(self):
        return f"StudyResult({self.title!r}, {self.kind}, {len(self.summary)} cases)"


def run_study(study=None, *, ship=None, cases=None, jobs: int | None = None, options: Mapping | None = None,
              maneuvers: str | None = None, title: str = "study from Python",
              keep_predictions: bool = False, client=None, shards: int | None = None) -> StudyResult:
    """Runs a study on ``jobs`` threads (None: every core), the GIL released.

    Either ``study``, the path of a study file (docs/study.md), run as ``shipman study`` runs
    it; or ``ship`` (a Ship or a path) and ``cases``: a list whose items are a Ship of that
    same file (its overrides are the case), a mapping of overrides, or a (name, mapping)
    pair; or a mapping of name to overrides. The library writes those as the [[case]]s of a
    study over the ship file and runs it as it runs a study file, so each case is checked
    and measured as there. ``options`` is a study's [options] for every case (``classic``,
    ``rtol`` ...); ``maneuvers`` is TOML text of a [maneuvers] table for every case
    (without it, each runs the ship file's maneuvers). The summary is the library's
    summary.csv, the file ``shipman study`` writes.

    ``client``, a ``dask.distributed.Client``: the study is split into ``shards`` shards
    (default: the threads of the client's workers), shard I being the cases with index %
    shards == I as ``shipman study --shard I/N`` runs them; each runs as one task in a
    worker, on ``jobs`` threads (None: 1, the worker's threads being the parallelism), and
    the shards are merged as ``shipman merge`` merges them: the summary, statistics and
    report are those of a single run, byte for byte. The workers need this shipman version
    and the study's files at the same paths (docs/python.md 5.1)."""
    if client is None and shards is not None:
        raise TypeError("shards= splits a study over a dask client: give client= too")
    if client is None:
        workers = 0 if jobs is None else int(jobs)
        if workers < 0:
            raise ValueError("jobs must be a whole number >= 1 (or None: every core)")
    if study is not None:
        if ship is not None or cases is not None or options is not None or maneuvers is not None:
            raise TypeError("give a study file, or ship and cases, not both")
        source = ("file", os.fspath(study), os.getcwd())
    elif ship is None or cases is None:
        raise TypeError("run_study needs a study file, or ship= and cases=")
    else:
        source = ("text", study_text(ship, cases, options=options, maneuvers=maneuvers, title=title),
                  "run_study(cases=...)", os.getcwd())
    if client is not None:
        return _run_on_client(client, source, jobs, shards, keep_predictions)
    if source[0] == "file":
        return StudyResult(_shipman.run_study_file(source[1], workers, keep_predictions))
    return StudyResult(_shipman.run_study_text(*source[1:], workers, keep_predictions))


def _run_shard(source, jobs: int, shard_index: int, shard_count: int) -> dict:
    """One shard, in a dask worker: its study.json text, the base file's warnings and the
    worker's shipman version; bad input is returned as data (message and problems), which
    the caller raises as the InputError a run without client raises."""
    try:
        if source[0] == "file":
            path, directory = source[1], source[2]
            # The path as given names the files in the summary and report, as without client: a
            # relative one must mean the same file here.
            if not os.path.isabs(path) and os.getcwd() != directory:
                raise InputError(f"{path}: a relative study path, given in {directory}; this worker runs in "
                                 f"{os.getcwd()}: give the study file's absolute path",
                                 [(path, 0, "", f"a relative path given in {directory}; this worker runs in "
                                                f"{os.getcwd()}: give the study file's absolute path")])
            core = _shipman.run_study_file(path, jobs, False, shard_index, shard_count)
        else:
            core = _shipman.run_study_text(*source[1:], jobs, False, shard_index, shard_count)
    except InputError as e:
        return {"version": _shipman.library_version, "error": str(e), "problems": [tuple(p) for p in e.problems]}
    # Compressed for the trip to the client (about 5 kB of JSON per case, a tenth of it compressed).
    return {"version": _shipman.library_version, "study_json": zlib.compress(core.study_json().encode(), 6),
            "warnings": list(core.warnings)}


def _whole(value, name: str, low: int, high: int) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or not low <= value <= high:
        raise ValueError(f"{name} must be a whole number from {low} to {high}, found {value!r}")
    return int(value)


def _check_client(client):
    try:
        from distributed import Client
    except ImportError as e:
        raise TypeError(f"client must be a dask.distributed.Client, found {type(client).__name__}; "
                        f"dask.distributed is not importable here ({e}; Debian: python3-distributed)") from None
    if not isinstance(client, Client):
        raise TypeError(f"client must be a dask.distributed.Client, found {type(client).__name__}")
    if client.asynchronous:
        raise TypeError("client is an asynchronous Client; run_study waits for the shards: give a synchronous one")


def _run_on_client(client, source, jobs, shards, keep_predictions) -> StudyResult:
    _check_client(client)
    from distributed import as_completed
    if keep_predictions:
        raise ValueError("keep_predictions=True is not available with client=: the predictions stay in the workers")
    jobs = 1 if jobs is None else _whole(jobs, "jobs (threads per shard)", 1, 4096)
    if shards is None:
        shards = sum(client.nthreads().values())
        if shards == 0:
            raise ValueError("the client's cluster has no workers yet: start them, or give shards=")
    shards = _whole(shards, "shards", 1, MAX_SHARDS)
    token = uuid.uuid4().hex[:12]
    futures = [client.submit(_run_shard, source, jobs, i, shards, key=f"shipman-study-{token}-shard-{i}-of-{shards}")
               for i in range(shards)]
    position = {f.key: i for i, f in enumerate(futures)}
    pieces, warnings = [None] * shards, None
    try:
        # Each shard is read back as it arrives and its text dropped: the client holds the
        # cases' results once, not their JSON too.
        for future in as_completed(futures):
            i = position[future.key]
            d = future.result()
            future.release()
            if d["version"] != _shipman.library_version:
                raise RuntimeError(f"shard {i}/{shards} ran on a worker with shipman {d['version']}, this process has "
                                   f"{_shipman.library_version}: the shards would not be one program's results")
            if "error" in d:  # the same for every shard: the study's
                client.cancel(futures)
                raise InputError(d["error"], d["problems"])
            if i == 0:
                warnings = d["warnings"]
            source_name = f"shard {i}/{shards}"
            pieces[i] = (source_name, _shipman.study_shard_from_json(zlib.decompress(d["study_json"]), source_name))
    finally:
        for f in futures:
            f.release()
    return StudyResult(_shipman.merge_study_shards(pieces, warnings))


def study_text(ship, cases, *, options=None, maneuvers=None, title="study from Python") -> str:
    """The study file (TOML) run_study writes for ``ship`` and ``cases``."""
    from . import Ship  # here: the package imports this module

    path = ship.path if isinstance(ship, Ship) else os.fspath(ship)
    if isinstance(ship, Ship) and ship.overrides:
        raise ValueError("the base of a study is a ship file as it is; give its overrides as a case")
    if isinstance(cases, Mapping):
        cases = list(cases.items())
    lines = ["[study]", f"title = {toml_value(title)}", f"base = {toml_value(os.path.abspath(path))}", ""]
    if maneuvers:
        lines += ["[maneuvers]", maneuvers.strip(), ""]
    if options:
        lines += ["[options]"] + [f"{toml_key(k)} = {toml_value(v)}" for k, v in options.items()] + [""]
    for i, case in enumerate(cases):
        if isinstance(case, Ship):
            if os.path.abspath(case.path) != os.path.abspath(path):
                raise ValueError(f"case {i}: {case.path} is not the study's ship file {path}")
            name, overrides = f"case_{i}", case.overrides
        elif isinstance(case, Mapping):
            name, overrides = f"case_{i}", case
        elif isinstance(case, tuple) and len(case) == 2:
            name, overrides = case
        else:
            raise TypeError(f"case {i}: expected a Ship, a mapping of overrides or a (name, mapping) pair")
        lines += ["[[case]]", f"name = {toml_value(str(name))}", f"set = {toml_value(dict(overrides))}", ""]
    lines += ["[output]", "histories = false", "plots = []", ""]
    return "\n".join(lines)
