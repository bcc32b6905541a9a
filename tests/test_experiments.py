"""experiments/channel_share.py: the channel share chosen again from episode outcomes (README row 30)."""

import importlib.util
import json

import numpy as np
import pandas as pd
import pytest

from shipstudy import artifacts, config
from shipstudy.agents import agent_rewards, registry, task
from shipstudy.irl.feature_reward import FeatureReward
from shipstudy.manoeuvres import basis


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
    assert experiment.choose(rows) == 0.5  # 0.8 on average like 0.7, with no spread between its trainings
    rows.loc[(rows["share"] == 0.3) & (rows["set"].isin(legs)), "success"] = 0.95
    assert experiment.choose(rows) == 0.3  # the open-water encounters never decide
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


def test_the_held_out_channel_legs_come_from_the_held_out_runs_alone(experiment):
    prof = config.profile("quick")
    held, train = experiment.held_out_source(prof), task.channel_source(prof)
    assert held["runs"] and train["runs"]
    assert not set(held["runs"]) & set(train["runs"])
    sets = experiment.held_out_sets(prof, held)
    rng = np.random.default_rng(0)
    for name, (low, high) in experiment.LEGS.items():
        sampler, _ = sets[name]
        for _ in range(5):
            scenario = sampler(rng)
            assert scenario.source in held["runs"]
            assert np.hypot(*(scenario.agent.destination - scenario.agent.position)) <= high


def test_every_training_at_every_share_is_sailed_and_recorded(experiment, monkeypatch, tmp_path):
    reward = FeatureReward(theta=np.random.default_rng(2).normal(size=basis.N_TERMS))
    monkeypatch.setattr(config, "PROCESSED", tmp_path / "processed")
    monkeypatch.setattr(task, "channel_source", lambda prof: None)  # open water only: the share is moot
    monkeypatch.setattr(agent_rewards, "feature_reward", lambda prof: (reward, {"params": {"stand-in": "feature"}}))
    prof = config.Profile(name="test", dqn_steps=1600, dqn_eval_episodes=2, dqn_validation_episodes=2,
                          dqn_validations=2, dqn_replicates=2)
    rows = experiment.run(prof, shares=(0.3, 0.7), episodes=4, progress=False)
    assert len(rows) == 2 * 2 * len(experiment.ENCOUNTER_SHIPS)
    assert set(rows["set"]) == {"1 ship", "2 ships", "3 ships"}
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
    path = experiment.write(pd.concat([rows.assign(set="channel 2-5 km")]), prof, {"episodes": 4},
                            tmp_path / "record.json")
    record = json.loads(path.read_text())
    assert record["profile"]["name"] == "test" and len(record["rows"]) == len(rows)
    assert record["chosen"] in (0.3, 0.7) and record["package"]
