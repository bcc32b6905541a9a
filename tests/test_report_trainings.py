"""Several trainings of an agent in the tables and readings: one row per agent, the spread over its trainings beside."""

import math

import pytest
from records import fake_result

from shipstudy.agents.replicates import base_name, replicate_name, split_name
from shipstudy.evaluation import claims, report, results_markdown


def result(agent: str, reached: int, n: int = 20, family: str = "head-on", vessels: int = 1, ratio: float = 1.0,
           compliant: bool = True):
    """``agent`` reaching the first ``reached`` of ``n`` variants of ``family`` (the others collide)."""
    return fake_result(agent, [ratio if i < reached else math.nan for i in range(n)], [compliant] * n, family, vessels)


def test_replicate_names_round_trip():
    assert replicate_name("irl-dqn", 0) == "irl-dqn" and replicate_name("irl-dqn", 2) == "irl-dqn.r2"
    assert split_name("irl-dqn.r2") == ("irl-dqn", 2) and split_name("irl-dqn-mdp") == ("irl-dqn-mdp", 0)
    assert split_name("a.r0") == ("a.r0", 0) and base_name("penttinen-cpa.r11") == "penttinen-cpa"
    with pytest.raises(ValueError, match="0 or more"):
        replicate_name("irl-dqn", -1)


def test_the_tables_keep_one_row_per_agent_and_show_the_spread_of_its_trainings():
    results = [result("a", 20), result("b", 10), result("a.r1", 16), result("a.r2", 12), result("c.r1", 5)]
    assert report.agent_names(results) == ["a", "b", "c.r1"]  # c's first training is absent: shown by its name
    assert report.trainings(results, "a") == ["a", "a.r1", "a.r2"]
    d = report.spread(results, "a")
    assert d["n"] == 3 and d["rates"] == [1.0, 0.8, 0.6] and d["mean"] == pytest.approx(0.8)
    assert (d["lo"], d["hi"]) == (0.6, 1.0) and report.format_spread(d) == "80 % [60-100]"
    assert report.format_spread(report.spread(results, "b")) == "-"  # trained once
    pooled = report.pooled_table(results)
    row = pooled.loc[("thesis", "a")]
    assert row["success"].startswith("100 % (") and row["trainings"] == "3"   # the first training's episodes
    assert row["success over trainings"] == "80 % [60-100]" and row["collided over trainings"] == "20 % [0-40]"
    assert pooled.loc[("thesis", "b"), "success over trainings"] == "-"
    assert list(pooled.columns[:5]) == ["episodes", "success", "trainings", "success over trainings",
                                        "collided over trainings"]
    assert list(report.table(results).index.get_level_values("agent")) == ["a", "b", "c.r1"]
    by_family = report.pivot_spread(results + [result("a", 0, family="open-water", vessels=0),
                                               result("a.r1", 20, family="open-water", vessels=0)])
    assert list(by_family.index) == ["a"]
    assert by_family.loc["a", "head-on"] == "80 % [60-100]" and by_family.loc["a", "open-water"] == "50 % [0-100]"


def test_the_claims_are_read_on_every_training(tmp_path):
    runs = [result(name, k, family="rotterdam", vessels=10) for name, k in (("ai", 20), ("ai.r1", 20), ("ai.r2", 10))]
    control, multi, _ = claims.reading(runs, agent="ai").split("\n\n")
    assert "**supported**" in control  # read on the first training's 20 of 20
    assert ("Over its 3 trainings (seeds) its success there was 83 % [50-100] (mean [range]); read on each "
            "training in turn, the verdict is supported in 2, not supported in 1 of them.") in control
    same = [result(name, 20, family="rotterdam", vessels=10) for name in ("ai", "ai.r1")]
    assert "the verdict is the same in each (supported)." in claims.reading(same, agent="ai").split("\n\n")[1]
    other = runs + [result("b", 0, family="rotterdam", vessels=10), result("b.r1", 4, family="rotterdam", vessels=10)]
    assert "For comparison: b 0 % (0-16) [0-20 over 2 trainings]." in claims.reading(other, agent="ai").split("\n\n")[1]
    body = results_markdown.write_results(other, agents="ai", path=tmp_path / "results.md").read_text()
    assert "## Success by agent and family over the trainings" in body and "| ai | 83 % [50-100] |" in body


def test_agents_differ_only_where_their_ranges_over_trainings_do_not_overlap():
    # the first trainings are far apart (2 of 12 against 12 of 12), the second ones the other way round
    reckless = [result("reckless", 2, 12, compliant=False), result("reckless.r1", 12, 12, compliant=False)]
    safe = [result("safe", 12, 12, ratio=1.1), result("safe.r1", 2, 12, ratio=1.1)]
    text = claims.reading(reckless + safe, agent="reckless", rival="safe")
    assert "measurably lower" not in text
    alone = claims.reading(reckless[:1] + safe[:1], agent="reckless", rival="safe")
    assert "measurably lower" in alone and "**not supported**" in alone  # one training each: the intervals decide
    # shorter on the paired variants in every training, but one of the rival's trainings is as short
    fast = [result("fast", 12, 12, ratio=1.0, compliant=False), result("fast.r1", 12, 12, ratio=1.05, compliant=False)]
    strict = [result("strict", 12, 12, ratio=1.2), result("strict.r1", 12, 12, ratio=1.02)]
    text = claims.reading(fast + strict, agent="fast", rival="strict").split("\n\n")[2]
    assert "ranges 1.000-1.050 over fast's 2 trainings and 1.020-1.200 over strict's 2" in text
    assert text.endswith("**no difference in efficiency is shown** over the trainings.")
    strict[1] = result("strict.r1", 12, 12, ratio=1.3)
    text = claims.reading(fast + strict, agent="fast", rival="strict").split("\n\n")[2]
    assert "**supported** on path length" in text
