"""Candidate plans rolled out in the compiled simulator from restored decisions: the features along each.

A plan is a sequence of the DQN's actions (0 port, 1 keep, 2 starboard: the rudder one window to
port, kept, one to starboard), one every Δ seconds, from the rudder window of the decision's
logged rudder (:mod:`shipstudy.manoeuvres.library`). :func:`rollout` sails every plan of every
decision of a run second by second with the simulator's own ship step
(:func:`shipstudy.sim.world_compiled.own_ship_step`, the Nomoto model) and route switch rule
(:func:`shipstudy.sim.world_compiled.next_waypoint`), the other vessels where the log has them, and
every ``every`` seconds takes the thesis's four features as the environment does
(:func:`shipstudy.features_compiled.dcpa_trace`: rudder, destination angle to the active waypoint, D_CPA,
max-D_CPA angle, the channel's edge in the trace when the navigation says so), and the closest
distance to any vessel over the plan. The decisions run in parallel threads (numba ``prange``).

:func:`replay_logged` sails a decision with the logged rudder instead, second by second: the
check that a restored situation is the logged one (``tests/test_manoeuvres.py``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from numba import njit, prange

from shipstudy import features_compiled, numba_cache, states
from shipstudy.manoeuvres.decisions import DECAY, RunDecisions
from shipstudy.sim import world_compiled

OBSERVE_EVERY_S = 5
"""Seconds between two samples of the features along a plan."""


@njit(cache=True, inline="always")
def _observe(rudder, x, y, heading, speed, waypoints, active, others_pos, others_vel, valid, channel, trace, out):
    """The four features of one moment into ``out`` ``(4,)`` (as ``sim.world_compiled.observe_events``)."""
    features_compiled.dcpa_trace(x, y, heading, speed, others_pos, others_vel, valid, channel, trace)
    out[0] = rudder
    out[1] = features_compiled.destination_angle(x, y, heading, waypoints[active, 0], waypoints[active, 1])
    out[2] = trace[features_compiled.ZERO]
    out[3] = features_compiled.max_dcpa_angle(trace)


@njit(parallel=True, cache=True)
def _rollout(time, own, window, active, plans, others_pos, others_vel, waypoints, channel, delta, every,
             windows, features, closest) -> None:
    """:func:`rollout` into ``features (D, P, S, 4)`` and ``closest (D, P)``."""
    n_decisions, n_plans, n_actions = plans.shape
    n_ships, n_waypoints = others_pos.shape[1], waypoints.shape[0]
    for d in prange(n_decisions):
        trace = np.empty(features_compiled.N_TRACE)
        valid = np.ones(n_ships, np.bool_)
        for p in range(n_plans):
            x, y, h, yaw, speed = own[d, 0], own[d, 1], own[d, 2], own[d, 3], own[d, 4]
            w, k, near, s = window[d], active[d], np.inf, 0
            for t in range(n_actions * delta):
                if t % delta == 0:
                    w = min(max(w + plans[d, p, t // delta] - 1, 0), windows.shape[0] - 1)
                x, y, h, yaw = world_compiled.own_ship_step(x, y, h, yaw, windows[w], speed, 1.0, DECAY)
                k = world_compiled.next_waypoint(waypoints, n_waypoints, k, x, y)
                now = time[d] + t + 1
                for j in range(n_ships):
                    near = min(near, np.hypot(others_pos[now, j, 0] - x, others_pos[now, j, 1] - y))
                if (t + 1) % every == 0:
                    _observe(windows[w], x, y, h % 360.0, speed, waypoints, k, others_pos[now], others_vel[now],
                             valid, channel, trace, features[d, p, s])
                    s += 1
            closest[d, p] = near


def rollout(decisions: RunDecisions, plans: np.ndarray, every: int = OBSERVE_EVERY_S,
            delta: int = 5) -> tuple[np.ndarray, np.ndarray]:
    """The features along every plan of every decision of a run.

    Args:
        decisions: the run's ``D`` decisions.
        plans: ``(D, P, J)`` actions in {0, 1, 2}, one every ``delta`` seconds (a horizon of
            ``J * delta`` seconds, within the run).
        every: seconds between feature samples; ``J * delta`` a multiple of it.
        delta: seconds per action.

    Returns:
        ``features (D, P, S, 4)`` float32 (rudder [deg], destination angle [deg], D_CPA [m],
        max-D_CPA angle [deg] at seconds ``every, 2 every, ..., J delta``) and ``closest (D, P)``
        [m], the smallest distance to any vessel over the plan.
    """
    plans = np.ascontiguousarray(plans, np.int8)
    n_samples = plans.shape[2] * delta // every
    if plans.shape[2] * delta % every:
        raise ValueError(f"the horizon {plans.shape[2] * delta} s is not a multiple of every={every} s")
    features = np.zeros(plans.shape[:2] + (n_samples, 4), np.float32)
    closest = np.zeros(plans.shape[:2], np.float64)
    _rollout(decisions.time, np.ascontiguousarray(decisions.own), decisions.rudder_window,
             np.asarray(decisions.active, np.int64), plans, decisions.others_pos, decisions.others_vel,
             decisions.waypoints, decisions.channel, int(delta), int(every), states.RUDDER_VALUES.astype(float),
             features, closest)
    return features, closest


@njit(cache=True)
def _replay(x, y, heading, yaw, speed, rudder, out) -> None:
    for t in range(out.shape[0]):
        x, y, heading, yaw = world_compiled.own_ship_step(x, y, heading, yaw, rudder[t], speed, 1.0, DECAY)
        out[t, 0], out[t, 1], out[t, 2] = x, y, heading % 360.0


def replay_logged(decisions: RunDecisions, i: int, seconds: int) -> np.ndarray:
    """Decision ``i`` sailed for ``seconds`` with the logged rudder: ``(seconds, 3)`` x, y [m],
    heading [deg] at samples ``t + 1 .. t + seconds`` of the log."""
    t = int(decisions.time[i])
    out = np.zeros((seconds, 3))
    x, y, h, yaw, speed = decisions.own[i]
    _replay(x, y, h, yaw, speed, decisions.logged_rudder[t + 1: t + 1 + seconds], out)
    return out


numba_cache.refresh_caches(globals(), numba_cache.fingerprint(Path(__file__),
                                                                          world_compiled.STEP_FINGERPRINT))
