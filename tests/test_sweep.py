"""The reward ablation's model selection reads the held-out demonstrations only, never the intent."""

from __future__ import annotations

import ast
import inspect
import zlib

import numpy as np
import pandas as pd
import pytest

from shipstudy import config, states
from shipstudy.agents import task
from shipstudy.irl import reward as stage, sweep
from shipstudy.school import groundtruth


def fake_fit(prof, settings, progress=True):
    """A stand-in fit: a seeded random reward of the settings' shape (the selection logic is under test)."""
    rng = np.random.default_rng(zlib.crc32(repr((settings.form, settings.gamma, settings.seed)).encode()))
    shape = (states.N_STATES,) if settings.form == "state" else (states.N_STATES, states.N_ACTIONS)
    return {"reward": rng.normal(size=shape)}, {"meta": {"history": {"seconds": [0.0]}}}


@pytest.fixture
def quick():
    return config.profile("quick")


def test_selection_is_the_same_when_the_intent_is_swapped_or_unreadable(monkeypatch, quick):
    monkeypatch.setattr(stage, "load_or_build", fake_fit)
    rows = dict(list(sweep.candidates().items())[:3])

    for delta in {s.delta for s in rows.values()}:  # the school (whose students steer by the intent) first
        stage.operator(quick, delta)
        stage.demos_at(quick, next(iter(rows.values())), mirror=False)

    def forbidden(*args, **kwargs):
        raise AssertionError("the selection read the ground truth")

    monkeypatch.setattr(groundtruth, "reward_vector", forbidden)
    monkeypatch.setattr(groundtruth, "reward", forbidden)
    table, _ = sweep.run(quick, rows, seeds=(0, 1), progress=False)
    chosen = sweep.select(table, rows)
    monkeypatch.setattr(groundtruth, "reward_vector", lambda: -np.arange(states.N_STATES, dtype=float))
    table2, _ = sweep.run(quick, rows, seeds=(0, 1), progress=False)
    assert sweep.select(table2, rows) == chosen
    pd.testing.assert_frame_equal(table, table2)


def test_select_takes_the_highest_mean_criterion_over_seeds():
    table = pd.DataFrame({"configuration": ["a", "a", "b", "b", "c"], "seed": [0, 1, 0, 1, 0],
                          sweep.CRITERION: [-0.5, -0.1, -0.3, -0.2, 0.0]})
    assert sweep.select(table, ["a", "b"]) == "b"  # means -0.3 and -0.25; c is not a candidate
    assert sweep.select(table, ["a", "b", "c"]) == "c"


def test_the_sweep_module_never_imports_the_ground_truth():
    tree = ast.parse(inspect.getsource(sweep))
    names = [a.name for n in ast.walk(tree) if isinstance(n, (ast.Import, ast.ImportFrom))
             for a in n.names] + [n.module or "" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)]
    assert not any("groundtruth" in name for name in names)


def test_candidates_decide_at_the_dqn_interval():
    assert sweep.DECISION_INTERVAL == task.ShipTask().decision_interval
    assert {s.delta for s in sweep.candidates().values()} == {sweep.DECISION_INTERVAL}
    assert {s.form for s in sweep.candidates().values()} == {"state", "situation"}
    assert stage.THESIS in sweep.configurations().values() and stage.PAPER in sweep.configurations().values()
