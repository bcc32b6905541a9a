"""The Dask task engine (:mod:`shipstudy.parallel`): the same results, in the same order, in this
process, on a one-worker cluster (reached through ``$SHIPSTUDY_SCHEDULER``) and on a two-worker
local cluster; failing tasks named; the evaluations' results independent of the worker count."""

from __future__ import annotations

import json
import logging
import os
import time

import numpy as np
import pytest

from shipstudy import config, parallel
from shipstudy.agents import registry
from shipstudy.errors import InputError
from shipstudy.evaluation import report, runner

QUICK = config.profile("quick")
ITEMS = list(range(6))
MARK = "SHIPSTUDY_TEST_MARK"
"""A variable of this process that must reach the workers (a ``SHIPSTUDY_*`` one)."""


def seeded_task(seed: int) -> dict:
    """Draws from the task's own seed, where it ran and what environment it saw; item 0 finishes last."""
    time.sleep(0.3 if seed == 0 else 0.0)
    import numba

    return {"draws": np.random.default_rng(seed).normal(size=4).tolist(), "pid": os.getpid(),
            "mark": os.environ.get(MARK), "omp": os.environ.get("OMP_NUM_THREADS"),
            "numba_threads": numba.get_num_threads()}


def failing_task(item: int) -> int:
    if item == 3:
        raise ValueError("bad item")
    if item == 4:
        raise InputError("some.yaml: field 'x' is wrong")
    return item


@pytest.fixture(scope="module")
def scheduler():
    """A one-worker local Dask cluster started by the test; yields its scheduler's address."""
    from distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None,
                      silence_logs=logging.ERROR) as cluster:
        yield cluster.scheduler_address


def expected() -> list:
    return [np.random.default_rng(seed).normal(size=4).tolist() for seed in ITEMS]


def test_in_process_one_and_two_workers_give_the_same_results_in_order(monkeypatch, scheduler):
    monkeypatch.setenv(MARK, "from-the-parent")
    monkeypatch.delenv(parallel.SCHEDULER_VARIABLE, raising=False)
    before = dict(os.environ)
    here = parallel.map_tasks(seeded_task, ITEMS, workers=1, progress=False)
    two = parallel.map_tasks(seeded_task, ITEMS, workers=2, progress=False)
    assert dict(os.environ) == before  # the cluster's thread settings did not leak into this process
    monkeypatch.setenv(parallel.SCHEDULER_VARIABLE, scheduler)
    one = parallel.map_tasks(seeded_task, ITEMS, workers=1, progress=False)

    for results in (here, one, two):
        assert [r["draws"] for r in results] == expected()  # same numbers, in the order of the items
    assert {r["pid"] for r in here} == {os.getpid()}
    for results in (one, two):
        assert os.getpid() not in {r["pid"] for r in results}
        assert {(r["mark"], r["omp"], r["numba_threads"]) for r in results} == {("from-the-parent", "1", 1)}
    assert len({r["pid"] for r in one}) == 1


def test_the_package_fingerprint_follows_every_source_file(tmp_path):
    import shutil

    root = tmp_path / "shipstudy"
    shutil.copytree(config.PACKAGE, root, ignore=shutil.ignore_patterns("__pycache__"))
    assert parallel.package_fingerprint(root) == parallel.package_fingerprint()
    (root / "sim" / "dynamics.py").write_text((root / "sim" / "dynamics.py").read_text() + "\n# an edit\n")
    assert parallel.package_fingerprint(root) != parallel.package_fingerprint()


def test_the_kept_cluster_is_started_again_when_the_package_changes(monkeypatch):
    """Workers keep the code they first imported: a changed package gets new workers."""
    monkeypatch.delenv(parallel.SCHEDULER_VARIABLE, raising=False)

    def pids() -> set:
        return set(parallel.map_tasks(lambda _: os.getpid(), range(4), workers=2, progress=False))

    first = pids()
    assert pids() <= first  # the same workers, kept
    monkeypatch.setattr(parallel, "package_fingerprint", lambda root=None: "an edited package")
    assert pids().isdisjoint(first)


def test_which_runs_in_process(monkeypatch):
    monkeypatch.delenv(parallel.SCHEDULER_VARIABLE, raising=False)
    assert parallel.runs_in_process() and parallel.runs_in_process(1) and parallel.runs_in_process(0)
    assert parallel.runs_in_process(4, n_tasks=1)  # one task: no cluster
    assert not parallel.runs_in_process(2, n_tasks=5)
    monkeypatch.setenv(parallel.SCHEDULER_VARIABLE, "tcp://127.0.0.1:8786")
    assert not parallel.runs_in_process(1, n_tasks=1)  # a real cluster: always on it ...
    assert parallel.runs_in_process(0)  # ... unless told to stay here
    assert parallel.map_tasks(failing_task, [], workers=2) == []  # nothing to do: no connection


@pytest.mark.parametrize("where", ["here", "cluster"])
def test_a_failing_task_is_named(monkeypatch, scheduler, where):
    monkeypatch.setenv(parallel.SCHEDULER_VARIABLE, scheduler if where == "cluster" else "")
    with pytest.raises(parallel.TaskError, match=r"numbers: task item-3 failed: ValueError: bad item") as info:
        parallel.map_tasks(failing_task, [0, 1, 2, 3], workers=1, desc="numbers", progress=False,
                           label=lambda i: f"item-{i}")
    assert isinstance(info.value.__cause__, ValueError) and info.value.index == 3
    with pytest.raises(InputError, match=r"^item-4: some\.yaml: field 'x' is wrong$"):
        parallel.map_tasks(failing_task, [4, 0], workers=1, progress=False, label=lambda i: f"item-{i}")


def test_an_unreachable_scheduler_is_a_one_line_input_error(monkeypatch):
    monkeypatch.setenv(parallel.SCHEDULER_VARIABLE, "tcp://127.0.0.1:9")  # nothing listens there
    monkeypatch.setattr(parallel, "CONNECT_TIMEOUT_S", 1.0)
    with pytest.raises(InputError, match=r"SHIPSTUDY_SCHEDULER='tcp://127.0.0.1:9': no Dask scheduler") as info:
        parallel.map_tasks(failing_task, [0, 1], progress=False)
    assert "\n" not in str(info.value)


def test_evaluations_do_not_depend_on_the_number_of_workers(monkeypatch):
    monkeypatch.delenv(parallel.SCHEDULER_VARIABLE, raising=False)
    args = (["expert", "expert"], ["crossing-port", "overtaking"], 1, 3, QUICK)  # expert: nothing to train
    serial = runner.evaluate_all(*args, progress=False, workers=1, reuse=False)
    parallel_ = runner.evaluate_all(*args, progress=False, workers=2, reuse=False)
    assert json.dumps(report.json_safe(parallel_)) == json.dumps(report.json_safe(serial))
    assert [(r["agent"], r["family"]) for r in parallel_] == [("expert", "crossing-port"), ("expert", "overtaking")] * 2
    assert all(len(r["episodes"]) == 1 for r in parallel_)


class _Counting:
    """A stand-in agent (keeps its rudder) that notes in every reset which object sails."""

    discrete, name = False, "counting"

    def __init__(self):
        self.sailed = set()

    def reset(self, env):
        self.sailed.add(id(self))

    def act(self, observation, env):
        return 0.0


def test_evaluate_all_loads_each_named_agent_once_and_sails_a_copy_per_family(monkeypatch, tmp_path):
    """A load re-plans the agent's artifact (for irl-dqn the whole reward selection, tens of seconds):
    once per name, however many families, and each family gets its own copy of the agent."""
    monkeypatch.delenv(parallel.SCHEDULER_VARIABLE, raising=False)
    monkeypatch.setattr(config, "PROCESSED", tmp_path / "processed")
    monkeypatch.setattr(registry, "description", lambda name, prof=None, agent=None: {"agent": name})
    made = []

    def load(name, prof=None, train_if_missing=True):
        made.append(_Counting())
        return made[-1]

    monkeypatch.setattr(runner, "load_agent", load)
    sailed = []
    real = runner.evaluate

    def evaluate(agent, *args, **kwargs):
        sailed.append(agent)
        return real(agent, *args, **kwargs)

    monkeypatch.setattr(runner, "evaluate", evaluate)
    results = runner.evaluate_all(["counting", "counting"], ["crossing-port", "overtaking", "head-on"], 1, 3, QUICK,
                                  progress=False, workers=1)
    assert len(made) == 1  # one load for the name, not one per family (nor per repetition)
    assert len(results) == 6 and len({id(a) for a in sailed}) == 6 and made[0] not in sailed
    assert all(len(a.sailed) == 1 for a in sailed)  # every copy sailed one family only


def test_a_stored_evaluation_is_read_not_sailed_again(monkeypatch, tmp_path):
    """Each (named agent, family file) evaluation is an artifact: sailed once, then read while what made it
    is unchanged; another seed is another evaluation; ``reuse=False`` sails it again."""
    monkeypatch.delenv(parallel.SCHEDULER_VARIABLE, raising=False)
    monkeypatch.setattr(config, "PROCESSED", tmp_path / "processed")
    sailed = []
    real = runner.evaluate

    def evaluate(agent, family, *args, **kwargs):
        sailed.append(family)
        return real(agent, family, *args, **kwargs)

    monkeypatch.setattr(runner, "evaluate", evaluate)
    args = (["expert"], ["crossing-port"], 1, 5, QUICK)
    first = runner.evaluate_all(*args, progress=False)
    again = runner.evaluate_all(["expert"], ["crossing-port", "overtaking"], 1, 5, QUICK, progress=False)
    assert len(sailed) == 2  # crossing-port once, overtaking once
    assert json.dumps(report.json_safe(again[0])) == json.dumps(report.json_safe(first[0]))
    direct = real(registry.load("expert", QUICK), "crossing-port", 1, 5, QUICK, progress=False)  # the reference
    assert json.dumps(report.json_safe(again[0])) == json.dumps(report.json_safe(direct))
    assert len(list((tmp_path / "processed" / QUICK.name / "evaluations").glob("expert--*.npz"))) == 2
    other_seed = runner.evaluate_all(["expert"], ["crossing-port"], 1, 6, QUICK, progress=False)
    assert len(sailed) == 3 and other_seed[0]["seed"] == 6
    runner.evaluate_all(*args, progress=False, reuse=False)
    assert len(sailed) == 4


# --- a real cluster: a scheduler and two workers, separate processes started by the `dask` command line -------


@pytest.fixture
def dask_cluster(tmp_path):
    """``dask scheduler`` and two ``dask worker`` processes on localhost, as one would start them on a cluster's
    machines; yields ``(scheduler address, the workers' data folder)``.

    The workers find the data through ``SHIPSTUDY_DATA`` (a shared file system on a real cluster): a folder of
    their own whose ``raw`` and ``interim`` folders are this checkout's (the school and the upstream artifacts,
    made by the caller) and whose ``processed`` folder is new, so that what they make is theirs.
    """
    import subprocess
    import sys
    from pathlib import Path

    from distributed import Client

    data = tmp_path / "cluster-data"
    (data / "processed").mkdir(parents=True)
    for name in ("raw", "interim"):
        (config.DATA / name).mkdir(parents=True, exist_ok=True)
        (data / name).symlink_to(config.DATA / name)
    env = {**os.environ, **parallel.THREAD_VARIABLES, "SHIPSTUDY_DATA": str(data)}
    env.pop(parallel.SCHEDULER_VARIABLE, None)
    dask, file, log = Path(sys.executable).with_name("dask"), tmp_path / "scheduler.json", open(tmp_path / "log", "w")
    started = [subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                 "--scheduler-file", file], env=env, stdout=log, stderr=subprocess.STDOUT)]
    try:
        for _ in range(300):
            if file.exists() or started[0].poll() is not None:
                break
            time.sleep(0.1)
        for i in range(2):
            started.append(subprocess.Popen([dask, "worker", "--scheduler-file", file, "--nthreads", "1",
                                             "--no-dashboard", "--memory-limit", "0", "--name", f"worker-{i}"],
                                            env=env, stdout=log, stderr=subprocess.STDOUT))
        with Client(scheduler_file=str(file), timeout=60) as client:
            client.wait_for_workers(2, timeout=120)
            address = client.scheduler.address
        yield address, data
    finally:
        try:  # the scheduler closes itself and its workers at once
            with Client(scheduler_file=str(file), timeout=10) as client:
                client.shutdown()
        except Exception:  # a cluster that never came up: its processes are ended below
            pass
        for process in reversed(started):  # the processes this fixture started, by their handles
            try:
                process.wait(timeout=15)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
        log.close()


def test_a_study_on_a_real_cluster_gives_the_bytes_of_the_run_in_this_process(monkeypatch, tmp_path, dask_cluster):
    from shipstudy.irl import sweep

    address, data = dask_cluster
    rows = dict(list(sweep.candidates().items())[:2])  # a small sweep: two reward fits of the quick profile,
    short = config.Profile(**{**QUICK.to_dict(), "irl_epochs": 5})  # at 5 epochs (the bytes are compared, not the fit)
    evaluation = (["expert"], ["crossing-port", "overtaking"], 1, 3, QUICK)  # a small evaluation (nothing to train)
    monkeypatch.delenv(parallel.SCHEDULER_VARIABLE, raising=False)
    monkeypatch.setattr(config, "PROCESSED", tmp_path / "here")
    here = sweep.run(short, rows, seeds=(0,), progress=False)
    here_eval = runner.evaluate_all(*evaluation, progress=False, reuse=False)

    monkeypatch.setattr(config, "PROCESSED", data / "processed")
    monkeypatch.setenv(parallel.SCHEDULER_VARIABLE, address)
    pids = parallel.map_tasks(lambda _: os.getpid(), range(8), workers=2, progress=False)
    assert len(set(pids)) == 2 and os.getpid() not in pids  # the tasks run in the two worker processes
    there = sweep.run(short, rows, seeds=(0,), workers=2, progress=False)
    there_eval = runner.evaluate_all(*evaluation, progress=False, workers=2, reuse=False)

    timing = ["fit seconds"]
    assert there[0].drop(columns=timing).to_json() == here[0].drop(columns=timing).to_json()
    assert there[1].keys() == here[1].keys()
    for key, reward in here[1].items():
        assert np.asarray(there[1][key]).tobytes() == np.asarray(reward).tobytes(), key
    assert json.dumps(report.json_safe(there_eval)) == json.dumps(report.json_safe(here_eval))
    made = sorted(p.name for p in (data / "processed" / QUICK.name).glob("reward-*.npz"))
    assert made == sorted(p.name for p in (tmp_path / "here" / QUICK.name).glob("reward-*.npz")) and len(made) == 2
