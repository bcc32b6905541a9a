"""Transition estimation (thesis §4.2.4): the compiled kernel against the foundation and by hand,
the estimator against its per-sample reference, reproducibility, the never-sampled rule, the audit."""

import math
from dataclasses import replace

import numpy as np
import pytest

from shipstudy import config, features, states
from shipstudy.errors import InputError
from shipstudy.mdp import coverage, sampling, transitions
from shipstudy.sim import dynamics, world as W

# Chi-square critical values at p = 0.001 (standard tables), by degrees of freedom.
CHI2_999 = {4: 18.467, 6: 22.458}


def _foundation(sits: sampling.Situations, step_seconds: int = 1):
    """Features and states before/after ``step_seconds`` steps, by the NumPy foundation on a batched
    World; also the World after them."""
    world = sits.to_world()
    obs0 = W.observe(world)
    after, rudder = world, sits.next_rudder()
    for _ in range(step_seconds):
        after = W.step(after, rudder)
    obs1 = W.observe(after)
    return obs0, obs1, states.encode_observation(obs0), states.encode_observation(obs1), after


# --- the kernel against the foundation ---------------------------------------------------------


@pytest.mark.parametrize("design, step_seconds", [("plain", 1), ("stratified", 1), ("plain", 5),
                                                  ("stratified", 5)])
def test_kernel_matches_foundation_on_random_situations(design, step_seconds):
    sits = sampling.draw_situations(np.random.default_rng(11), 3000, design)
    rng = np.random.default_rng(12)
    sits.yaw_rate = rng.uniform(-1.5, 1.5, len(sits))  # also yaw rates off the sampling rule
    # A third of the situations with a ship 0-40 m from the destination: at 6 m/s many arrive
    # within a 5 s interval (and stay there), some do not.
    near = np.arange(0, len(sits), 3)
    bearing_deg = rng.uniform(0.0, 360.0, near.size)
    gap = rng.uniform(0.0, 40.0, near.size)
    sits.others_pos[near, 0] = sits.destination[near] + gap[:, None] * np.stack(
        [np.sin(np.radians(bearing_deg)), np.cos(np.radians(bearing_deg))], axis=1)
    s0, s1, feats = transitions.transition_states(sits, with_features=True, step_seconds=step_seconds)
    obs0, obs1, r0, r1, after = _foundation(sits, step_seconds)
    if step_seconds > 1:
        arrived = (after.others_speed[near, 0] == 0.0) & (gap > 6.0)  # arrived in a later step
        assert arrived.sum() > 100
    np.testing.assert_array_equal(s0, r0)
    np.testing.assert_array_equal(s1, r1)
    # The same arithmetic (shipstudy.features_compiled): the max-D_CPA angle exactly, the rest to rounding.
    np.testing.assert_array_equal(feats[..., 3], np.stack([obs0, obs1], axis=1)[..., 3])
    np.testing.assert_allclose(feats[:, 0], obs0, rtol=0, atol=1e-9)
    np.testing.assert_allclose(feats[:, 1], obs1, rtol=0, atol=1e-9)
    assert len(set(r0.tolist())) > 300  # the situations cover many states


@pytest.mark.parametrize("step_seconds, short", [(1, [0.0, 3.0, 7.0]), (5, [0.0, 25.0, 31.0])])
def test_kernel_matches_foundation_on_edge_situations(step_seconds, short):
    # Ships on the destination, just short of it (arrives within the last 6 m step: stops on it)
    # and a little further (does not); headings at the wrap at north (crossing it within the
    # interval); a rudder at the port limit moved further to port (stays at -27).
    dest = np.array([3000.0, 1000.0])
    others = np.array([dest - [0.0, short[0]], dest - [short[1], 0.0], dest - [0.0, short[2]]])
    sits = sampling.make_situations([0.0, 359.9999, 180.0, 0.0], [0.0, -1.35, 1.35, 0.0], [3, 0, 6, 0],
                             [1, 0, 2, 1], np.tile(dest, (4, 1)), np.tile(others, (4, 1, 1)))
    s0, s1, feats = transitions.transition_states(sits, with_features=True, step_seconds=step_seconds)
    obs0, obs1, r0, r1, after = _foundation(sits, step_seconds)
    np.testing.assert_array_equal(after.others_speed[0], [0.0, 0.0, 6.0])  # arrived, arrived, not
    np.testing.assert_array_equal(after.others_pos[0, :2], [dest, dest])
    np.testing.assert_array_equal(s0, r0)
    np.testing.assert_array_equal(s1, r1)
    np.testing.assert_allclose(feats[:, 0], obs0, rtol=0, atol=1e-9)
    np.testing.assert_allclose(feats[:, 1], obs1, rtol=0, atol=1e-9)
    assert (feats[1, 1, 0], feats[1, 0, 0]) == (-27.0, -27.0)


# --- hand-worked situations ----------------------------------------------------------------------


def test_clear_water_turn_to_starboard_by_hand():
    # Own heading east (90 deg) with 15 deg rudder and its steady yaw rate K * 15 = 0.75 deg/s,
    # destination 4 km dead ahead; the ships 4.8-4.9 km astern, steering for the destination at
    # 6 m/s: the own ship pulls away, so TCPA < 0 for every trace heading and each D_CPA is the
    # present distance, above the 4200 m cap: a flat trace, max-D_CPA angle 0.
    others = [[-4900.0, 0.0], [-4800.0, 50.0], [-4800.0, -50.0]]
    sits = sampling.make_situations(90.0, 0.75, 5, states.STARBOARD, [4000.0, 0.0], others)
    s0, s1, feats = transitions.transition_states(sits, with_features=True)
    assert s0[0] == states.encode(15.0, 0.0, 4200.0, 0.0)
    np.testing.assert_allclose(feats[0, 0], [15.0, 0.0, 4200.0, 0.0], atol=1e-9)
    # Starboard: rudder 27 deg held 1 s. Closed-form Nomoto: psi = 90 + K d t + (r0 - K d) T (1 - e^-t/T).
    K, Tn = dynamics.NOMOTO_K, dynamics.NOMOTO_T
    h1 = 90.0 + K * 27 + (0.75 - K * 27) * Tn * (1 - math.exp(-1 / Tn))
    assert h1 == pytest.approx(90.76, abs=0.001)
    mean = math.radians((90.0 + h1) / 2)
    x1, y1 = 9.26 * math.sin(mean), 9.26 * math.cos(mean)
    dest_angle = math.degrees(math.atan2(4000.0 - x1, -y1)) - h1  # about -0.76 deg: centre window
    np.testing.assert_allclose(feats[0, 1], [27.0, dest_angle, 4200.0, 0.0], atol=1e-9)
    assert s1[0] == states.encode(27.0, 0.0, 4200.0, 0.0)


def test_clear_water_turn_over_a_ten_second_interval_by_hand():
    # The situation above, the rudder put to 27 deg and held 10 s. Closed-form Nomoto from
    # psi0 = 90 deg, r0 = 0.75 deg/s: psi(t) = 90 + K d t + (r0 - K d) T (1 - e^(-t/T)), the
    # steady 1.35 deg/s less the decaying shortfall of the start; psi(10) = 98.40 deg (the yaw
    # rate carried from second to second: restarting each second from r0 would give 97.6).
    # Position: each second 9.26 m along the mean of that second's start and end headings (the
    # advance of dynamics). The ships astern stay out of reach on every trace heading (they fall
    # behind at 6 m/s, TCPA < 0): D_CPA capped at 4200 m, a flat trace, max-D_CPA angle 0.
    others = [[-4900.0, 0.0], [-4800.0, 50.0], [-4800.0, -50.0]]
    sits = sampling.make_situations(90.0, 0.75, 5, states.STARBOARD, [4000.0, 0.0], others)
    K, Tn, rudder = dynamics.NOMOTO_K, dynamics.NOMOTO_T, 27.0

    def psi(t):
        return 90.0 + K * rudder * t + (0.75 - K * rudder) * Tn * (1.0 - math.exp(-t / Tn))

    assert psi(10) == pytest.approx(98.3976, abs=1e-4)
    means = [math.radians((psi(k) + psi(k + 1)) / 2.0) for k in range(10)]
    x = sum(9.26 * math.sin(m) for m in means)
    y = sum(9.26 * math.cos(m) for m in means)
    assert (x, y) == pytest.approx((92.29, -6.55), abs=0.01)
    dest_angle = math.degrees(math.atan2(4000.0 - x, 0.0 - y)) - psi(10)
    assert dest_angle == pytest.approx(-8.49, abs=0.01)  # window -12 deg (edges -22 and -6)

    s0, s1, feats = transitions.transition_states(sits, with_features=True, step_seconds=10)
    assert s0[0] == states.encode(15.0, 0.0, 4200.0, 0.0)
    np.testing.assert_allclose(feats[0, 1], [27.0, dest_angle, 4200.0, 0.0], rtol=0, atol=1e-9)
    assert s1[0] == states.encode(27.0, dest_angle, 4200.0, 0.0) == states.encode(27.0, -12.0, 4200.0, 0.0)
    assert transitions.reference_states(sits, 10)[1][0] == s1[0]
    # At 1 s the same action only moves the rudder window (the state above), bit for bit as before.
    one = transitions.transition_states(sits, with_features=True)
    assert one[1][0] == states.encode(27.0, 0.0, 4200.0, 0.0)
    np.testing.assert_array_equal(one[2], transitions.transition_states(sits, with_features=True, step_seconds=1)[2])


def test_head_on_meeting_turning_to_port_by_hand():
    # Own heading north, rudder amidships, destination 4 km ahead. One ship 4.5 km ahead heading
    # south for the destination at 6 m/s: closing at 15.26 m/s, TCPA = 294.9 s, D_CPA = 0. Turning
    # by theta, the miss distance 4500 * 9.26 |sin theta| / |v_rel| grows with |theta|: the trace
    # is a V with equal maxima at -20 and +20 deg, and the starboard one wins the tie. The other
    # two ships are 4.8-4.9 km astern, pulling away (capped).
    others = [[0.0, 4500.0], [0.0, -4900.0], [50.0, -4800.0]]
    sits = sampling.make_situations(0.0, 0.0, 3, states.PORT, [0.0, 4000.0], others)
    s0, s1, feats = transitions.transition_states(sits, with_features=True)
    np.testing.assert_allclose(feats[0, 0], [0.0, 0.0, 0.0, 20.0], atol=1e-6)
    assert s0[0] == states.encode(0.0, 0.0, 0.0, 20.0)
    # Port: rudder -6 deg for 1 s from zero yaw rate turns the heading through north to
    # h1 = -0.3 + 0.3 * 30 * (1 - e^(-1/30)) = -0.00495 deg (359.995 wrapped); the destination
    # is then 0.00495 deg to starboard (the 9.26 m advance is along the track, to 1e-5 deg).
    h1 = dynamics.nomoto_heading_closed_form(1.0, 0.0, 0.0, -6.0)
    assert h1 == pytest.approx(-0.00495, abs=1e-5)
    # D_CPA after the step: the ship 6 m closer (4494 m north), the own ship 9.26 m along the
    # mean heading h1 / 2, relative velocity (-9.26 sin h1, -6 - 9.26 cos h1); TCPA ~ 294 s is
    # inside [0, 900], so D_CPA = |p x v| / |v|, about 0.24 m: still the 150 m window.
    theta = math.radians(h1)
    px, py = -9.26 * math.sin(theta / 2), 4494.0 - 9.26 * math.cos(theta / 2)
    vx, vy = -9.26 * math.sin(theta), -6.0 - 9.26 * math.cos(theta)
    miss = abs(px * vy - py * vx) / math.hypot(vx, vy)
    assert miss == pytest.approx(4484.74 * math.sin(-theta) * 9.26 / 15.26, rel=0.01)
    np.testing.assert_allclose(feats[0, 1], [-6.0, -h1, miss, 20.0], atol=1e-4)
    assert s1[0] == states.encode(-6.0, 0.0, 0.0, 20.0)


# --- fast estimator against the per-sample reference ---------------------------------------------


@pytest.mark.parametrize("design, step_seconds, n", [("plain", 1, 1500), ("stratified", 1, 1500),
                                                     ("plain", 5, 600)])
def test_fast_and_reference_give_identical_states_on_the_same_samples(design, step_seconds, n):
    sits = sampling.sample_situations(n, seed=5, design=design)
    fast = transitions.transition_states(sits, step_seconds=step_seconds)
    ref = transitions.reference_states(sits, step_seconds)
    np.testing.assert_array_equal(fast[0], ref[0])
    np.testing.assert_array_equal(fast[1], ref[1])


def _chi2_two_sample(a: np.ndarray, b: np.ndarray) -> float:
    table = np.stack([a, b]).astype(float)
    table = table[:, table.sum(axis=0) > 0]
    expected = table.sum(axis=1, keepdims=True) * table.sum(axis=0) / table.sum()
    return float(((table - expected) ** 2 / expected).sum())


def test_reference_estimator_agrees_statistically_with_the_fast_one():
    # The reference draws its situations one at a time from the foundation's random encounter,
    # so its random numbers differ: compare distributions. Each feature's window distribution of
    # s, and the kind of move (which of dest angle / D_CPA / max-D_CPA angle windows changed).
    _, ref = transitions.reference_estimate(2500, seed=3)
    fast = transitions.count_transitions(200_000, seed=4, progress=False)

    def summaries(counts):
        per_state = counts.sum(axis=(1, 2)).reshape(states.SHAPE)
        marg = [per_state.sum(axis=tuple(j for j in range(4) if j != k)) for k in range(4)]
        s, a, s1 = np.nonzero(counts)
        changed = (states.window_indices(s)[:, 1:] != states.window_indices(s1)[:, 1:]) @ [1, 2, 4]
        moves = np.bincount(changed, weights=counts[s, a, s1], minlength=8)
        # the rudder window of s' is the one the action moves to: deterministic
        rudder, rudder_next = states.window_indices(s)[:, 0], states.window_indices(s1)[:, 0]
        assert (rudder_next == states.next_rudder_index(rudder, a)).all()
        return marg, np.array([moves[0], moves[1:].sum()])

    (m_ref, mv_ref), (m_fast, mv_fast) = summaries(ref), summaries(fast)
    assert ref.sum() == 2500
    for k, (mr, mf) in enumerate(zip(m_ref, m_fast)):
        assert _chi2_two_sample(mr, mf) < CHI2_999[len(mr) - 1], states.FEATURE_NAMES[k]
    assert _chi2_two_sample(mv_ref, mv_fast) < 10.83  # 1 dof, p = 0.001


# --- reproducibility -------------------------------------------------------------------------------


@pytest.mark.parametrize("design", [sampling.DESIGNS["plain"],
                                    replace(sampling.DESIGNS["stratified"], pilot_samples=20_000)])
def test_same_seed_same_counts_whatever_chunk_size_and_threads(design):
    n = 3 * sampling.BLOCK_SIZE + 1234
    one = transitions.count_transitions(n, 9, design, chunk_size=sampling.BLOCK_SIZE, n_workers=1, progress=False)
    two = transitions.count_transitions(n, 9, design, chunk_size=4 * sampling.BLOCK_SIZE, n_workers=2, progress=False)
    np.testing.assert_array_equal(one, two)
    assert one.sum() == n
    # A smaller budget counts the first samples of the larger one.
    fewer = transitions.count_transitions(n - 20_000, 9, design, progress=False)
    assert (fewer <= one).all() and fewer.sum() == n - 20_000
    other = transitions.count_transitions(n, 10, design, progress=False)
    assert not np.array_equal(one, other)


# --- the decision interval ---------------------------------------------------------------------------


def test_at_interval_names_and_validates():
    plain = sampling.DESIGNS["plain"]
    assert sampling.at_interval(plain, 1) is plain and plain.step_seconds == 1
    five = sampling.at_interval("plain", 5)
    assert (five.name, five.step_seconds) == ("plain-5s", 5)
    assert five == replace(plain, name="plain-5s", step_seconds=5)
    assert sampling.as_design("plain-5s") == five and sampling.as_design("stratified-10s").keep_rate == 0.25
    assert sampling.at_interval(five, 10).name == "plain-10s" and sampling.at_interval(five, 1) == plain
    assert transitions.artifact_path(config.profile("quick"), five).name == "transitions-plain-5s.npz"
    assert transitions.artifact_params(10, 0, five)["design"]["step_seconds"] == 5
    assert transitions.artifact_params(10, 0, five) != transitions.artifact_params(10, 0, plain)
    for bad in (0, -3, 2.5, True):
        with pytest.raises(InputError, match="step_seconds"):
            sampling.at_interval(plain, bad)
        with pytest.raises(InputError, match="step_seconds"):
            transitions.transition_states(sampling.sample_situations(3, 0), step_seconds=bad)
    with pytest.raises(InputError, match="design"):
        sampling.as_design("clever-5s")


def test_same_situations_at_every_interval():
    # Common random numbers: the interval changes neither the situations nor the thinning, so the
    # samples of every (s, a) pair are the same ones at 1 s and at 5 s; only where they go differs.
    design = replace(sampling.DESIGNS["stratified"], pilot_samples=20_000)
    five = sampling.at_interval(design, 5)
    a, b = sampling.block_situations(4, 2, design), sampling.block_situations(4, 2, five)
    for name in ("heading", "yaw_rate", "rudder_index", "action", "destination", "others_pos", "u"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    np.testing.assert_array_equal(transitions.acceptance_table(design, 4), transitions.acceptance_table(five, 4))
    one, later = (transitions.count_transitions(40_000, 4, d, progress=False) for d in (design, five))
    np.testing.assert_array_equal(one.sum(axis=2), later.sum(axis=2))
    assert not np.array_equal(one, later)
    # The longer interval moves more samples off the rudder-shift target.
    share = transitions.rudder_shift_share
    assert share(later)["share_samples"] < share(one)["share_samples"] - 0.05


def test_rudder_shift_share_of_hand_built_counts():
    counts = np.zeros((states.N_STATES, states.N_ACTIONS, states.N_STATES), np.int32)
    s = states.encode(0.0, 12.0, 750.0, 0.0)
    target = transitions.fallback_next_state()[s, states.STARBOARD]  # rudder 6, the rest held
    other = states.encode(6.0, 32.0, 750.0, 0.0)
    counts[s, states.STARBOARD, target], counts[s, states.STARBOARD, other] = 3, 1  # target most likely
    counts[s, states.KEEP, s], counts[s, states.KEEP, other] = 2, 2  # a tie with the target counts
    counts[s, states.PORT, other] = 5  # the target never reached
    share = transitions.rudder_shift_share(counts)
    assert share["pairs"] == 3 and share["share_pairs"] == pytest.approx(2 / 3)
    assert share["share_samples"] == pytest.approx(5 / 13)  # (3 + 2) on target of 4 + 4 + 5
    assert (transitions.rudder_shift_share(counts, min_samples=5)
            == {"pairs": 1, "share_pairs": 0.0, "share_samples": 0.0})


# --- the matrix and the never-sampled rule ------------------------------------------------------


def test_rows_sum_to_one_and_never_sampled_pairs_follow_the_rudder_shift_rule():
    P, counts = transitions.estimate(20_000, seed=2, progress=False)
    assert P.shape == (states.N_STATES, states.N_ACTIONS, states.N_STATES)
    np.testing.assert_allclose(P.sum(axis=2), 1.0, atol=1e-12)
    unsampled = transitions.unsampled_pairs(counts)
    assert 0 < len(unsampled) < states.N_STATES * states.N_ACTIONS  # 20k samples leave gaps
    for s, a in unsampled[:50]:
        target = np.flatnonzero(P[s, a])
        assert len(target) == 1 and P[s, a, target[0]] == 1.0
        w, w1 = states.window_indices(s), states.window_indices(target[0])
        assert w1[0] == states.next_rudder_index(w[0], a)  # rudder moved by the action
        assert (w1[1:] == w[1:]).all()  # the other features held
    sampled = counts.sum(axis=2) > 0
    np.testing.assert_allclose(P[sampled], (counts / np.maximum(counts.sum(2, keepdims=True), 1))[sampled])


def test_rudder_shift_rule_at_the_limits():
    fb = transitions.fallback_next_state()
    hard_port = states.encode(-27.0, 12.0, 750.0, -6.0)
    assert fb[hard_port, states.PORT] == hard_port  # cannot go further
    assert fb[hard_port, states.STARBOARD] == states.encode(-15.0, 12.0, 750.0, -6.0)
    assert (fb[:, states.KEEP] == np.arange(states.N_STATES)).all()
    counts = np.zeros((states.N_STATES, states.N_ACTIONS, states.N_STATES), np.int32)
    counts[hard_port, states.KEEP, 7] = 3
    counts[hard_port, states.KEEP, 9] = 1
    P = transitions.transition_matrix(counts)
    assert P[hard_port, states.KEEP, 7] == 0.75 and P[hard_port, states.KEEP, 9] == 0.25
    assert P[hard_port, states.STARBOARD, fb[hard_port, states.STARBOARD]] == 1.0


# --- the stratified design ----------------------------------------------------------------------------


def test_stratified_destination_angle_is_uniform_over_windows_and_within_them():
    sits = sampling.draw_situations(np.random.default_rng(1), 70_000, "stratified")
    angle = features.destination_angle(np.zeros(2), sits.heading, sits.destination)
    windows = states.feature_windows(0.0, angle, 0.0, 0.0)[:, 1]
    per_window = np.bincount(windows, minlength=7)
    assert _chi2_two_sample(per_window, np.full(7, 10_000)) < CHI2_999[6]
    inner = angle[windows == 4]  # window 12 deg: (6, 22], uniform inside
    np.testing.assert_allclose(np.histogram(inner, bins=4, range=(6, 22))[0] / inner.size, 0.25, atol=0.03)


def test_thinning_keeps_rare_states_and_the_share_asked_for():
    design = sampling.DESIGNS["stratified"]
    accept = transitions.acceptance_table(design, seed=0)
    assert accept.shape == (states.N_STATES,) and (accept > 0).all() and (accept <= 1).all()
    sits = sampling.sample_situations(50_000, seed=0, design=design)
    s0, s1 = transitions.transition_states(sits, accept=accept)
    kept = s1 >= 0
    assert kept.mean() == pytest.approx(design.keep_rate, abs=0.05)
    np.testing.assert_array_equal(kept, sits.u < accept[s0])  # thinning depends on the state only
    ref = transitions.reference_states(sits.take(np.flatnonzero(kept)[:300]))
    np.testing.assert_array_equal(ref[1], s1[kept][:300])


def test_stratified_design_covers_better_and_estimates_the_same_rows():
    # Both knobs reweight by the state alone, so the rows must agree within sampling noise.
    table, counts = coverage.compare_designs(300_000, seed=1, progress=False)
    plain, strat = table.loc["plain"], table.loc["stratified"]
    assert strat["samples"] == plain["samples"] == 300_000
    assert strat["pairs_below"] < 0.5 * plain["pairs_below"]
    assert strat["states_below"] < plain["states_below"]
    assert strat["kl_to_uniform"] < 0.5 * plain["kl_to_uniform"]
    test = coverage.homogeneity_test(counts["plain"], counts["stratified"], min_samples=30)
    assert test["pairs"] > 100 and test["p_value"] > 1e-3


# --- audit numbers -----------------------------------------------------------------------------------


def test_coverage_of_hand_built_counts():
    counts = np.zeros((states.N_STATES, states.N_ACTIONS, states.N_STATES), np.int32)
    counts[np.arange(states.N_STATES), 1, np.arange(states.N_STATES)] = 40  # uniform, keep only
    cov = coverage.coverage(counts)
    assert cov["kl_to_uniform"] == pytest.approx(0.0, abs=1e-12)
    assert cov["effective_states"] == pytest.approx(states.N_STATES)
    assert cov["states_below"] == 0 and cov["pairs_below"] == cov["pairs_unsampled"] == 2 * states.N_STATES
    counts[:] = 0
    counts[5, 0, 6] = 100
    cov = coverage.coverage(counts)
    assert cov["kl_to_uniform"] == pytest.approx(math.log(states.N_STATES))
    assert cov["effective_states"] == pytest.approx(1.0)
    table = coverage.state_table(counts)
    assert table.loc[5, "samples"] == 100 and not table.loc[5, "reliable"]
    assert table.loc[5, "worst_row_error"] == np.inf  # actions 1 and 2 never sampled
    counts[5, 1:, 6] = 50
    table = coverage.state_table(counts)
    assert table.loc[5, "reliable"] and table.loc[5, "worst_row_error"] == 0.0  # certain rows
    counts[5, 2, 7] = 50  # row (5, 2): two next states, 50 each
    expected = 0.5 * 2 * math.sqrt(2 * 0.25 / (math.pi * 100))
    assert coverage.state_table(counts).loc[5, "worst_row_error"] == pytest.approx(expected)


def test_homogeneity_test_tells_same_from_different_rows():
    rng = np.random.default_rng(0)
    p = rng.dirichlet(np.ones(6), size=200)
    q = np.roll(p, 1, axis=1)

    def sample(prob):
        counts = np.zeros((states.N_STATES, states.N_ACTIONS, states.N_STATES), np.int64)
        for s in range(200):
            counts[s, 0, :6] = rng.multinomial(500, prob[s])
        return counts

    a, b = sample(p), sample(p)
    assert coverage.homogeneity_test(a, b)["p_value"] > 1e-3
    assert coverage.homogeneity_test(a, sample(q))["p_value"] < 1e-9


# --- the stored artifact ----------------------------------------------------------------------------


def test_load_or_build_stores_and_reuses_the_counts(tmp_path, monkeypatch):
    monkeypatch.setattr(config, "INTERIM", tmp_path)
    prof = replace(config.profile("quick"), name="test", n_transition_samples=5000, seed=3)
    arrays, record = transitions.load_or_build(prof, progress=False)
    assert sorted(arrays) == ["count_index", "count_value"]  # the stage returns what it stored
    counts = transitions.counts_of(arrays)
    P = transitions.load_P(prof, progress=False)
    np.testing.assert_array_equal(P, transitions.transition_matrix(counts))
    assert transitions.artifact_path(prof).exists() and record["params"]["n_samples"] == 5000
    assert record["params"]["code"]["module"] == "shipstudy.mdp.transitions"
    assert record["meta"]["n_unsampled_pairs"] == len(transitions.unsampled_pairs(counts))
    np.testing.assert_array_equal(counts, transitions.count_transitions(5000, 3, progress=False))
    np.testing.assert_allclose(P.sum(axis=2), 1.0)
    stamp = transitions.artifact_path(prof).stat().st_mtime_ns
    again, _ = transitions.load_or_build(prof, progress=False)
    assert transitions.artifact_path(prof).stat().st_mtime_ns == stamp  # loaded, not rebuilt
    np.testing.assert_array_equal(transitions.counts_of(again), counts)
    np.testing.assert_array_equal(arrays["count_value"], counts[counts > 0])  # the nonzero counts, in order


def test_load_or_build_at_an_interval_stores_its_own_artifact(tmp_path, monkeypatch):
    monkeypatch.setattr(config, "INTERIM", tmp_path)
    prof = replace(config.profile("quick"), name="test", n_transition_samples=5000, seed=3)
    arrays, record = transitions.load_or_build(prof, "plain-5s", progress=False)
    assert transitions.artifact_path(prof, "plain-5s").exists() and not transitions.artifact_path(prof).exists()
    assert record["params"]["design"]["step_seconds"] == 5 and record["params"]["design"]["name"] == "plain-5s"
    stored = transitions.counts_of(arrays)
    np.testing.assert_array_equal(stored, transitions.count_transitions(5000, 3, "plain-5s", progress=False))
    P, counts = transitions.estimate(5000, 3, "plain-5s", progress=False)
    np.testing.assert_array_equal(counts, stored)
    np.testing.assert_array_equal(transitions.load_P(prof, sampling.at_interval("plain", 5), progress=False), P)


def test_bad_budget_is_refused():
    with pytest.raises(ValueError, match="n_samples"):
        transitions.count_transitions(-1, 0)
    with pytest.raises(ValueError, match="design"):
        transitions.count_transitions(10, 0, design="clever")
