"""The hidden navigation intent: properties the IRL stage relies on, checked state by state."""

from __future__ import annotations

import numpy as np
import pytest

from shipstudy import states
from shipstudy.school import groundtruth as gt


def test_reward_vector_shape_and_window_values():
    r = gt.reward_vector()
    assert r.shape == (states.N_STATES,) == (1715,)
    assert np.isfinite(r).all()
    s = states.encode(15.0, -32.0, 500.0, 6.0)
    assert r[s] == pytest.approx(float(gt.reward(15.0, -32.0, 500.0, 6.0)))


def test_hand_worked_values():
    # Only the danger term: rudder 0, destination ahead, D_CPA 400 m -> -1.5 exp(-1).
    assert float(gt.reward(0.0, 0.0, 400.0, 0.0)) == pytest.approx(-1.5 * np.exp(-1.0))
    # Far from danger, destination 60 deg off: -(1 - cos 60) = -0.5 (danger ~ 1e-48).
    assert float(gt.reward(0.0, 60.0, 4200.0, 0.0)) == pytest.approx(-0.5)
    # Rudder 27 deg in open water costs the rudder weight, 0.3.
    assert float(gt.reward(27.0, 0.0, 4200.0, 0.0)) == pytest.approx(-0.3)
    # Danger 1 at D_CPA 0, rudder 10 and max-D_CPA angle 5: evasion 0.6 tanh(1)^2.
    terms = gt.components(10.0, 0.0, 0.0, 5.0)
    assert float(terms["evasion"]) == pytest.approx(0.6 * np.tanh(1.0) ** 2)
    assert float(sum(terms.values())) == pytest.approx(float(gt.reward(10.0, 0.0, 0.0, 5.0)))


def test_mirror_symmetric_on_states_and_continuous():
    r = gt.reward_vector()
    s = np.arange(states.N_STATES)
    np.testing.assert_allclose(r[states.mirror_state(s)], r, rtol=0, atol=1e-12)
    rng = np.random.default_rng(0)
    d, a, c, m = rng.uniform(-35, 35, 500), rng.uniform(-180, 180, 500), rng.uniform(0, 4200, 500), \
        rng.uniform(-20, 20, 500)
    np.testing.assert_allclose(gt.reward(-d, -a, c, -m), gt.reward(d, a, c, m), atol=1e-12)


def test_prefers_destination_ahead():
    r = gt.reward_vector().reshape(states.SHAPE)  # (rudder, dest, dcpa, maxdcpa)
    centre = len(states.DEST_ANGLE_VALUES) // 2
    assert (r.argmax(axis=1) == centre).all()
    rng = np.random.default_rng(1)
    d, a, c, m = rng.uniform(-35, 35, 500), rng.uniform(-180, 180, 500), rng.uniform(0, 4200, 500), \
        rng.uniform(-20, 20, 500)
    assert (gt.reward(d, 0.0, c, m) >= gt.reward(d, a, c, m)).all()


def test_prefers_high_dcpa():
    r = gt.reward_vector().reshape(states.SHAPE)
    steps = np.diff(r, axis=2)  # along the D_CPA windows
    assert (steps >= 0).all()
    assert (steps[:, :, 0] > 0.05).all()  # 150 m -> 750 m is clearly better everywhere
    assert r[3, 3, 0, 2] < -1.0 < r[3, 3, -1, 2]  # a near-collision costs far more than open water


def test_rudder_towards_safest_heading_when_dcpa_is_low():
    rudders = states.RUDDER_VALUES
    for m, sign in ((15.0, 1), (6.0, 1), (-15.0, -1), (-6.0, -1)):
        best = rudders[np.argmax(gt.reward(rudders, 0.0, 150.0, m))]
        assert np.sign(best) == sign
    # In open water, midships is best whatever the max-D_CPA angle.
    for m in states.MAX_DCPA_ANGLE_VALUES:
        assert rudders[np.argmax(gt.reward(rudders, 0.0, 3750.0, m))] == 0.0
    # The interaction is not additive: the rudder's value depends on D_CPA.
    gain_close = gt.reward(15.0, 0.0, 150.0, 15.0) - gt.reward(0.0, 0.0, 150.0, 15.0)
    gain_far = gt.reward(15.0, 0.0, 3750.0, 15.0) - gt.reward(0.0, 0.0, 3750.0, 15.0)
    assert gain_close > 0 > gain_far


def test_environment_reward_components():
    reward = gt.GroundTruthReward(channel=-2.0)
    obs = np.array([6.0, -12.0, 750.0, 6.0], np.float32)
    terms = reward(obs, {"arrived": False, "collided": False, "left_channel": True})
    assert set(terms) == {"danger", "heading", "rudder", "evasion", "channel"}
    assert terms["channel"] == -2.0
    assert sum(v for k, v in terms.items() if k != "channel") == pytest.approx(
        float(gt.reward(6.0, -12.0, 750.0, 6.0)), rel=1e-6)
