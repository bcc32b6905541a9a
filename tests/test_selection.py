"""The reward learned under the simulator's dynamics is fitted and chosen without the school's intent."""

from __future__ import annotations

import ast
import dataclasses
import importlib.util
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from shipstudy import config, school, states
from shipstudy.agents import mlirl, selection
from shipstudy.demos import demonstrations
from shipstudy.irl import manoeuvre_reward
from shipstudy.school import groundtruth, students

FIT_AND_SELECTION = ("shipstudy.manoeuvres.decisions", "shipstudy.manoeuvres.library", "shipstudy.manoeuvres.rollout",
                     "shipstudy.manoeuvres.basis", "shipstudy.manoeuvres.stage", "shipstudy.manoeuvres.situations",
                     "shipstudy.irl.trajectory", "shipstudy.irl.feature_reward", "shipstudy.irl.manoeuvre_reward",
                     "shipstudy.irl.epic", "shipstudy.agents.mlirl", "shipstudy.agents.selection",
                     "shipstudy.agents.visitation", "shipstudy.agents.planner")
"""The modules that fit the simulator-dynamics rewards and choose between them."""


def imported_modules(name: str) -> set[str]:
    """The package modules whose names the source of module ``name`` imports (read with ``ast``; an imported
    name that is not a module, ``from shipstudy.states import N_STATES``, counts as its module)."""
    spec = importlib.util.find_spec(name)
    package = name if spec.submodule_search_locations else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(Path(spec.origin).read_bytes())):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = importlib.util.resolve_name("." * node.level + (node.module or ""), package)
            found.update([base] + [f"{base}.{a.name}" for a in node.names])
    return {n for n in found if n.split(".")[0] == "shipstudy" and is_module(n)}


def is_module(name: str) -> bool:
    try:
        return importlib.util.find_spec(name) is not None
    except ModuleNotFoundError:  # a name inside a module, not a submodule
        return False


def reachable(module: str) -> set[str]:
    """The package modules ``module`` imports, transitively, not following ``shipstudy.school`` (the
    package that generates the data: upstream of every fit, its students steer by the intent)."""
    seen, todo = set(), [module]
    while todo:
        name = todo.pop()
        if name in seen or name == "shipstudy.school":
            continue
        seen.add(name)
        todo += imported_modules(name)
    return seen


def test_the_import_reader_sees_what_a_module_imports():
    assert imported_modules("shipstudy.agents.planner") == {
        "shipstudy", "shipstudy.features_compiled", "shipstudy.states", "shipstudy.agents.policies",
        "shipstudy.irl.feature_reward",
        "shipstudy.manoeuvres", "shipstudy.manoeuvres.library", "shipstudy.manoeuvres.rollout",
        "shipstudy.manoeuvres.decisions", "shipstudy.sim", "shipstudy.sim.routes", "shipstudy.sim.world"}
    assert students.__name__ in reachable("shipstudy.school.generator") - {"shipstudy.school"}


@pytest.mark.parametrize("module", FIT_AND_SELECTION)
def test_the_fit_and_selection_modules_read_neither_the_intent_nor_the_students(module):
    found = reachable(module)
    assert module in found
    assert groundtruth.__name__ not in found and students.__name__ not in found


@pytest.fixture
def small(tmp_path_factory):
    """The quick profile with two cheap candidates (the choice's logic is under test, not the fits)."""
    return dataclasses.replace(config.profile("quick"), mlirl_iterations=2, mlirl_updates=20, visitation_situations=2)


def test_the_choice_is_the_same_when_the_intent_is_swapped_or_unreadable(monkeypatch, small):
    rows = {"linear, local, H=60 s": manoeuvre_reward.TrajectorySettings(),
            selection.MLIRL: mlirl.MLIRLSettings()}
    monkeypatch.setattr(selection, "candidates", lambda: rows)
    school.ensure_dataset(small)  # the school (whose students steer by the intent) first
    demonstrations.load_or_build(small, mirror=True, delta=5)

    def forbidden(*args, **kwargs):
        raise AssertionError("the selection read the intent")

    monkeypatch.setattr(groundtruth, "reward_vector", forbidden)
    monkeypatch.setattr(groundtruth, "reward", forbidden)
    monkeypatch.setattr(groundtruth, "components", forbidden)
    arrays, record = selection.load_or_build(small, progress=False)
    monkeypatch.setattr(groundtruth, "reward_vector", lambda: -np.arange(states.N_STATES, dtype=float))
    monkeypatch.setattr(groundtruth, "reward", lambda *a: np.zeros(np.broadcast(*a).shape))
    again, record2 = selection.load_or_build(small, progress=False)
    assert record2["meta"]["selected"] == record["meta"]["selected"] in rows
    pd.testing.assert_frame_equal(selection.table(arrays), selection.table(again))


def test_select_takes_the_highest_mean_criterion_over_seeds():
    table = pd.DataFrame({"candidate": ["a", "a", "b", "b"], "seed": [0, 1, 0, 1],
                          selection.CRITERION: [-2.5, -1.1, -1.6, -1.7]})
    assert selection.select(table) == "b"  # a's best seed is higher, its mean (-1.8) is not: b's is -1.65
