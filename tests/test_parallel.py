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


def test_evaluate_all_loads_each_named_agent_once_and_sails_a_copy_per_family(monkeypatch):
    """A load re-plans the agent's artifact (for irl-dqn the whole reward selection, tens of seconds):
    once per name, however many families, and each family gets its own copy of the agent."""
    monkeypatch.delenv(parallel.SCHEDULER_VARIABLE, raising=False)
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


def test_an_evaluation_made_once_in_a_process_is_taken_again_not_sailed_again(monkeypatch):
    monkeypatch.delenv(parallel.SCHEDULER_VARIABLE, raising=False)
    runner._DONE.clear()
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
    other_seed = runner.evaluate_all(["expert"], ["crossing-port"], 1, 6, QUICK, progress=False)
    assert len(sailed) == 3 and other_seed[0]["seed"] == 6
    runner.evaluate_all(*args, progress=False, reuse=False)
    assert len(sailed) == 4
