"""The 1715-state grid: windows, round trips, reachability and mirroring (thesis §4.2.1)."""

import numpy as np
import pytest

from shipstudy import states


def test_sizes():
    assert states.N_STATES == 1715 == 7 * 7 * 7 * 5
    assert states.N_ACTIONS == 3


@pytest.mark.parametrize("rudder, expected", [
    (-35, -27), (-21.1, -27), (-20.9, -15), (-10.6, -15), (-10.4, -6), (-3.1, -6), (-2.9, 0),
    (0, 0), (2.9, 0), (3.1, 6), (10.4, 6), (10.6, 15), (20.9, 15), (21.1, 27), (35, 27),
])
def test_rudder_windows_bounded_by_midpoints(rudder, expected):
    assert states.decode(states.encode(rudder, 0, 2000, 0))[0] == expected


def test_dcpa_windows_are_the_thesis_values_with_edges_at_midpoints():
    # Thesis §3.3.3: seven values within 0-4200 m, finer where danger is.
    np.testing.assert_array_equal(states.DCPA_VALUES, [150, 500, 950, 1500, 2150, 2900, 3750])
    np.testing.assert_array_equal(states.window_edges(states.DCPA_VALUES), [325, 725, 1225, 1825, 2525, 3325])


@pytest.mark.parametrize("dcpa, expected", [
    (0, 150), (324, 150), (326, 500), (724, 500), (726, 950), (1224, 950), (1226, 1500), (1824, 1500),
    (1826, 2150), (2524, 2150), (2526, 2900), (3324, 2900), (3326, 3750), (4200, 3750),
])
def test_dcpa_windows(dcpa, expected):
    assert states.decode(states.encode(0, 0, dcpa, 0))[2] == expected


def test_symmetric_window_edges_are_the_non_negative_half():
    np.testing.assert_array_equal(states.window_edges(states.RUDDER_VALUES, symmetric=True), [3, 10.5, 21])
    np.testing.assert_array_equal(states.window_edges(states.MAX_DCPA_ANGLE_VALUES, symmetric=True), [3, 10.5])


@pytest.mark.parametrize("angle, expected", [(-180, -67), (-49.4, -32), (-49.6, -67), (-5.9, 0), (6.1, 12),
                                             (22.1, 32), (179, 67)])
def test_destination_angle_windows(angle, expected):
    assert states.decode(states.encode(0, angle, 2000, 0))[1] == expected


@pytest.mark.parametrize("angle, expected", [(-20, -15), (-10.4, -6), (-10.6, -15), (-2.9, 0), (3.1, 6), (20, 15)])
def test_max_dcpa_angle_windows(angle, expected):
    assert states.decode(states.encode(0, 0, 2000, angle))[3] == expected


def test_decode_encode_round_trip_and_every_state_reachable():
    idx = np.arange(states.N_STATES)
    values = states.decode_many(idx)
    assert values.shape == (states.N_STATES, 4)
    np.testing.assert_array_equal(states.encode_observation(values), idx)
    # Random continuous values over the whole ranges reach every state.
    rng = np.random.default_rng(0)
    n = 400_000
    obs = np.stack([rng.uniform(-35, 35, n), rng.uniform(-180, 180, n) ** 3 / 180 ** 2,
                    rng.uniform(0, 4200, n), rng.uniform(-20, 20, n)], axis=-1)
    assert len(np.unique(states.encode_observation(obs))) == states.N_STATES


def test_encode_matches_nearest_window_value():
    rng = np.random.default_rng(1)
    x = rng.uniform(-35, 35, 1000)
    nearest = states.RUDDER_VALUES[np.abs(x[:, None] - states.RUDDER_VALUES).argmin(axis=1)]
    np.testing.assert_array_equal(states.decode_many(states.encode_many(x, 0, 2000, 0))[:, 0], nearest)


def test_mirror():
    idx = np.arange(states.N_STATES)
    np.testing.assert_array_equal(states.mirror_state(states.mirror_state(idx)), idx)
    v, m = states.decode_many(idx), states.decode_many(states.mirror_state(idx))
    np.testing.assert_array_equal(m[:, [0, 1, 3]], -v[:, [0, 1, 3]])
    np.testing.assert_array_equal(m[:, 2], v[:, 2])
    assert states.mirror_action(states.PORT) == states.STARBOARD and states.mirror_action(states.KEEP) == states.KEEP
    np.testing.assert_array_equal(states.mirror_action(states.mirror_action(np.arange(3))), np.arange(3))
    # Mirroring a continuous situation mirrors its state (symmetric windows).
    rng = np.random.default_rng(2)
    obs = np.stack([rng.uniform(-35, 35, 500), rng.uniform(-180, 179, 500),
                    rng.uniform(0, 4200, 500), rng.uniform(-20, 20, 500)], axis=-1)
    flipped = obs * [-1, -1, 1, -1]
    np.testing.assert_array_equal(states.encode_observation(flipped),
                                  states.mirror_state(states.encode_observation(obs)))


def test_next_rudder_index_clips():
    assert states.next_rudder_index(0, states.PORT) == 0
    assert states.next_rudder_index(6, states.STARBOARD) == 6
    assert states.next_rudder_index(3, states.STARBOARD) == 4


def test_bad_input():
    with pytest.raises(ValueError, match="NaN"):
        states.encode(np.nan, 0, 0, 0)
    with pytest.raises(ValueError, match="out of range"):
        states.decode(1715)


def test_rudder_window_is_the_feature_window_of_one_angle():
    angles = np.concatenate([np.linspace(-40, 40, 8001), states.window_edges(states.RUDDER_VALUES),
                             -states.window_edges(states.RUDDER_VALUES), states.RUDDER_VALUES, [-0.0, 0.0]])
    expected = states.feature_windows(angles, 0, 0, 0)[..., 0]
    assert [states.rudder_window(a) for a in angles] == expected.tolist()
    with pytest.raises(ValueError, match="NaN"):
        states.rudder_window(float("nan"))
