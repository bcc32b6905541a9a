"""COLREGs encounter classification and judgement against hand-worked geometry (thesis §5.3, §5.4)."""

from __future__ import annotations

import numpy as np
import pytest

from shipstudy.evaluation import colregs
from shipstudy.sim.episode import track_from_positions

T = np.arange(0.0, 401.0)  # 400 s at 1 s


def line(start, heading_deg, speed, t=T):
    """Positions ``(len(t), 2)`` of a ship on a straight course."""
    h = np.radians(heading_deg)
    return np.asarray(start, float) + np.outer(t * speed, [np.sin(h), np.cos(h)])


def smoothstep(t, t0, t1):
    u = np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
    return u * u * (3 - 2 * u)


# --- sectors ------------------------------------------------------------------------------------

def test_relative_bearing_hand_cases():
    assert colregs.relative_bearing([0, 0], 0.0, [100, 100]) == pytest.approx(45.0)
    assert colregs.relative_bearing([0, 0], 90.0, [100, 100]) == pytest.approx(-45.0)
    assert colregs.relative_bearing([0, 0], 0.0, [0, -100]) == pytest.approx(180.0)
    assert colregs.relative_bearing([0, 0], 350.0, [0, 100]) == pytest.approx(10.0)


@pytest.mark.parametrize("other_pos, other_heading, speed, expected", [
    ([0, 5000], 180.0, 6.0, "head-on"),
    ([0, 5000], 185.0, 6.0, "head-on"),                 # within 6 deg of reciprocal
    ([300, 5000], 190.0, 6.0, "crossing-give-way"),     # 10 deg off reciprocal, on the bow to starboard
    ([2000, 3000], 270.0, 6.0, "crossing-give-way"),
    ([-2000, 3000], 90.0, 6.0, "crossing-stand-on"),
    ([0, 1000], 0.0, 4.0, "overtaking"),                # we come up from right astern of her
    ([0, -1000], 0.0, 12.0, "overtaken"),               # she comes up from right astern of us
    ([0, 1000], 0.0, 0.0, "stationary"),
])
def test_classify_hand_cases(other_pos, other_heading, speed, expected):
    assert colregs.classify([0, 0], 0.0, other_pos, other_heading, speed) == expected


def test_overtaking_sector_is_22_5_deg_abaft_the_beam():
    # She is dead ahead of us; we are seen from her at (180 - her heading): 113 deg is abaft
    # her beam by more than 22.5 deg (overtaking), 111 deg is not (a crossing).
    assert colregs.classify([0, 0], 0.0, [0, 1000], 180.0 - 113.0) == "overtaking"
    assert colregs.classify([0, 0], 0.0, [0, 1000], 180.0 - 111.0) != "overtaking"
    # She bears 113 deg from us on our starboard quarter, same course: she is overtaking us.
    b = np.radians(113.0)
    pos = [1000 * np.sin(b), 1000 * np.cos(b)]
    assert colregs.classify([0, 0], 0.0, pos, 0.0) == "overtaken"
    b = np.radians(111.0)
    assert colregs.classify([0, 0], 0.0, [1000 * np.sin(b), 1000 * np.cos(b)], 0.0) == "crossing-give-way"


def test_classify_is_vectorised():
    kinds = colregs.classify(np.zeros((3, 2)), np.zeros(3), [[0, 5000], [2000, 3000], [-2000, 3000]],
                             [180.0, 270.0, 90.0], [6.0, 6.0, 6.0])
    assert list(kinds) == ["head-on", "crossing-give-way", "crossing-stand-on"]


# --- track geometry ------------------------------------------------------------------------------

def test_course_change_side_and_threshold():
    straight = np.zeros(50)
    to_stbd = np.concatenate([straight, np.linspace(0, 15, 20)])
    to_port = -to_stbd
    small = np.concatenate([straight, np.linspace(0, 9, 20)])
    assert colregs.course_change(to_stbd, 0, 69) == (True, "starboard")
    assert colregs.course_change(to_port % 360, 0, 69) == (True, "port")
    assert colregs.course_change(small, 0, 69) == (False, None)
    across_north = np.concatenate([np.full(10, 355.0), np.linspace(355.0, 368.0, 10) % 360])
    assert colregs.course_change(across_north, 0, 19) == (True, "starboard")


def test_crossed_ahead_or_astern():
    other = line([0, 0], 90.0, 6.0, T[:201])              # she sails east along y = 0
    astern = line([300, -1000], 0.0, 10.0, T[:201])       # we cross y = 0 at t = 100, she is at x = 600
    ahead = line([900, -1000], 0.0, 10.0, T[:201])        # ... we cross at x = 900, ahead of her bow
    heading = np.full(201, 90.0)
    assert not colregs.crossed_ahead(astern, other, heading)
    assert colregs.crossed_ahead(ahead, other, heading)


# --- whole encounters ------------------------------------------------------------------------------

def head_on_track(side: float):
    """Own ship north at 10 m/s, edging 300 m to ``side`` (+1 starboard) between 50 and 150 s;
    the other south at 10 m/s along x = 0 from 4 km ahead."""
    own = line([0, 0], 0.0, 10.0)
    own[:, 0] += side * 300.0 * smoothstep(T, 50, 150)
    other = line([0, 4000], 180.0, 10.0)
    return track_from_positions(own, other[:, None, :])


def test_head_on_pass_to_starboard_is_port_to_port_and_compliant():
    (enc,) = colregs.encounters(head_on_track(+1.0))
    assert enc.type == "head-on" and enc.onset_s == 0.0
    assert enc.cpa_s == pytest.approx(200.0, abs=1.0)     # they meet at y = 2000 after 200 s
    assert enc.distance_m == pytest.approx(300.0, abs=1.0)
    assert enc.passed == "port" and enc.own_acted and enc.own_action_side == "starboard"
    assert enc.resolved and enc.compliant is True


def test_head_on_pass_to_port_is_not_compliant():
    (enc,) = colregs.encounters(head_on_track(-1.0))
    assert enc.type == "head-on" and enc.passed == "starboard" and enc.own_action_side == "port"
    assert enc.compliant is False


def test_crossing_give_way_by_turning_to_starboard_and_passing_astern():
    # She comes from (2000, 3000) heading west at 6 m/s: straight on, both reach (0, 3000) at
    # t = 333 s. We turn to 060 after 30 s and pass far astern of her.
    other = line([2000, 3000], 270.0, 6.0, T)
    own = np.concatenate([line([0, 0], 0.0, 9.0, T[:31]),
                          line([0, 270], 60.0, 9.0, T[1:371])])
    other = line([2000, 3000], 270.0, 6.0, np.arange(len(own), dtype=float))
    (enc,) = colregs.encounters(track_from_positions(own, other[:, None, :]))
    assert enc.type == "crossing-give-way" and enc.onset_s == 0.0
    assert enc.own_acted and enc.own_action_side == "starboard" and enc.give_way_acted
    assert enc.crossed_ahead is False and enc.compliant is True


def test_crossing_give_way_that_crosses_ahead_without_acting_is_not_compliant():
    own = line([0, 0], 0.0, 15.0, T)                      # straight on, fast: ahead of her bow
    other = line([2000, 3000], 270.0, 6.0, T)
    (enc,) = colregs.encounters(track_from_positions(own, other[:, None, :]))
    assert enc.type == "crossing-give-way"
    assert not enc.own_acted and enc.give_way_acted is False
    assert enc.crossed_ahead is True and enc.compliant is False


def test_stand_on_ship_records_that_the_give_way_ship_did_not_act():
    own = line([0, 0], 0.0, 9.0, T)
    own[:, 0] += 600.0 * smoothstep(T, 150, 300)          # we finally edge to starboard
    other = line([-2000, 3000], 90.0, 6.0, T)             # she, from port, never gives way
    (enc,) = colregs.encounters(track_from_positions(own, other[:, None, :]))
    assert enc.type == "crossing-stand-on"
    assert enc.give_way_acted is False and enc.own_action_side == "starboard"
    assert enc.compliant is True


def test_overtaking_must_keep_clear():
    slow = line([0, 1000], 0.0, 4.0)
    for offset, ok in ((400.0, True), (200.0, False)):
        own = line([0, 0], 0.0, 10.0)
        own[:, 0] += offset * smoothstep(T, 20, 120)
        (enc,) = colregs.encounters(track_from_positions(own, slow[:, None, :]))
        assert enc.type == "overtaking" and enc.compliant is ok


def test_no_risk_no_encounter_and_unresolved_not_judged():
    far = line([5000, 0], 0.0, 6.0)                        # parallel, 5 km abeam
    own = line([0, 0], 0.0, 10.0)
    assert colregs.encounters(track_from_positions(own, far[:, None, :])) == []
    short = slice(0, 100)                                  # the episode ends before the CPA (200 s)
    other = line([0, 4000], 180.0, 10.0)
    (enc,) = colregs.encounters(track_from_positions(own[short], other[short, None, :]))
    assert enc.type == "head-on" and not enc.resolved and enc.compliant is None


def test_collision_is_never_compliant_and_stationary_ship_is_not_judged():
    own = line([0, 0], 0.0, 10.0)
    other = line([0, 4000], 180.0, 10.0)                   # straight into each other
    (enc,) = colregs.encounters(track_from_positions(own[:201], other[:201, None, :]))
    assert enc.distance_m < 150.0 and enc.compliant is False
    buoy = np.tile([[120.0 + 300.0, 2000.0]], (len(T), 1))
    (enc,) = colregs.encounters(track_from_positions(own, buoy[:, None, :]))
    assert enc.type == "stationary" and enc.crossed_ahead is None and enc.compliant is None
    assert enc.passed == "starboard" and enc.distance_m == pytest.approx(420.0)
