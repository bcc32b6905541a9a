"""CPA and the navigation features against hand-worked encounters (thesis §3.3, §4.2.1)."""

import numpy as np
import pytest

from shipstudy import features


def test_head_on_meeting_closes_to_zero():
    # Own north at 10 m/s from the origin; other 1000 m ahead heading south at 10 m/s:
    # closing at 20 m/s, they meet after 50 s at distance 0.
    d, t = features.cpa([0, 0], 0, 10, [0, 1000], 180, 10)
    assert t == pytest.approx(50.0)
    assert d == pytest.approx(0.0, abs=1e-9)


def test_head_on_with_lateral_offset_keeps_offset():
    d, t = features.cpa([0, 0], 0, 10, [100, 1000], 180, 10)
    assert (d, t) == (pytest.approx(100.0), pytest.approx(50.0))


def test_crossing_at_right_angles():
    # Own north at 10 m/s; other 1000 m east of the track, 1000 m ahead, heading west at 10 m/s.
    # Relative position (1000, 1000), relative velocity (-10, -10): they meet at t = 100 s.
    d, t = features.cpa([0, 0], 0, 10, [1000, 1000], 270, 10)
    assert (d, t) == (pytest.approx(0.0, abs=1e-6), pytest.approx(100.0))
    # Half the speed: relative velocity (-5, -10); t = -(p.v)/|v|^2 = 15000/125 = 120 s;
    # closest relative position (1000 - 600, 1000 - 1200) = (400, -200): distance sqrt(200000).
    d, t = features.cpa([0, 0], 0, 10, [1000, 1000], 270, 5)
    assert (d, t) == (pytest.approx(np.sqrt(200_000.0)), pytest.approx(120.0))


def test_overtaking_a_slower_ship_ahead():
    # Other 2000 m ahead, 50 m to starboard, same course at 6 m/s; own at 9 m/s: closes at 3 m/s.
    d, t = features.cpa([0, 0], 0, 9, [50, 2000], 0, 6)
    assert (d, t) == (pytest.approx(50.0), pytest.approx(2000 / 3))


def test_parallel_same_speed_has_zero_relative_speed():
    d, t = features.cpa([0, 0], 45, 7, [300, -300], 45, 7)
    assert t == 0.0
    assert d == pytest.approx(np.hypot(300, 300))


def test_diverging_ships_have_negative_tcpa():
    # Other 1000 m behind heading south, own heading north: relative position (0, -1000),
    # relative velocity (0, -20): TCPA = -50 s, DCPA = 0 (in the past).
    d, t = features.cpa([0, 0], 0, 10, [0, -1000], 180, 10)
    assert t == pytest.approx(-50.0)
    assert d == pytest.approx(0.0, abs=1e-9)


def test_cpa_broadcasts():
    own = np.zeros((4, 2))
    other = np.array([[0, 1000], [100, 1000], [0, 1000], [0, -1000]], float)
    d, t = features.cpa(own, 0, 10, other, np.array([180, 180, 0, 180]), 10)
    assert d.shape == t.shape == (4,)
    np.testing.assert_allclose(t, [50, 50, 0, -50])


def test_dcpa_feature_clips_tcpa_window_and_caps():
    own = np.zeros(2)
    # Diverging ship 1000 m behind: TCPA < 0 is clipped to 0, so the feature is the distance now.
    assert features.dcpa_feature(own, 0, 10, [[0, -1000]], [180], [10]) == pytest.approx(1000.0)
    # Meeting beyond 900 s: other 30 km ahead closing at 20 m/s meets at 1500 s; at 900 s the
    # distance is 30000 - 18000 = 12000 m, capped to 4200.
    assert features.dcpa_feature(own, 0, 10, [[0, 30000]], [180], [10]) == pytest.approx(4200.0)
    # Meeting within the window on a 200 m offset: the smallest over ships wins.
    # (the second ship is stationary 2500 m east of the track: its DCPA is 2500 m)
    d = features.dcpa_feature(own, 0, 10, [[200, 1000], [2500, 2500]], [180, 0], [10, 0])
    assert d == pytest.approx(200.0)
    # No ships at all, and ships masked out as padding.
    assert features.dcpa_feature(own, 0, 10, np.zeros((0, 2)), np.zeros(0), np.zeros(0)) == 4200.0
    assert features.dcpa_feature(own, 0, 10, [[200, 1000]], [180], [10], valid=[False]) == 4200.0


@pytest.mark.parametrize("dest, heading, expected", [
    ([0, 1000], 0, 0.0),        # dead ahead
    ([1000, 0], 0, 90.0),       # to starboard
    ([-1000, 0], 0, -90.0),     # to port
    ([0, -1000], 0, 180.0),     # astern: 180 is in (-180, 180]
    ([1000, 1000], 90, -45.0),  # heading east, destination north-east: 45 to port
    ([-10, 1000], 350, pytest.approx(10 - np.degrees(np.arctan(0.01)))),  # across north
])
def test_destination_angle(dest, heading, expected):
    assert features.destination_angle(np.zeros(2), heading, np.asarray(dest, float)) == expected


def test_trace_of_a_crossing_favours_turning_to_starboard():
    # A ship crossing from starboard (heading west, 1000 m east and 2000 m ahead): turning to
    # starboard passes astern of it, so the trace rises to starboard and the chosen angle is +20.
    angles, trace = features.dcpa_trace(np.zeros(2), 0.0, 9.26, [[1000.0, 2000.0]], [270.0], [6.0])
    assert angles.shape == (41,) and trace.shape == (41,)
    assert angles[0] == -20 and angles[-1] == 20
    # Entry at 0 deg equals the plain D_CPA feature.
    alone = features.dcpa_feature(np.zeros(2), 0.0, 9.26, [[1000.0, 2000.0]], [270.0], [6.0])
    assert trace[20] == pytest.approx(float(alone))
    assert features.max_dcpa_angle(angles, trace) == 20.0


def test_max_dcpa_angle_rules():
    a = np.arange(-20.0, 21.0)
    assert features.max_dcpa_angle(a, np.full(41, 4200.0)) == 0.0  # flat trace
    # Two peaks: at -12 (value 1000) and +15 (value 900); both >= 0.8 x 1000 -> nearest 0 is -12.
    trace = 500 - 10 * np.minimum(np.abs(a + 12), np.abs(a - 15))
    trace[a == -12] = 1000
    trace[a == 15] = 900
    assert features.max_dcpa_angle(a, trace) == -12.0
    # Lower the +15 peak below 0.8 x 1000 ... it is dropped; raise it above -> nearer peak wins.
    trace2 = trace.copy()
    trace2[a == -12] = 1000
    trace2[a == 5] = 950
    assert features.max_dcpa_angle(a, trace2) == 5.0
    trace2[a == 5] = 700
    assert features.max_dcpa_angle(a, trace2) == -12.0
    # End points count as local maxima: a monotonically rising trace peaks at +20.
    assert features.max_dcpa_angle(a, a + 100.0) == 20.0
    # Symmetric tie: starboard wins.
    sym = 1000 - np.abs(np.abs(a) - 8) * 10
    assert features.max_dcpa_angle(a, sym) == 8.0
    # Batched over leading axes.
    out = features.max_dcpa_angle(a, np.stack([np.full(41, 1.0), a + 100.0]))
    np.testing.assert_array_equal(out, [0.0, 20.0])


def test_observe_stacks_the_four_features():
    obs = features.observe(6.0, np.zeros(2), 0.0, 9.26, [1000.0, 1000.0], [[1000.0, 2000.0]], [270.0], [6.0])
    assert obs.shape == (4,)
    assert obs[0] == 6.0
    assert obs[1] == pytest.approx(45.0)
    assert obs[3] == 20.0


def test_vectorised_observe_equals_per_ship_reference():
    rng = np.random.default_rng(7)
    n, k = 300, 3
    own = rng.uniform(-5000, 5000, (n, 2))
    heading = rng.uniform(0, 360, n)
    dest = rng.uniform(-5000, 5000, (n, 2))
    rudder = rng.choice([-27, -15, -6, 0, 6, 15, 27], n).astype(float)
    others = rng.uniform(-5000, 5000, (n, k, 2))
    oh, ov = rng.uniform(0, 360, (n, k)), rng.uniform(0, 8, (n, k))
    fast = features.observe(rudder, own, heading, 9.26, dest, others, oh, ov)
    for i in range(n):
        ref = features.observe_reference(rudder[i], own[i], heading[i], 9.26, dest[i],
                                  [(tuple(others[i, j]), oh[i, j], ov[i, j]) for j in range(k)])
        np.testing.assert_allclose(fast[i], ref, rtol=1e-9, atol=1e-6)
        assert fast[i, 3] == ref[3]  # the max-D_CPA angle exactly
