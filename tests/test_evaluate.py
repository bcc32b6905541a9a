"""Scenario evaluation: metrics against hand-built tracks, intervals against slow references,
scenario families, and the ``evaluate`` command (thesis §5.3, §5.4)."""

from __future__ import annotations

import json
import math
import re
from statistics import NormalDist

import numpy as np
import pytest
import yaml
from records import fake_result

from shipstudy import __main__ as cli, config, features, geo
from shipstudy.errors import InputError
from shipstudy.evaluation import claims, colregs, families, metrics, plots, report, results_markdown, runner, stats
from shipstudy.sim import episode, scenario as sim_scenario, world
from shipstudy.sim.scenario import ScenarioError

QUICK = config.profile("quick")


class Autopilot:
    """A test controller: rudder towards the destination, damped by the yaw rate (continuous)."""

    name, discrete = "test-autopilot", False

    def reset(self, env):
        self.resets = getattr(self, "resets", 0) + 1

    def act(self, observation, env=None):
        yaw_rate = float(env.unwrapped.world.own_yaw_rate[0])
        return float(np.clip(0.6 * observation[1] - 12.0 * yaw_rate, -20.0, 20.0))


class KeepRudder:
    """A test agent that never moves the rudder (discrete action 1)."""

    name, discrete = "keep-rudder", True

    def reset(self, env):
        pass

    def act(self, observation, env=None):
        return 1


HAND_SCENARIO = """\
name: hand-written
frame: local
agent: {position: [0, 0], heading: 45, speed: 9.26, destination: [0, 2500], rudder: 0}
vessels:
  - {position: [3000, -3000], heading: 180, speed: 6.0}
max_steps: 800
"""


# --- metrics on hand-built tracks -----------------------------------------------------------------

def straight(start, heading_deg, speed, n=301):
    h = np.radians(heading_deg)
    return np.asarray(start, float) + np.outer(np.arange(n) * speed, [np.sin(h), np.cos(h)])


def test_closest_approach_and_min_dcpa_of_a_known_pass():
    # North at 10 m/s from (0, 0); south at 10 m/s along x = 300 from (300, 2000): abeam at
    # t = 100 s, 300 m apart; on straight courses the predicted CPA is 300 m all along.
    own = straight([0, 0], 0.0, 10.0)
    other = straight([300, 2000], 180.0, 10.0)
    far = straight([-9000, 0], 0.0, 1.0)
    track = episode.track_from_positions(own, np.stack([other, far], axis=1))
    assert metrics.min_distance(track) == pytest.approx(300.0)
    assert metrics.min_dcpa(track) == pytest.approx(300.0)
    track.valid[:] = [False, True]                         # padding slots are ignored
    assert metrics.min_distance(track) == pytest.approx(np.hypot(9000, 0), rel=1e-6)
    empty = episode.track_from_positions(own)
    assert math.isnan(metrics.min_distance(empty)) and math.isnan(metrics.min_dcpa(empty))


def test_path_ratio_of_an_l_shaped_track():
    east = np.stack([np.linspace(0, 3000, 31), np.zeros(31)], axis=1)
    north = np.stack([np.full(40, 3000.0), np.linspace(100, 4000, 40)], axis=1)
    path = np.concatenate([east, north])
    assert metrics.path_length(path) == pytest.approx(7000.0)
    assert metrics.path_ratio(path) == pytest.approx(7.0 / 5.0)   # a 3-4-5 triangle
    assert metrics.path_ratio(straight([0, 0], 33.0, 9.0)) == pytest.approx(1.0)


def test_rudder_activity_counts_moves():
    rudder = np.array([0, 0, 6, 6, 6, 15, 15, 6, 6, 0], float)  # 4 moves in 9 s
    assert metrics.rudder_changes(rudder) == 4
    assert metrics.rudder_changes_per_minute(rudder, dt=1.0) == pytest.approx(4 / (9 / 60))
    creep = np.array([0.0, 0.4, 0.8, 1.2, 1.6, 2.0, 2.4])       # moves once 1 deg is reached
    assert metrics.rudder_changes(creep) == 2
    assert metrics.rudder_changes_per_minute(np.zeros(1)) == 0.0


# --- intervals -----------------------------------------------------------------------------------

def wilson_by_bisection(k, n, level=0.95):
    """Slow reference: the p where the score test |k/n - p| = z sqrt(p (1 - p) / n) is on the edge."""
    z = NormalDist().inv_cdf(0.5 + level / 2)
    phat = k / n
    inside = lambda p: abs(phat - p) <= z * math.sqrt(p * (1 - p) / n)  # noqa: E731

    def edge(lo, hi, lo_inside):
        for _ in range(100):
            mid = (lo + hi) / 2
            if inside(mid) == lo_inside:
                lo = mid
            else:
                hi = mid
        return (lo + hi) / 2

    lower = 0.0 if k == 0 else edge(0.0, phat, False)
    upper = 1.0 if k == n else edge(phat, 1.0, True)
    return lower, upper


@pytest.mark.parametrize("k, n", [(8, 10), (0, 6), (6, 6), (1, 50), (37, 50)])
def test_wilson_interval_matches_the_score_test(k, n):
    lo, hi = stats.wilson_interval(k, n)
    ref_lo, ref_hi = wilson_by_bisection(k, n)
    assert lo == pytest.approx(ref_lo, abs=1e-9) and hi == pytest.approx(ref_hi, abs=1e-9)


def test_bootstrap_interval_is_seeded_and_near_the_normal_one():
    x = np.random.default_rng(3).normal(10.0, 2.0, 400)
    a = stats.bootstrap_interval(x, seed=1)
    assert a == stats.bootstrap_interval(x, seed=1)
    half = 1.96 * x.std(ddof=1) / np.sqrt(x.size)
    assert a[0] == pytest.approx(x.mean() - half, abs=0.2 * half)
    assert a[1] == pytest.approx(x.mean() + half, abs=0.2 * half)
    assert all(math.isnan(v) for v in stats.bootstrap_interval([1.0], seed=0))


# --- scenario families ---------------------------------------------------------------------------

DRAWN = [n for n in families.names() if not families.load(n).cases]
"""The shipped families whose variants are drawn (families of fixed cases: test_real_encounters.py)."""


@pytest.mark.parametrize("name", DRAWN)
def test_family_loads_and_its_variants_are_deterministic(name):
    fam = families.load(name)
    first, again = fam.sample(4, seed=7), families.load(name).sample(4, seed=7)
    other_seed = fam.variant(0, seed=8)
    for a, b in zip(first, again):
        assert np.array_equal(a.agent.position, b.agent.position) and a.agent.heading == b.agent.heading
        assert all(np.array_equal(u.position, v.position) for u, v in zip(a.vessels, b.vessels))
    assert np.array_equal(fam.variant(3, seed=7).agent.position, first[3].agent.position)
    moved = [other_seed.agent.heading != first[0].agent.heading] + [
        not np.array_equal(u.position, v.position) for u, v in zip(other_seed.vessels, first[0].vessels)]
    assert any(moved), "another seed should give another variant"


@pytest.mark.parametrize("name", DRAWN)
def test_family_variants_hold_the_encounters_they_promise(name):
    fam = families.load(name)
    assert fam.expect is not None and len(fam.expect) == len(fam.base.vessels)
    for s in fam.sample(25, seed=0):
        kinds = [colregs.classify(s.agent.position, s.agent.heading, v.position, v.heading, v.speed)
                 for v in s.vessels]
        assert kinds == fam.expect
        if fam.require_dcpa is not None:
            assert families.initial_dcpa(s) < fam.require_dcpa
        assert np.hypot(*(s.agent.destination - s.agent.position)) > 2000.0


def test_rotterdam_run_lies_in_the_eurogeul():
    fam = families.load("rotterdam")
    assert fam.base.channel is not None and set(fam.stages) == {
        "overtaking a group", "crossing a flow", "passing stationary ships"}
    flow = set(fam.stages["crossing a flow"])
    for s in fam.sample(10, seed=0):
        inside = [s.agent.position, s.agent.destination] + [
            v.position for k, v in enumerate(s.vessels) if k not in flow]
        assert geo.points_in_polygon(np.array(inside), s.channel).all()
        assert np.hypot(*(s.agent.destination - s.agent.position)) > 35_000.0


def test_open_water_starts_up_to_120_deg_off_the_destination():
    fam = families.load("open-water")
    angles = [float(features.destination_angle(s.agent.position, s.agent.heading, s.agent.destination))
              for s in fam.sample(200, seed=0)]
    assert -120.0 <= min(angles) < -100.0 and 100.0 < max(angles) <= 120.0
    nominal = fam.nominal()
    assert features.destination_angle(nominal.agent.position, nominal.agent.heading,
                                      nominal.agent.destination) == pytest.approx(-90.0)


def family_dict(variants, **extra):
    return {"family": "test", "base": yaml.safe_load(HAND_SCENARIO), "variants": variants, **extra}


def test_variant_operations_do_what_they_say():
    base = families.parse(family_dict([])).base
    v = base.vessels[0]                                    # at (3000, -3000) heading south at 6 m/s
    moved = families.parse(family_dict([{"ships": [0], "advance": [100, 100]},
                                        {"ships": [0], "lateral": [50, 50]}])).variant(0)
    assert moved.vessels[0].position == pytest.approx(v.position + [-50.0, -100.0])
    pivot = v.position + geo.heading_vector(v.heading, v.speed) * 200.0
    turned = families.parse(family_dict([{"ships": [0], "turn": [30, 30], "pivot_s": 200}])).variant(0)
    w = turned.vessels[0]
    assert w.heading == pytest.approx(210.0)
    assert w.position + geo.heading_vector(w.heading, w.speed) * 200.0 == pytest.approx(pivot)
    rotated = families.parse(family_dict([{"rotate": [90, 90]}])).variant(0)
    assert rotated.agent.destination == pytest.approx([2500.0, 0.0], abs=1e-9)
    assert rotated.vessels[0].heading == pytest.approx(270.0)


@pytest.mark.parametrize("variants, extra, message", [
    ([{"ships": [0], "spin": [0, 1]}], {}, "exactly one of"),
    ([{"ships": [3], "turn": [0, 1]}], {}, "ships must list"),
    ([{"ships": [0], "turn": [2, 1]}], {}, "low <= high"),
    ([{"ships": [0], "advance": [0, 1], "pivot_s": 10}], {}, "pivot_s"),
    ([], {"expect": ["head-on", "overtaking"]}, "'expect'"),
    ([], {"colour": "red"}, "unknown key 'colour'"),
    ([{"ships": [0], "turn": [-1, 1]}], {"require": {"dcpa_below": 1.0}}, "no variant"),
])
def test_malformed_family_is_refused_with_the_reason(variants, extra, message):
    with pytest.raises(ScenarioError, match=message):
        families.parse(family_dict(variants, **extra), "test.yaml").variant(0)


def test_rotate_is_refused_with_a_channel():
    obj = family_dict([{"rotate": [0, 360]}])
    obj["base"]["channel"] = [[-5000, -5000], [5000, -5000], [5000, 5000], [-5000, 5000]]
    with pytest.raises(ScenarioError, match="channel"):
        families.parse(obj, "test.yaml")


def test_a_plain_scenario_file_is_a_family_of_one(tmp_path):
    path = tmp_path / "hand.yaml"
    path.write_text(HAND_SCENARIO)
    fam = families.load(path)
    assert fam.name == "hand-written" and fam.variants == []
    assert np.array_equal(fam.variant(5, 1).agent.destination, [0.0, 2500.0])
    assert sim_scenario.load(path).max_steps == 800        # the base format reads it unchanged


# --- evaluate --------------------------------------------------------------------------------------

def test_evaluate_a_hand_written_scenario_file(tmp_path):
    path = tmp_path / "hand.yaml"
    path.write_text(HAND_SCENARIO)
    agent = Autopilot()
    result = runner.evaluate(agent, path, episodes=2, seed=0, prof=QUICK, progress=False)
    assert agent.resets == 2 and result["family"] == "hand-written"
    rec = result["episodes"][0]
    assert rec["reached"] and not rec["collided"] and not rec["left_channel"]
    # 45 deg off at the start, so a little longer than straight; 2.25 km at 9.26 m/s takes >= 243 s.
    assert 1.0 < rec["path_ratio"] < 1.15
    assert 243.0 <= rec["time_to_destination_s"] < 400.0
    assert rec["min_distance_m"] > 2000.0 and rec["encounters"] == []
    agg = result["aggregates"]
    assert agg["reached"]["k"] == 2 and agg["reached"]["lo"] == pytest.approx(
        stats.wilson_interval(2, 2)[0])
    again = runner.evaluate(Autopilot(), path, episodes=2, seed=0, prof=QUICK, progress=False)
    assert json.dumps(report.json_safe(again)) == json.dumps(report.json_safe(result))


def test_evaluate_measures_a_collision_and_the_encounter():
    fam = families.load("head-on")
    result = runner.evaluate(KeepRudder(), fam, episodes=1, seed=0, prof=QUICK, progress=False)
    rec = result["episodes"][0]
    (enc,) = rec["encounters"]
    assert rec["collided"] and rec["min_distance_m"] < 150.0 and not rec["reached"]
    assert math.isnan(rec["path_ratio"]) and rec["rudder_changes_per_min"] == 0.0
    assert enc["type"] == "head-on" and enc["compliant"] is False
    assert result["aggregates"]["colregs"]["head-on"]["compliant"]["k"] == 0


def test_tables_and_reading_follow_the_numbers(tmp_path):
    path = tmp_path / "hand.yaml"
    path.write_text(HAND_SCENARIO)
    results = [runner.evaluate(a, f, episodes=2, seed=0, prof=QUICK, progress=False)
               for a in (Autopilot(), KeepRudder()) for f in (path, "head-on", "open-water")]
    pooled = report.pooled_table(results)
    assert list(pooled.index) == [("thesis", "test-autopilot"), ("thesis", "keep-rudder"),
                                  ("other", "test-autopilot"), ("other", "keep-rudder")]
    assert pooled.loc[("thesis", "keep-rudder"), "collided"].startswith("50 %")  # 2 of 4 episodes
    assert pooled.loc[("other", "keep-rudder"), "episodes"] == "2"
    text = claims.reading(results, agent="keep-rudder", rival="test-autopilot")
    control, multi, efficiency = claim_paragraphs(text)
    # keep-rudder, on the thesis's situations only (the hand-written file is not one): no success
    # in 4 episodes, and the whole score interval of 0/4 lies below the bar
    assert control.startswith("**1. Full AI control.** On the thesis's situations (open-water, "
                              "head-on), keep-rudder")
    assert "in 0 of 4 (0 % (0-49))" in control
    assert verdict(control) == expected_verdict(0, 4) == "not supported"
    # no thesis situation holds two other ships: the multi-ship claim cannot be read
    assert "Rotterdam run" in multi and verdict(multi) == "not tested"
    # the rival complies no more than keep-rudder (0 of 2 head-on encounters each)
    assert "the earlier COLREGs agent test-autopilot complied in 0 % (0-66)" in efficiency
    assert verdict(efficiency) == "not tested"
    # the autopilot reached the open-water destination twice: 2 of 4, interval across the bar
    control = claim_paragraphs(claims.reading(results, agent="test-autopilot"))[0]
    assert "in 2 of 4 (50 % (15-85))" in control
    assert verdict(control) == expected_verdict(2, 4) == "not settled by 4 episodes"
    out = results_markdown.write_results(results, QUICK, tmp_path / "results.md", agents="keep-rudder",
                               rival="test-autopilot")
    body = out.read_text()
    assert "| agent | family |" in body and "head-on" in body and text in body
    assert "claims, on its situations: keep-rudder" in body
    assert "claims, on its situations: test-autopilot" not in body


def claim_paragraphs(text: str) -> list[str]:
    """The reading's three paragraphs, checked to be claims 1, 2 and 3 in order."""
    parts = text.split("\n\n")
    assert [p[:4] for p in parts] == ["**1.", "**2.", "**3."]
    return parts


def verdict(paragraph: str) -> str:
    """The last bold phrase of a claim's paragraph: its verdict."""
    return re.findall(r"\*\*([^*]+)\*\*", paragraph)[-1]


def expected_verdict(k: int, n: int) -> str:
    """The stated rule on success, from the slow score-test interval: lower bound at the bar or above
    supports a claim, upper bound below it does not, anything else is not settled."""
    lo, hi = wilson_by_bisection(k, n)
    if lo >= claims.CLAIM_BAR:
        return "supported"
    return "not supported" if hi < claims.CLAIM_BAR else f"not settled by {n} episodes"


def test_multi_ship_claim_reads_the_thesis_situations_with_two_ships_or_more():
    sure = fake_result("sure", [1.0] * 20, [True] * 20, family="rotterdam", vessels=10)
    lost = fake_result("lost", [math.nan] * 20, [False] * 20, family="rotterdam", vessels=10)
    alone = fake_result("sure", [math.nan] * 5, [False] * 5, family="open-water", vessels=0)
    multi = claim_paragraphs(claims.reading([sure, lost, alone], agent="sure"))[1]
    assert ("On the thesis's multi-vessel situation (rotterdam; 20 episodes), sure succeeded in "
            "20 of 20") in multi  # open water left out
    assert verdict(multi) == expected_verdict(20, 20) == "supported"
    assert "For comparison: lost 0 % (0-16)." in multi
    multi = claim_paragraphs(claims.reading([sure, lost, alone], agent="lost"))[1]
    assert verdict(multi) == expected_verdict(0, 20) == "not supported"
    few = fake_result("few", [1.0] * 12, [True] * 12, family="rotterdam", vessels=2)
    assert verdict(claim_paragraphs(claims.reading([few], agent="few"))[1]) == expected_verdict(12, 12) == \
        "not settled by 12 episodes"


def test_efficiency_claim_pairs_the_same_variants():
    nan = math.nan
    fast = fake_result("fast", [1.0, 1.1, 1.2, nan], [False, False, True, True])
    strict = fake_result("strict", [1.2, 1.3, nan, 1.0], [True, True, True, True])
    diff = stats.paired_difference([fast, strict], "fast", "strict")
    assert diff["n"] == 2 and diff["mean"] == pytest.approx(-0.2)   # variants 0 and 1 only
    assert diff["lo"] == pytest.approx(-0.2) and diff["hi"] == pytest.approx(-0.2)
    text = claims.reading([fast, strict], agent="fast", rival="strict")
    assert "the earlier COLREGs agent strict complied in 100 %" in text
    assert "**supported** on path" in text
    slow = fake_result("slow", [1.3, 1.4, 1.5, 1.6], [False] * 4)
    assert "**not supported**" in claims.reading([slow, strict], agent="slow", rival="strict")
    # the rival named is no stricter than the agent read
    assert verdict(claims.reading([strict, slow], agent="strict", rival="slow")) == "not tested"
    # the rival is the one named, not the most compliant other agent (default: penttinen)
    assert verdict(claims.reading([slow, strict], agent="slow")) == "not tested"
    assert "earlier COLREGs agent, penttinen," in claims.reading([slow, strict], agent="slow")
    reckless = fake_result("reckless", [1.0, 1.0] + [nan] * 10, [False] * 12)
    safe = fake_result("safe", [1.1] * 12, [True] * 12)
    text = claims.reading([reckless, safe], agent="reckless", rival="safe")  # 2 of 12 reached
    assert "measurably lower" in text and "**not supported**" in text


# --- the thesis's situations first -----------------------------------------------------------

def figure_panel(thesis_field: str) -> tuple[str, str]:
    """``("5.5", "b")`` from ``"§5.3, fig. 5.5 (b): overtaking"``; ``("5.6", "")`` without a panel."""
    m = re.search(r"fig\. (5\.[56])(?: \(([a-f])\))?", thesis_field)
    assert m, f"no thesis figure cited in {thesis_field!r}"
    return m.group(1), m.group(2) or ""


def test_thesis_and_added_families_agree_with_the_scenario_files():
    shipped = {n: families.load(n).thesis for n in families.names()}
    added = [n for n, field in shipped.items() if field.startswith(families.ADDED_MARK)]
    assert added == list(families.ADDED_FAMILIES)
    assert set(shipped) == set(families.THESIS_FAMILIES) | set(families.ADDED_FAMILIES)
    # each thesis family cites its figure, and the constant lists them in the figures' order
    panels = [figure_panel(shipped[n]) for n in families.THESIS_FAMILIES]
    assert panels == sorted(panels) and panels[-1] == ("5.6", "")
    assert [p for p in panels if p[0] == "5.5"] == [("5.5", "a"), ("5.5", "b"), ("5.5", "b"),
                                                    ("5.5", "c"), ("5.5", "d")]
    assert families.names() == [*families.THESIS_FAMILIES, *families.ADDED_FAMILIES]


# (family, other ships, episodes) in a scrambled order; "hand-written" is no shipped family
SPLIT = [("multi-ship", 3, 5), ("rotterdam", 10, 1), ("hand-written", 1, 6), ("crossing-port", 1, 2),
         ("head-on", 1, 4), ("open-water", 0, 3)]


def split_results():
    """Two agents on :data:`SPLIT`; agent "b" reaches every third variant, agent "a" all."""
    out = []
    for agent, every in (("b", 3), ("a", 1)):
        for family, vessels, n in SPLIT:
            ratios = [1.0 if i % every == 0 else math.nan for i in range(n)]
            out.append(fake_result(agent, ratios, [True] * n, family, vessels))
    return out


def test_tables_put_the_thesis_families_first():
    results = split_results()
    order = ["open-water", "head-on", "rotterdam", "crossing-port", "multi-ship", "hand-written"]
    assert families.split(r["family"] for r in results) == {
        "thesis": order[:3], "added": order[3:5], "other": order[5:]}
    per_family = report.table(results)
    assert list(per_family.index) == [(a, f) for a in ("b", "a") for f in order]
    assert list(report.pivot(results).columns) == order
    groups = [("thesis", "b"), ("thesis", "a"), ("added", "b"), ("added", "a"), ("other", "b"),
              ("other", "a")]
    assert list(report.colregs_table(results).index) == groups
    assert list(report.pooled_table(results).index) == groups


def test_pooled_split_counts_the_right_episodes(tmp_path):
    results = split_results()
    pooled = report.pooled_table(results)
    # thesis: open water 3 + head-on 4 + rotterdam 1; additions: crossing from port 2 + multi-ship 5
    assert pooled.loc[("thesis", "a"), "episodes"] == "8" and pooled.loc[("added", "a"), "episodes"] == "7"
    assert pooled.loc[("other", "a"), "episodes"] == "6"
    # agent b reaches variants 0, 3, ...: thesis 1 + 2 + 1 = 4 of 8, additions 1 + 2 = 3 of 7
    for group, k, n in (("thesis", 4, 8), ("added", 3, 7), ("other", 2, 6)):
        lo, hi = wilson_by_bisection(k, n)
        assert pooled.loc[(group, "b"), "success"] == \
            f"{100 * k / n:.0f} % ({100 * lo:.0f}-{100 * hi:.0f})"
    body = results_markdown.write_results(results, QUICK, tmp_path / "results.md", agents=()).read_text()
    headings = [line for line in body.splitlines() if line.startswith("## ")]
    assert headings[:3] == [
        "## The thesis's situations pooled, by agent (open-water, head-on, rotterdam)",
        "## The study's additions pooled, by agent (crossing-port, multi-ship)",
        "## Other scenario files pooled, by agent (hand-written)"]
    assert headings[-1] == "## What the numbers say about the thesis's claims, on its situations: b"


def flipping_results():
    """``ai`` does well on the thesis's situations and badly on the additions; ``penttinen`` keeps
    the rules on the thesis's and breaks them on the additions. Pooled over all eight families,
    every verdict below would flip."""
    nan, n = math.nan, 20
    out = []
    for family, vessels in (("head-on", 1), ("rotterdam", 10), ("crossing-port", 1), ("multi-ship", 3)):
        thesis = family in families.THESIS_FAMILIES
        out.append(fake_result("ai", [1.0 if thesis else nan] * n, [not thesis] * n, family, vessels))
        out.append(fake_result("penttinen", [1.2 if thesis else 1.0] * n, [thesis] * n, family,
                               vessels))
    return out


def test_reading_uses_only_the_thesis_situations():
    results = flipping_results()
    control, multi, efficiency = claim_paragraphs(claims.reading(results, agent="ai"))
    assert "On the thesis's situations (head-on, rotterdam), ai" in control
    assert "in 40 of 40" in control and verdict(control) == expected_verdict(40, 40) == "supported"
    assert ("Beside the verdict, on the study's additions (crossing-port, multi-ship; 40 episodes), "
            "ai succeeded in 0 of 40") in control
    assert "multi-vessel situation (rotterdam; 20 episodes)" in multi
    assert verdict(multi) == expected_verdict(20, 20) == "supported"
    assert "additions (multi-ship; 20 episodes)" in multi        # reported beside, not read
    # on the thesis's situations penttinen complies in 40 of 40, ai in 0 of 40
    assert "situations with traffic (head-on, rotterdam)" in efficiency
    assert "-0.200" in efficiency and verdict(efficiency) == "supported"
    # the same episodes, the additions renamed as thesis situations: now every verdict flips
    renamed = {"crossing-port": "crossing-starboard", "multi-ship": "overtaking"}
    as_thesis = [{**r, "family": renamed.get(r["family"], r["family"])} for r in results]
    control, multi, efficiency = claim_paragraphs(claims.reading(as_thesis, agent="ai"))
    assert verdict(control) == expected_verdict(40, 80) and verdict(multi) == expected_verdict(20, 40)
    assert verdict(efficiency) == "not tested"


def test_readings_for_two_agents(tmp_path):
    results = flipping_results()
    texts = claims.readings(results, agents=("ai", "irl-dqn-thesis", "penttinen"))
    assert list(texts) == ["ai", "penttinen"]                   # absent agents are left out
    assert texts["ai"] == claims.reading(results, "ai")
    assert texts["penttinen"] == claims.reading(results, "penttinen")
    assert texts["ai"] != texts["penttinen"]
    assert verdict(claim_paragraphs(texts["penttinen"])[2]) == "not tested"   # the rival read against itself
    body = results_markdown.write_results(results, QUICK, tmp_path / "r.md", agents=("penttinen", "ai")).read_text()
    assert body.index(texts["penttinen"]) < body.index(texts["ai"])
    with pytest.raises(InputError, match="no results for agent 'irl-dqn'"):
        claims.reading(results, "irl-dqn")


def test_json_safe_writes_no_nan():
    safe = report.json_safe({"a": float("nan"), "b": [np.inf, 1.0], "c": np.float64(2),
                               "d": np.bool_(True)})
    assert safe == {"a": None, "b": [None, 1.0], "c": 2.0, "d": True}
    json.dumps(safe, allow_nan=False)


def test_stage_moments_bracket_the_closest_approach():
    own = straight([0, 0], 0.0, 10.0)                      # north at 10 m/s for 300 s
    buoys = np.tile([[[100.0, 1000.0], [-100.0, 2500.0], [0.0, 9000.0]]], (len(own), 1, 1))
    track = episode.track_from_positions(own, buoys)
    moments = plots.stage_moments(track, {"first": [0], "second": [1], "far": [2]}, lead_s=60)
    assert moments == {"first": (40, 160), "second": (190, 300), "far": None}


def test_evaluate_all_keeps_agent_and_family_order(tmp_path):
    path = tmp_path / "hand.yaml"
    path.write_text(HAND_SCENARIO)
    results = runner.evaluate_all([KeepRudder(), Autopilot()], [path, "overtaking"], episodes=1,
                                    seed=0, prof=QUICK, progress=False)
    assert [(r["agent"], r["family"]) for r in results] == [
        ("keep-rudder", "hand-written"), ("keep-rudder", "overtaking"),
        ("test-autopilot", "hand-written"), ("test-autopilot", "overtaking")]
    assert [r["vessels"] for r in results] == [1, 1, 1, 1]


def test_worker_processes_give_the_same_results(tmp_path):
    path = tmp_path / "hand.yaml"
    path.write_text(HAND_SCENARIO)
    args = (["expert"], [path, "crossing-port"], 2, 5, QUICK)     # expert: no artifact to train
    serial = runner.evaluate_all(*args, progress=False, workers=1, reuse=False)
    parallel = runner.evaluate_all(*args, progress=False, workers=2, reuse=False)
    assert json.dumps(report.json_safe(parallel)) == json.dumps(report.json_safe(serial))
    assert [r["family"] for r in parallel] == ["hand-written", "crossing-port"]


# --- the command line -------------------------------------------------------------------------------

def one_line_error(capsys, argv) -> str:
    assert cli.main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and "\n" not in err
    return err


def test_malformed_scenario_file_exits_2_with_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(HAND_SCENARIO.replace("speed: 6.0", "speed: fast"))
    err = one_line_error(capsys, ["evaluate", "--agent", "irl-dqn", "--scenario", str(bad)])
    assert "bad.yaml" in err and "speed" in err
    bad.write_text("agent: [unclosed\n  - x: : :\n")
    assert "not valid YAML" in one_line_error(capsys, ["evaluate", "--agent", "x", "--scenario", str(bad)])
    assert "no such scenario" in one_line_error(
        capsys, ["evaluate", "--agent", "x", "--scenario", str(tmp_path / "missing.yaml")])


def test_unknown_agent_exits_2_with_one_line(tmp_path, capsys):
    path = tmp_path / "hand.yaml"
    path.write_text(HAND_SCENARIO)
    err = one_line_error(capsys, ["evaluate", "--agent", "no-such-agent", "--scenario", str(path)])
    assert "no-such-agent" in err


def test_evaluate_command_prints_the_table_and_writes_json(tmp_path, capsys, monkeypatch):
    path = tmp_path / "hand.yaml"
    path.write_text(HAND_SCENARIO)
    monkeypatch.setattr(runner, "load_agent", lambda name, prof=None: Autopilot())
    out = tmp_path / "eval.json"
    assert cli.main(["evaluate", "--agent", "whatever", "--scenario", str(path), "--episodes", "2",
                     "--seed", "3", "--json", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "hand-written" in printed and "path ratio" in printed
    data = json.loads(out.read_text())
    (res,) = data["results"]
    assert res["seed"] == 3 and len(res["episodes"]) == 2 and res["aggregates"]["reached"]["k"] == 2
    assert res["episodes"][0]["min_dcpa_m"] is not None
    assert "NaN" not in out.read_text() and "Infinity" not in out.read_text()


# --- a family sailed as one batch in the compiled world --------------------------------------------------------

def untrained_agents() -> list:
    """One agent of every kind that acts batched, with seeded untrained networks (their manoeuvres vary, so the
    episodes end in every way), and a tabular one steering at the destination (it arrives)."""
    import torch

    from shipstudy import states
    from shipstudy.agents import dqn, penttinen, policies

    torch.manual_seed(0)
    q = dqn.QNetwork(4, 3, (32, 32), world.OBSERVATION_LOW, world.OBSERVATION_HIGH)
    windows = states.decode_many(np.arange(states.N_STATES))
    steer = np.where(windows[:, 1] > windows[:, 0] + 5, states.STARBOARD,
                     np.where(windows[:, 1] < windows[:, 0] - 5, states.PORT, states.KEEP))
    bc = dqn.QNetwork(4, 3, (8,), world.OBSERVATION_LOW, world.OBSERVATION_HIGH)
    out = [policies.QAgent(q, 5, "q"), policies.TabularAgent(steer, "steer", 3),
           policies.BCAgent(bc, decision_interval=2)]
    for rules in (penttinen.THESIS, penttinen.CPA):
        net = dqn.QNetwork(rules.observation_size, len(penttinen.RUDDER_ACTIONS), (16,))
        out.append(policies.PenttinenAgent(net, rules, f"penttinen-{rules.trigger}"))
    return out


@pytest.mark.parametrize("family, n, kinds", [("rotterdam", 6, None),
                                              ("crossing-starboard", 3, ("steer", "penttinen-distance"))])
def test_a_family_sailed_as_one_batch_gives_the_records_of_one_by_one(family, n, kinds):
    from shipstudy.evaluation import batched

    scenarios = [families.load(family).variant(i, 3) for i in range(n)]
    endings = set()
    for agent in untrained_agents():
        if kinds is not None and agent.name not in kinds:
            continue
        assert batched.can_sail(agent, scenarios)
        one_by_one = runner.evaluate(agent, family, n, 3, QUICK, progress=False, batched=False)
        together = runner.evaluate(agent, family, n, 3, QUICK, progress=False, batched=True)
        assert json.dumps(report.json_safe(together)) == json.dumps(report.json_safe(one_by_one)), agent.name
        endings |= {tuple(r[k] for k in ("reached", "collided", "left_channel", "truncated"))
                    for r in together["episodes"]}
    assert len(endings) >= 2  # the episodes do not all end alike


def test_the_expert_and_replayed_ships_sail_one_episode_at_a_time():
    from shipstudy.agents import policies
    from shipstudy.evaluation import batched

    assert not batched.can_sail(policies.ExpertAgent(), [families.load("head-on").variant(0, 0)])
    solent = families.load("solent-ais").variant(0, 0)
    assert not batched.can_sail(untrained_agents()[0], [solent])
    assert not batched.can_sail(KeepRudder(), [families.load("head-on").variant(0, 0)])  # no batched policy
