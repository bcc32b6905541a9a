"""Routes and the channel-aware D_CPA trace (shipstudy.sim.routes, shipstudy.features)."""

import numpy as np
import pytest
import yaml

from shipstudy import features, features_compiled
from shipstudy.errors import InputError
from shipstudy.sim import routes, scenario, world as W
from shipstudy.sim.env import ShipNavigationEnv

# A straight channel 1200 m wide along the y axis (north), 20 km long.
CHANNEL = np.array([[-600.0, -1000.0], [600.0, -1000.0], [600.0, 19000.0], [-600.0, 19000.0]])
NO_SHIPS = (np.zeros((0, 2)), np.zeros(0), np.zeros(0))


# --- the switch rule ------------------------------------------------------------------------------

def test_zigzag_switches_at_the_lines_before_each_waypoint():
    """A zig-zag north: 5 km legs at ±45 deg; each waypoint is passed SWITCH_AHEAD_M (2 km) before it."""
    assert routes.SWITCH_AHEAD_M == 2000.0
    leg = 5000.0 / np.sqrt(2.0)
    route = np.array([[leg, leg], [0.0, 2 * leg], [leg, 3 * leg]])
    w = routes.with_start([0.0, 0.0], route)
    # Walk straight along each leg at 1 m steps; the switch must come 2 km before the waypoint.
    track = np.concatenate([w[k - 1] + (w[k] - w[k - 1]) * np.linspace(0, 1, 5001)[:, None] for k in (1, 2, 3)])
    active = routes.replay(w, track)
    switches = np.flatnonzero(np.diff(active)) + 1
    assert list(active[switches]) == [2, 3]
    for k, i in zip((1, 2), switches):
        before = np.hypot(*(w[k] - track[i]))
        assert 1999.0 <= before <= 2001.0, (k, before)
    assert active[-1] == 3  # the last waypoint is never passed


def test_short_leg_switches_half_way_and_world_follows_the_rule():
    route = np.array([[0.0, 800.0], [500.0, 1600.0]])  # first leg 800 m: passed at 400 m before
    world = W.make_world([0.0, 0.0], 0.0, 10.0, route[-1], route=route)
    assert world.active[0] == 1 and np.allclose(world.destination[0], route[0])
    for t in range(100):
        world = W.step(world, 0.0)  # north at 10 m/s, no rudder
        if world.active[0] == 2:
            break
    assert world.own_pos[0, 1] == pytest.approx(400.0, abs=10.0)
    np.testing.assert_allclose(world.destination[0], route[1])
    assert not W.arrived(world)[0]
    np.testing.assert_allclose(W.final_destination(world)[0], route[-1])


def test_arrival_only_at_the_last_waypoint():
    route = np.array([[0.0, 100.0], [0.0, 5000.0]])  # the ship starts 100 m from waypoint 1
    world = W.make_world([0.0, 0.0], 0.0, 9.26, route[-1], route=route)
    assert world.active[0] == 1  # a leg starts at the ship: its switch line lies ahead of her
    assert not W.arrived(world)[0]  # within 250 m of a waypoint that is not the last
    near_end = W.make_world([0.0, 4900.0], 0.0, 9.26, route[-1], route=route[1:])
    assert W.arrived(near_end)[0]


def test_centreline_route_runs_from_ahead_of_the_start_to_the_destination():
    west, east = np.array([0.0, 0.0]), np.array([10_000.0, 0.0])
    r = routes.centreline_route(west, east, [1200.0, 300.0], [9500.0, -100.0])
    np.testing.assert_allclose(r[-1], [9500.0, -100.0])
    assert np.allclose(r[:-1, 1], 0.0)  # on the line
    # every 2 km, from beyond the start's switch distance (1200 + 2000 m) to half a spacing before the end
    np.testing.assert_allclose(r[:-1, 0], [4000.0, 6000.0, 8000.0])


# --- the channel-aware trace ---------------------------------------------------------------------

def test_edge_run_hand_worked():
    # 100 m from the east (starboard) edge, heading 030: the edge is 100 / sin(30 deg) = 200 m ahead.
    assert features.edge_run([500.0, 0.0], 30.0, CHANNEL) == pytest.approx(200.0)
    assert features.edge_run([500.0, 0.0], 0.0, CHANNEL) == features.DCPA_CAP  # along the channel: open water
    assert features.edge_run([700.0, 0.0], 0.0, CHANNEL) == 0.0  # outside, not heading back in: as a collision
    assert features.edge_run([700.0, 0.0], 270.0, CHANNEL) == features.DCPA_CAP  # outside, heading back in: safe
    assert features.edge_run([5000.0, 0.0], 270.0, CHANNEL) == 0.0  # back in, but not within 4.2 km
    assert features.edge_run([0.0, 0.0], 270.0, CHANNEL) == pytest.approx(600.0)


def test_ship_near_the_starboard_edge_gets_a_port_side_safest_heading():
    """Heading north 5 deg towards the starboard (east) edge, 100 m from it: the safe headings are
    to port; in open water the same ship has nothing to avoid."""
    pos, heading = np.array([500.0, 2000.0]), 5.0
    angles, trace = features.dcpa_trace(pos, heading, 9.26, *NO_SHIPS, channel=CHANNEL)
    chosen = features.max_dcpa_angle(angles, trace)
    assert chosen < 0.0
    assert trace[angles == 0.0][0] == pytest.approx(100.0 / np.sin(np.radians(5.0)), rel=1e-9)
    assert features.observe(0.0, pos, heading, 9.26, [500.0, 9000.0], *NO_SHIPS)[3] == 0.0
    # The same on the port edge, mirrored.
    mirrored = features.observe(0.0, [-500.0, 2000.0], -5.0, 9.26, [0.0, 9000.0], *NO_SHIPS, channel=CHANNEL)
    assert mirrored[3] == -chosen


def test_channel_centre_heading_along_is_open_water():
    obs = features.observe(0.0, [0.0, 2000.0], 0.0, 9.26, [0.0, 9000.0], *NO_SHIPS, channel=CHANNEL)
    np.testing.assert_array_equal(obs, [0.0, 0.0, features.DCPA_CAP, 0.0])


def test_edge_and_ships_together_the_nearer_danger_wins():
    """A ship ahead, 200 m from the starboard edge: in open water the widest starboard heading of
    the fan is safest; in the channel the edge caps the starboard headings beyond 16 deg."""
    pos = np.array([400.0, 2000.0])
    ship = (np.array([[250.0, 5000.0]]), np.array([180.0]), np.array([5.0]))  # nearly head-on, 3 km ahead
    angles, trace = features.dcpa_trace(pos, 0.0, 9.26, *ship, channel=CHANNEL)
    _, trace_open = features.dcpa_trace(pos, 0.0, 9.26, *ship)
    assert (trace <= trace_open).all() and (trace < trace_open).any()
    np.testing.assert_array_equal(trace[angles <= 16], trace_open[angles <= 16])  # the ship is the nearer danger
    assert features.max_dcpa_angle(angles, trace_open) == 20.0
    assert features.max_dcpa_angle(angles, trace) == 16.0
    assert trace[-1] == pytest.approx(200.0 / np.sin(np.radians(20.0)))


def test_compiled_and_reference_traces_agree_in_a_channel():
    rng = np.random.default_rng(3)
    n = 2000
    pos = np.stack([rng.uniform(-800, 800, n), rng.uniform(-500, 18000, n)], axis=-1)
    heading = rng.uniform(-70, 70, n) % 360.0
    others = pos[:, None, :] + rng.uniform(-3000, 3000, (n, 2, 2))
    oh, ov = rng.uniform(0, 360, (n, 2)), rng.uniform(0, 8, (n, 2))
    dest = np.tile([0.0, 19000.0], (n, 1))
    slow = features.observe(0.0, pos, heading, 9.26, dest, others, oh, ov, channel=CHANNEL)
    fast = features_compiled.observe_fast(0.0, pos, heading, 9.26, dest, others, oh, ov, channel=CHANNEL)
    np.testing.assert_allclose(fast, slow, rtol=0, atol=1e-6)
    np.testing.assert_array_equal(features_compiled.encode_fast(fast), features_compiled.encode_fast(slow))
    for i in range(0, n, 200):
        ref = features.observe_reference(0.0, pos[i], heading[i], 9.26, dest[i],
                                  [(tuple(others[i, j]), oh[i, j], ov[i, j]) for j in range(2)], channel=CHANNEL)
        np.testing.assert_allclose(ref, slow[i], rtol=0, atol=1e-6)
    assert (slow[:, 2] < features.observe(0.0, pos, heading, 9.26, dest, others, oh, ov)[:, 2]).mean() > 0.2


# --- scenario files --------------------------------------------------------------------------------

def _scenario(tmp_path, agent_extra: dict, channel=True):
    doc = {"agent": {"position": [0.0, 0.0], "heading": 0.0, "speed": 9.26, **agent_extra},
           "vessels": [], "max_steps": 3000}
    if channel:
        doc["channel"] = CHANNEL.tolist()
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


def test_a_scenario_without_route_steers_for_its_destination(tmp_path):
    sc = scenario.load(_scenario(tmp_path, {"destination": [0.0, 9000.0]}))
    assert sc.route is None
    env = ShipNavigationEnv(scenario=sc)
    obs, info = env.reset(seed=0)
    assert info["waypoint"] == 1 and obs[1] == 0.0


def test_scenario_with_route_steers_for_the_active_waypoint(tmp_path):
    sc = scenario.load(_scenario(tmp_path, {"route": [[300.0, 3000.0], [0.0, 9000.0]]}))
    np.testing.assert_allclose(sc.agent.destination, [0.0, 9000.0])
    obs, _ = ShipNavigationEnv(scenario=sc).reset(seed=0)
    assert obs[1] == pytest.approx(np.degrees(np.arctan2(300.0, 3000.0)), abs=1e-4)
    obs, _ = ShipNavigationEnv(scenario=sc, navigation="thesis").reset(seed=0)
    assert obs[1] == pytest.approx(0.0, abs=1e-6)  # the thesis's features: the destination itself


def test_route_from_a_map_ends_at_the_destination():
    from shipstudy.evaluation import families

    sc = families.load("rotterdam").nominal()
    assert len(sc.route) > 15
    np.testing.assert_allclose(sc.route[-1], sc.agent.destination)


@pytest.mark.parametrize("extra, words", [
    ({"route": []}, "agent.'route' needs at least one point"),
    ({"route": [[0.0, 3000.0], [900.0, 6000.0]]}, "agent.'route'[1]"),
    ({"route": [[0.0, 3000.0]], "destination": [0.0, 6000.0]}, "route's last point"),
    ({"route": {"map": "nowhere"}, "destination": [0.0, 6000.0]}, "no map named"),
])
def test_bad_routes_are_one_line_errors_naming_file_and_key(tmp_path, extra, words):
    path = _scenario(tmp_path, extra)
    with pytest.raises(InputError) as err:
        scenario.load(path)
    message = str(err.value)
    assert words in message and str(path) in message and "\n" not in message
    if "[1]" in words:
        assert "outside the channel" in message


def test_unknown_navigation_is_an_error():
    with pytest.raises(InputError, match="unknown navigation"):
        ShipNavigationEnv(navigation="radar")
