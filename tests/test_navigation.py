"""The navigation-mode comparison (shipstudy.evaluation.navigation) on small inputs, without training.

Its profiles against the fields they must and must not change, its channel-run table against
rates and Wilson intervals worked by hand, and :func:`navigation.compare`'s bookkeeping (what is
built under which profile, how the results are renamed) with the stages it calls replaced by
recorders.
"""

from dataclasses import fields

import pandas as pd
import pytest

from shipstudy import config
from shipstudy.agents import registry
from shipstudy.evaluation import navigation, runner, stats
from shipstudy.irl import sweep


def test_label_and_modes():
    assert navigation.label("irl-dqn", "routes") == "irl-dqn · routes"
    assert navigation.MODES == ("thesis", "routes", "channel") and navigation.MODES[0] == "thesis"


def test_profiles_change_the_navigation_name_and_reward_selection_only():
    base = config.Profile(name="tiny", n_transition_samples=20_000)
    assert base.navigation == "channel"
    modes = navigation.profiles(base)
    assert list(modes) == ["thesis", "routes", "channel"] and modes["channel"] is base
    for mode in ("thesis", "routes"):
        prof = modes[mode]
        assert (prof.name, prof.navigation, prof.reward_selection) == (f"tiny-nav-{mode}", mode, "tiny")
        same = [f.name for f in fields(config.Profile) if f.name not in ("name", "navigation", "reward_selection")]
        assert [getattr(prof, f) for f in same] == [getattr(base, f) for f in same]
    other = navigation.profiles(modes["thesis"])  # from a variant: its base's selection is kept
    assert other["thesis"] is modes["thesis"] and other["channel"].reward_selection == "tiny"


def rotterdam_result(agent: str, success, collided, left, grounded, truncated, family="rotterdam") -> dict:
    return {"agent": agent, "family": family, "episodes": [{"truncated": t} for t in truncated],
            "aggregates": {"success": stats.rate(success), "collided": stats.rate(collided),
                           "left_channel": stats.rate(left), "grounded": stats.rate(grounded)}}


def test_completion_table_by_hand():
    # Wilson 95 % intervals of k of 4, by hand (z = 1.96): 0: 0-49 %, 1: 5-70 %, 3: 30-95 %, 4: 51-100 %.
    results = [rotterdam_result("a · thesis", [1, 1, 1, 0], [0, 0, 0, 1], [0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]),
               rotterdam_result("a · channel", [1, 1, 1, 1], [0] * 4, [0] * 4, [0] * 4, [1, 0, 0, 0]),
               rotterdam_result("a · routes", [0] * 4, [1] * 4, [1] * 4, [1] * 4, [1] * 4, family="head-on")]
    table = navigation.completion(results)
    assert table.index.name == "agent · navigation" and list(table.index) == ["a · thesis", "a · channel"]
    expected = pd.DataFrame({"episodes": [4, 4],
                             "completed": ["75 % (30-95)", "100 % (51-100)"],
                             "collided": ["25 % (5-70)", "0 % (0-49)"],
                             "left channel": ["0 % (0-49)", "0 % (0-49)"],
                             "grounded": ["0 % (0-49)", "0 % (0-49)"],
                             "timed out": ["0 % (0-49)", "25 % (5-70)"]},
                            index=pd.Index(["a · thesis", "a · channel"], name="agent · navigation"))
    pd.testing.assert_frame_equal(table, expected)
    assert navigation.completion(results, family="head-on").loc["a · routes", "completed"] == "0 % (0-49)"


@pytest.fixture
def recorded(monkeypatch):
    """The stages :func:`navigation.compare` calls, replaced by recorders: ``calls`` lists them."""
    calls = []
    monkeypatch.delenv("SHIPSTUDY_SCHEDULER", raising=False)
    monkeypatch.setattr(sweep, "selected_settings", lambda prof, **kw: calls.append(("select", prof.name)))
    monkeypatch.setattr(registry, "load_or_build", lambda prof, name, **kw: calls.append(("build", prof.name, name)))

    def evaluate_all(agents, family_names, episodes, seed, prof, progress, workers):
        calls.append(("evaluate", prof.name, tuple(agents), family_names, episodes, seed))
        return [{"agent": a, "family": f, "navigation": "stale"} for a in agents for f in family_names]

    monkeypatch.setattr(runner, "evaluate_all", evaluate_all)
    return calls


def test_compare_builds_each_mode_and_renames_its_results(recorded):
    base = config.Profile(name="tiny")
    out = navigation.compare(base, family_names=["open-water", "rotterdam"], episodes=3, seed=7, progress=False)
    assert recorded[0] == ("select", "tiny")  # the selection once, under the base profile, before any build
    names = {"thesis": "tiny-nav-thesis", "routes": "tiny-nav-routes", "channel": "tiny"}
    assert sorted(c for c in recorded if c[0] == "build") == sorted(("build", n, "irl-dqn") for n in names.values())
    assert [c for c in recorded if c[0] == "evaluate"] == [
        ("evaluate", names[m], ("irl-dqn", "expert"), ["open-water", "rotterdam"], 3, 7) for m in navigation.MODES]
    assert [(r["agent"], r["family"], r["navigation"], r["profile"]) for r in out] == [
        (f"{a} · {m}", f, m, names[m]) for m in navigation.MODES for a in ("irl-dqn", "expert")
        for f in ("open-water", "rotterdam")]


def test_compare_of_the_expert_alone_selects_and_trains_nothing(recorded):
    out = navigation.compare(config.Profile(name="tiny"), agents=("expert",), family_names=["head-on"],
                             progress=False)
    assert [c[0] for c in recorded] == ["evaluate"] * 3
    assert [r["agent"] for r in out] == ["expert · thesis", "expert · routes", "expert · channel"]
