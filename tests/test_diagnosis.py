"""Tests of shipstudy.irl.diagnosis and shipstudy.irl.reference (issue 28), small and seeded.

The package's plain Algorithm 1 is checked, one epoch at a time, against the NumPy one written for
the tests (``tests/wulfmeier.py``); every fit of the factor table runs on a tiny world; the tables
and their reading are checked against numbers put in by hand.
"""

from __future__ import annotations

import numpy as np
import pytest
import torch
import wulfmeier

from shipstudy import config
from shipstudy.irl import diagnosis as dg, objectworld as ow, reference

GAMMA = 0.9


def test_reference_epoch_is_the_numpy_algorithm():
    world = ow.make_reviewer_world(grid_size=6, n_objects=6, seed=3)
    demos = ow.expert_demos(world, GAMMA, 12, 9, seed=0)
    rng = np.random.default_rng(0)
    r = rng.normal(size=world.n_states)
    policy, _ = wulfmeier.soft_policy(world.P, r, GAMMA, np.zeros(world.n_states), tol=1e-12)
    start = np.bincount(demos[:, 0, 0], minlength=world.n_states) / len(demos)
    mu_demo = np.bincount(demos[..., 0].ravel(), minlength=world.n_states) / len(demos)
    d, mu = start.copy(), np.zeros(world.n_states)
    for _ in range(demos.shape[1]):
        mu += d
        d = np.einsum("s,sa,sax->x", d, policy, world.P)
    flat = torch.from_numpy(world.P.reshape(-1, world.n_states))
    gap, _ = reference._visitation_gap(flat, torch.from_numpy(r), GAMMA, torch.zeros(world.n_states).double(),
                                       torch.from_numpy(start), torch.from_numpy(mu_demo), demos.shape[1])
    np.testing.assert_allclose(gap.numpy(), mu_demo - mu, atol=1e-5)  # value iteration stops at 1e-6


def test_reference_is_seeded_and_learns_a_better_reward_than_none():
    world = ow.make_reviewer_world(grid_size=8, n_objects=8, seed=1)
    demos = ow.expert_demos(world, GAMMA, 24, 12, seed=0)
    a, b = (reference.wulfmeier_reference(world.features, world.P, demos, epochs=30) for _ in range(2))
    np.testing.assert_array_equal(a, b)
    assert ow.evd(world, a, GAMMA) < ow.evd(world, np.zeros(world.n_states), GAMMA)


@pytest.mark.parametrize("label", [r for r, (method, _) in dg.ROWS.items() if method != "truth"])
def test_every_row_of_the_factor_table_fits(label):
    world = ow.make_reviewer_world(grid_size=5, n_objects=5, seed=0)
    demos = ow.expert_demos(world, GAMMA, 8, 20, seed=0)
    reward = dg.fit_row(label, world.features, world.P, demos, epochs=2)
    assert reward.shape == (world.n_states,) and np.isfinite(reward).all()


def test_linear_share_by_hand():
    features = np.arange(12.0).reshape(6, 2) ** [1, 2]
    assert dg.linear_share(3.0 * features[:, 0] - features[:, 1] + 2.0, features) == pytest.approx(1.0)
    assert dg.linear_share(np.array([1.0, -1, 1, -1, 1, -1]), features) < 0.5


def _fake_results(fit_row_evd: float) -> tuple[dict, dict]:
    """Arrays and a record as load_or_build returns them, for 3 instances: row i's EVD on instance k
    is (i + 0.1 k) times (generator + 1); the study's fit row is ``fit_row_evd`` everywhere."""
    rows, generators = list(dg.ROWS), list(dg.GENERATORS)
    evd = (np.arange(len(rows))[:, None, None] + 0.1 * np.arange(3)) * np.array([1.0, 2.0])[None, :, None]
    evd[rows.index(dg.FIT)] = fit_row_evd
    share, spread = np.full(evd.shape, 0.5), np.full(evd.shape, 2.0)
    share[rows.index(dg.TRUTH)] = 0.25
    return ({"evd": evd, "linear_share": share, "reward_sd": spread},
            {"meta": {"rows": rows, "generators": generators}})


def test_tables_and_their_reading_are_the_numbers():
    arrays, record = _fake_results(fit_row_evd=0.25)
    factors = dg.factor_table(arrays, record)
    name, k = dg.GENERATORS["reviewer"], list(dg.ROWS).index(dg.REFERENCE)
    assert factors.loc[dg.REFERENCE, (name, "EVD mean")] == pytest.approx(k + 0.1)
    assert factors.loc[dg.REFERENCE, (name, "EVD sd")] == pytest.approx(0.1)
    assert factors.loc[dg.REFERENCE, (dg.GENERATORS["levine"], "EVD mean")] == pytest.approx(2 * (k + 0.1))
    comparison = dg.comparison_table(arrays, record)
    assert comparison.loc["plain reference (Algorithm 1)", (name, "worst")] == pytest.approx(k + 0.2)
    text = dg.readings_markdown(factors, 3)
    assert (f"mean EVD of 0.250 (sd 0.000), at least as good as the plain implementation of Algorithm 1 "
            f"({k + 0.1:.3f}, sd 0.100)") in text
    assert "before issue 28 it reached 0.100." in text
    assert "The lowest of these is features standardised." in text
    assert "is 2.00 before and 2.00 with the features standardised; its linear share" in text
    assert "0.50 and 0.50, the true reward's 0.25." in text
    with pytest.raises(ValueError, match="not a fit"):
        dg.fit_row(dg.TRUTH, np.zeros((4, 1)), np.ones((4, 1, 4)) / 4, np.zeros((1, 2, 2), int))
    worse = dg.readings_markdown(dg.factor_table(*_fake_results(fit_row_evd=99.0)), 3)
    assert "behind the plain implementation" in worse
    assert "The lowest of these is objective: visitation gap." in worse
    arrays, record = _fake_results(fit_row_evd=0.25)
    arrays["evd"][list(dg.ROWS).index("before, activation: ReLU")] = 0.2501  # equal to three decimals
    tied = dg.readings_markdown(dg.factor_table(arrays, record), 3)
    assert "The lowest of these are, equal to three decimals, activation: ReLU and features standardised." in tied


def test_sizes_are_the_issues_in_the_full_profile_and_a_check_in_the_quick_one():
    assert dg.sizes(config.profile("full")) == (10, 200)
    assert dg.sizes(config.profile("quick")) == (dg.CHECK_INSTANCES, config.profile("quick").irl_epochs)


def test_the_comparison_alone_is_an_artifact_of_its_rows_and_reads_its_numbers(tmp_path, monkeypatch):
    monkeypatch.setattr(config, "PROCESSED", tmp_path)
    prof = config.profile("quick")
    arrays, record = dg.load_or_build(prof, n_instances=2, epochs=2, rows=dg.COMPARED)
    assert record["meta"]["rows"] == list(dg.COMPARED) and arrays["evd"].shape == (4, 2, 2)
    table = dg.comparison_table(arrays, record)
    text = dg.comparison_readings(table, 2)
    assert f"{table.iloc[0, 0]:.3f}" in text and text.count("* **") == 2
    with pytest.raises(ValueError, match="not in diagnosis.ROWS"):
        dg.load_or_build(prof, n_instances=1, epochs=2, rows=["no such row"])
