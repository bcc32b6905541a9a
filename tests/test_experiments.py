"""experiments/channel_share.py: the channel share chosen again from episode outcomes (README row 30)."""

import importlib.util
import json
import os

import numpy as np
import pandas as pd
import pytest

from shipstudy import artifacts, config
from shipstudy.agents import agent_rewards, registry, task, training_situations
from shipstudy.errors import InputError
from shipstudy.irl.feature_reward import FeatureReward
from shipstudy.manoeuvres import basis
from shipstudy.school import groundtruth


@pytest.fixture(scope="module")
def experiment():
    spec = importlib.util.spec_from_file_location("channel_share", config.ROOT / "experiments" / "channel_share.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def rows_of(successes: dict) -> pd.DataFrame:
    """Rows like the experiment's from ``{(share, replicate, set): success}``."""
    return pd.DataFrame([{"share": s, "replicate": r, "set": name, "episodes": 10, "success": v}
                         for (s, r, name), v in successes.items()])


def test_the_choice_reads_the_channel_legs_only_and_breaks_ties_on_the_spread(experiment):
    legs = list(experiment.LEGS)
    successes = {}
    for share, (a, b), open_water in ((0.3, (0.6, 0.8), 1.0), (0.5, (0.8, 0.8), 0.0), (0.7, (0.7, 0.9), 0.5)):
        for r, channel in enumerate((a, b)):
            successes.update({(share, r, legs[0]): channel, (share, r, legs[1]): channel,
                              (share, r, "1 ship"): open_water})
    rows = rows_of(successes)
    # 0.5 and 0.7 both 0.8 on average, 0.5 with no spread between its trainings; 0.3 best in open water
    assert experiment.choose(rows) == 0.5
    rows.loc[(rows["share"] == 0.3) & (rows["set"].isin(legs)), "success"] = 0.95
    assert experiment.choose(rows) == 0.3
    table = experiment.summary(rows)
    assert table["chosen"].tolist() == [True, False, False]
    assert table.loc[0.7, legs[0]] == "0.800 [0.700-0.900]"


def test_a_share_is_a_variant_that_keeps_the_base_profiles_reward_and_data(experiment, monkeypatch, tmp_path):
    monkeypatch.setattr(config, "PROCESSED", tmp_path)
    base = config.profile("full")
    v = experiment.variant(base, 0.5, steps=900_000)
    assert (v.name, v.channel_share, v.dqn_steps) == ("full-nav-share50-s900000", 0.5, 900_000)
    assert v.reward_selection == "full"
    for prof in (base, v):
        config.processed_path("x.npz", prof).parent.mkdir()
    assert config.variant_paths(config.processed_path("x.npz", v)) == [config.processed_path("x.npz", base)]
    assert experiment.variant(base, 0.7).name == "full-nav-share70"


@pytest.mark.parametrize("shares, steps, message", [((0.3, 1.2), None, "between 0 and 1"),
                                                    ((0.305,), None, "whole per cent"),
                                                    ((0.3, 0.30), None, "given twice"),
                                                    ((0.3,), 0, "must be positive")])
def test_arguments_it_cannot_run_are_refused_before_any_training(experiment, shares, steps, message):
    with pytest.raises(InputError, match=message):
        experiment.check_arguments(shares, steps)


def test_the_held_out_channel_legs_come_from_the_held_out_runs_alone(experiment):
    prof = config.profile("quick")
    held, train = experiment.held_out_source(prof), task.channel_source(prof)
    assert held["runs"] and train["runs"]
    assert not set(held["runs"]) & set(train["runs"])
    sets = experiment.held_out_sets(prof, held)
    rng = np.random.default_rng(0)
    for name, (low, high) in experiment.LEGS.items():
        sampler, _ = sets[name]
        assert sampler.distance_range == (low, high)
        for _ in range(5):
            scenario = sampler(rng)
            assert scenario.source in held["runs"]
            route = np.vstack([scenario.agent.position, scenario.route])  # the centreline route to the destination
            assert np.hypot(*(scenario.agent.destination - scenario.agent.position)) <= high
            assert np.hypot(*np.diff(route, axis=0).T).sum() >= 0.8 * low


def test_the_school_setting_is_given_back(experiment, monkeypatch):
    monkeypatch.setenv("SHIPSTUDY_RAW", "/somewhere/else")
    with experiment.base_school(config.profile("quick")):
        assert os.environ["SHIPSTUDY_RAW"] == "/somewhere/else"  # raw_dir follows the variable while it is set
    assert os.environ["SHIPSTUDY_RAW"] == "/somewhere/else"
    monkeypatch.delenv("SHIPSTUDY_RAW")
    with experiment.base_school(config.profile("quick")):
        assert os.environ["SHIPSTUDY_RAW"] == str(config.raw_dir(config.profile("quick")))
    assert "SHIPSTUDY_RAW" not in os.environ


def test_every_training_at_every_share_is_sailed_and_recorded(experiment, monkeypatch, tmp_path):
    reward = FeatureReward(theta=np.random.default_rng(2).normal(size=basis.N_TERMS))
    monkeypatch.delenv("SHIPSTUDY_RAW", raising=False)
    monkeypatch.setattr(config, "PROCESSED", tmp_path / "processed")
    monkeypatch.setattr(task, "channel_source", lambda prof: None)  # open water only: the share is moot
    monkeypatch.setattr(experiment, "held_out_source", lambda prof: {"runs": ["a held-out run"]})
    sets = {"1 ship": (training_situations.encounter_sampler(1, 1), 1),
            "2 ships": (training_situations.encounter_sampler(2, 2), 2),
            **{name: (training_situations.encounter_sampler(1, 1), 1) for name in experiment.LEGS}}
    monkeypatch.setattr(experiment, "held_out_sets", lambda prof, source: sets)
    monkeypatch.setattr(agent_rewards, "feature_reward", lambda prof: (reward, {"params": {"stand-in": "feature"}}))

    def forbidden(*args, **kwargs):
        raise AssertionError("the experiment read the intent")
    for name in ("reward_vector", "reward", "components"):
        monkeypatch.setattr(groundtruth, name, forbidden)
    prof = config.Profile(name="test", dqn_steps=1600, dqn_eval_episodes=2, dqn_validation_episodes=2,
                          dqn_validations=2, dqn_replicates=2)
    rows = experiment.run(prof, shares=(0.3, 0.7), episodes=4, progress=False)
    assert len(rows) == 2 * 2 * 4 and set(rows["set"]) == {"1 ship", "2 ships", *experiment.LEGS}
    rates = ["success", "collided", "left channel", "timed out"]
    assert rows[rates].apply(lambda c: c.between(0, 1)).all().all()
    # without channel situations both shares train the same networks: the second share's are the first's
    first, second = (rows[rows["share"] == s].reset_index(drop=True) for s in (0.3, 0.7))
    assert first.drop(columns="share").equals(second.drop(columns="share"))
    weights = {(s, r): artifacts.load(registry.artifact_path("irl-dqn", experiment.variant(prof, s), r))[0]
               for s in (0.3, 0.7) for r in (0, 1)}
    same = lambda a, b: a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)  # noqa: E731
    assert same(weights[0.3, 0], weights[0.7, 0]) and same(weights[0.3, 1], weights[0.7, 1])
    assert not same(weights[0.3, 0], weights[0.3, 1])  # two trainings of one share: two seeds
    # at the base profile's own share, the base profile's trainings are copied, never trained again
    registry.build_all(["irl-dqn"], prof, progress=False, replicates=True)

    def trained(*args, **kwargs):
        raise AssertionError("a training the base profile has was trained again")
    monkeypatch.setattr(task, "train_ship_dqns", trained)
    monkeypatch.setattr(task, "train_ship_dqn", trained)
    again = experiment.run(prof, shares=(prof.channel_share,), episodes=4, progress=False)
    assert again.drop(columns="share").equals(first.drop(columns="share"))
    path = experiment.write(rows, prof, {"episodes": 4}, tmp_path / "record.json")
    record = json.loads(path.read_text())
    assert record["profile"]["name"] == "test" and len(record["rows"]) == len(rows)
    assert record["chosen"] == 0.3  # equal rates: the first share
    assert record["package"] and record["arguments"] == {"episodes": 4}
