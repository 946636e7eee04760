"""A study run on a dask.distributed cluster (run_study(..., client=...), docs/python.md 5.1)
equals the same study run in one piece: its shards, each a task in a worker, merged as
`shipman merge` merges them, give the single run's summary.csv, statistics.csv and
report.txt byte for byte, and the CLI's own summary (issue 23, item 7)."""

import pytest

try:
    from distributed import Client, LocalCluster
except ImportError as e:  # setup.sh installs python3-distributed: this is for other machines only
    pytest.skip(f"dask.distributed is not importable ({e}); Debian: apt-get install python3-distributed",
                allow_module_level=True)

import shipman
from conftest import MARINER, run_cli

# A small Monte-Carlo of the MARINER with the IMO set: 24 samples and the nominal case, a
# second of work. NRDOT's 150 % spread makes some samples negative, which the loader
# rejects: those cases are "invalid" with the loader's message, which must survive the
# shards and the merge too.
STUDY = f"""
[study]
title = "dask: small Monte-Carlo"
base = "{MARINER}"

[maneuvers]
turning_parameter_rudder_deg = [35]
imo = true

[monte_carlo]
count = 24
seed = 23

[[monte_carlo.parameter]]
keys = ["coefficients.Y*", "coefficients.N*"]
exclude = ["coefficients.*DOT"]
distribution = "normal"
sd_percent = 5

[[monte_carlo.parameter]]
key = "coefficients.NRDOT"
distribution = "normal"
sd_percent = 150

[output]
histories = false
plots = []
"""


@pytest.fixture(scope="module")
def study_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("dask") / "study.toml"
    path.write_text(STUDY)
    return path


@pytest.fixture(scope="module")
def single(study_file):
    return shipman.run_study(study_file, jobs=1)


@pytest.fixture(scope="module")
def processes():
    """Two worker processes of one thread each: the shards cross process boundaries."""
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster, \
            Client(cluster) as client:
        yield client


@pytest.fixture(scope="module")
def threads():
    with LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=":0") as cluster, \
            Client(cluster) as client:
        yield client


def same(a, b):
    assert a.summary_csv == b.summary_csv
    assert a.report == b.report
    assert (a.statistics is None) == (b.statistics is None)
    assert a.statistics_csv == b.statistics_csv
    assert (a.title, a.kind, a.warnings) == (b.title, b.kind, b.warnings)


def test_the_study_has_every_kind_of_case(single):
    status = list(single.summary["status"])
    assert len(status) == 25 and status.count("ok") >= 10 and "invalid" in status
    assert single.statistics is not None and "imo_all_pass" in single.summary.columns


def test_shards_on_worker_processes_equal_a_single_run(single, study_file, processes, tmp_path):
    assert sum(processes.nthreads().values()) == 2
    ours = shipman.run_study(study_file, client=processes)  # default: one shard per worker thread
    same(ours, single)
    # ... and the CLI's single run.
    run_cli("study", study_file, "-o", tmp_path / "cli", "--no-plots", "-q", "--jobs", "1", expect=4)  # 4: invalid cases
    assert ours.summary_csv == (tmp_path / "cli" / "summary.csv").read_text()
    assert ours.statistics_csv == (tmp_path / "cli" / "statistics.csv").read_text()
    assert ours.report == (tmp_path / "cli" / "report.txt").read_text()


@pytest.mark.parametrize("shards", [1, 3, 7, 40])
def test_any_shard_count_gives_the_same_summary(single, study_file, processes, shards):
    # 40 shards for 25 cases: some shards are empty, which the merge takes.
    same(shipman.run_study(study_file, client=processes, shards=shards, jobs=1), single)


def test_cases_from_python_on_threads_equal_the_run_without_client(mariner, threads):
    cases = [("light", {"coefficients.NRDOT": 73.1}), ("heavy", {"coefficients.NRDOT": 92.7}),
             ("slow", {"approach.speed": "12 kn"}), ("quick gear", {"steering.rate": "2.5 deg/s"})]
    maneuvers = "imo = false\nturning_parameter_rudder_deg = [35.0]\nturning_circle_rudder_deg = []\n"
    alone = shipman.run_study(ship=mariner, cases=cases, maneuvers=maneuvers, jobs=2)
    spread = shipman.run_study(ship=mariner, cases=cases, maneuvers=maneuvers, client=threads, shards=3)
    same(spread, alone)
    assert list(spread.summary["name"]) == ["light", "heavy", "slow", "quick gear"]


def test_bad_input_raises_the_error_of_a_run_without_client(mariner, processes, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(STUDY.replace("count = 24", "count = -5"))
    with pytest.raises(shipman.InputError) as alone:
        shipman.run_study(bad)
    with pytest.raises(shipman.InputError) as spread:
        shipman.run_study(bad, client=processes)
    assert str(spread.value) == str(alone.value) and "monte_carlo.count" in str(spread.value)
    assert spread.value.problems == alone.value.problems
    with pytest.raises(shipman.InputError, match="steering.rate"):
        shipman.run_study(ship=mariner, cases=[{"steering.rate": "-1 deg/s"}], client=processes)


def test_a_relative_path_must_name_the_same_file_in_the_worker(study_file):
    # A worker in another directory would read another file (or none): refused, with the remedy.
    out = shipman._study._run_shard(("file", "study.toml", "/the/client/s/directory"), 1, 0, 2)
    assert "give the study file's absolute path" in out["error"] and out["problems"][0][0] == "study.toml"
    ok = shipman._study._run_shard(("file", str(study_file), "/anywhere"), 1, 1, 2)
    assert "error" not in ok and ok["version"] == shipman.__version__


def test_bad_clients_and_arguments_are_refused(study_file, processes):
    for client in ("tcp://127.0.0.1:8786", object(), 2):
        with pytest.raises(TypeError, match="client must be a dask.distributed.Client, found"):
            shipman.run_study(study_file, client=client)
    with pytest.raises(TypeError, match="shards= splits a study over a dask client"):
        shipman.run_study(study_file, shards=2)
    for shards in (0, -1, 2.5, True, 1000001):
        with pytest.raises(ValueError, match="shards must be a whole number from 1 to 1000000"):
            shipman.run_study(study_file, client=processes, shards=shards)
    with pytest.raises(ValueError, match="jobs"):
        shipman.run_study(study_file, client=processes, jobs=0)
    with pytest.raises(ValueError, match="keep_predictions"):
        shipman.run_study(study_file, client=processes, keep_predictions=True)


def test_a_worker_of_another_version_and_a_cluster_without_workers_are_refused(study_file, threads, monkeypatch):
    real = shipman._study._run_shard

    def older(*args):
        return {**real(*args), "version": "0.0.1"}

    monkeypatch.setattr(shipman._study, "_run_shard", older)  # the threads' worker runs this process's module
    with pytest.raises(RuntimeError, match=f"a worker with shipman 0.0.1, this process has {shipman.__version__}"):
        shipman.run_study(study_file, client=threads, shards=2)
    monkeypatch.undo()
    with LocalCluster(n_workers=0, processes=False, dashboard_address=":0") as empty, Client(empty) as client:
        with pytest.raises(ValueError, match="no workers yet: start them, or give shards="):
            shipman.run_study(study_file, client=client)


def test_the_binding_refuses_a_bad_shard_and_an_incomplete_merge(study_file):
    with pytest.raises(ValueError, match="0 <= I < N"):
        shipman._shipman.run_study_file(str(study_file), 1, False, 2, 2)
    part = shipman._shipman.run_study_file(str(study_file), 1, False, 0, 2)
    assert not part.complete and part.case_count == 13

    def shard(name):
        return (name, shipman._shipman.study_shard_from_json(part.study_json(), name))

    with pytest.raises(shipman.InputError, match="12 of the study's 25 cases are missing"):
        shipman._shipman.merge_study_shards([shard("shard 0/2")])
    with pytest.raises(shipman.InputError, match="is also in a"):
        shipman._shipman.merge_study_shards([shard("a"), shard("b")])
    with pytest.raises(shipman.InputError, match="junk: not a study.json"):
        shipman._shipman.study_shard_from_json("{", "junk")
