"""The experts' decisions as situations the simulator can start from, restored from the CSV logs.

Thesis §4.2.5 reads a run as (state, action) pairs; here each decision of a kept run is a whole
situation instead, so that the simulator can say what every other choice would have led to
(:mod:`shipstudy.manoeuvres.rollout`). A decision at sample ``t`` (every :data:`STRIDE_S` seconds,
from :data:`YAW_WINDOW_S` on, while the run goes on for the plans' horizon) holds:

* **the own ship**: the logged position (local frame) and heading, the speed recomputed from the
  positions (:mod:`shipstudy.demos.logs`), the logged rudder, and the **yaw rate**, which the logs
  do not hold: it is the one that, under the simulator's Nomoto model
  (:mod:`shipstudy.sim.dynamics`) and the logged rudder, best explains the logged headings of the
  :data:`YAW_WINDOW_S` seconds before ``t`` (least squares, :func:`yaw_rates`; only the past is
  read). Replayed with the logged rudder, the restored ship sails the logged track
  (``tests/test_manoeuvres.py``: within a metre after two minutes);
* **the route**: the run's waypoints (:func:`shipstudy.demos.demonstrations.exercise_navigation`)
  and the one active at ``t`` (the switch rule replayed along the logged track), the channel whose
  edge enters the D_CPA trace under the profile's navigation;
* **every logged vessel**, where the log has her at every second, with the course and speed
  recomputed from her positions: the candidates meet the other ships where they really were;
* **the demonstrated actions** over the horizon: the rudder-window change over each Δ seconds
  (:func:`shipstudy.demos.demonstrations.rudder_actions`), the thesis's actions.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from shipstudy import features_compiled, geo, numba_cache, states
from shipstudy.demos import demonstrations, logs
from shipstudy.sim import dynamics, maps, routes

STRIDE_S = 20
"""Seconds between two decisions read from a run by default (about 220 per run; the profile's
``manoeuvre_stride_s`` sets the stage's)."""
YAW_WINDOW_S = 30
"""Seconds of logged headings before a decision that its yaw rate is estimated from."""
DECAY = float(np.exp(-dynamics.DT / dynamics.NOMOTO_T))
"""Yaw-rate decay over one second, ``exp(-1 / T)``."""


@dataclass
class RunDecisions:
    """The decisions of one run (``D`` of them) with what their rollouts need.

    Own-ship arrays are per decision; the traffic and the logged rudder are the whole run's
    (``T`` samples), shared by its decisions.
    """

    run_id: str
    time: np.ndarray
    """Sample index ``t`` of each decision ``(D,)`` int (the log's second ``t``)."""
    own: np.ndarray
    """``(D, 5)``: x, y [m], heading [deg], yaw rate [deg/s], speed [m/s] at ``t``."""
    rudder: np.ndarray
    """Logged rudder at ``t`` ``(D,)`` [deg]."""
    active: np.ndarray
    """Index into ``waypoints`` of the waypoint active at ``t`` ``(D,)`` int."""
    actions: np.ndarray
    """Demonstrated actions over the horizon ``(D, J)`` int8 (0 port, 1 keep, 2 starboard), one per Δ s."""
    waypoints: np.ndarray
    """The run's start then its route ``(m, 2)`` [m]."""
    others_pos: np.ndarray
    """Every logged vessel at every second ``(T, n, 2)`` [m]."""
    others_vel: np.ndarray
    """Their velocities from the recomputed courses and speeds ``(T, n, 2)`` [m/s]."""
    logged_rudder: np.ndarray
    """The run's logged rudder ``(T,)`` [deg] (row ``t`` is the rudder held over second ``t - 1 -> t``)."""
    channel: np.ndarray
    """The polygon whose edge enters the D_CPA trace ``(m, 2)`` [m] (``m = 0``: none, as under the
    thesis's features)."""

    @property
    def n_decisions(self) -> int:
        return len(self.time)

    @property
    def rudder_window(self) -> np.ndarray:
        """The DQN's rudder window (index into ``states.RUDDER_VALUES``) of each decision's rudder ``(D,)``."""
        return np.array([states.rudder_window(r) for r in self.rudder], np.int64)


@njit(cache=True)
def _yaw_least_squares(heading, rudder, window, gain, time_constant, decay, out) -> None:
    """:func:`yaw_rates` into ``out`` (see there); ``heading`` unwrapped [deg]."""
    g = time_constant * (1.0 - decay)
    a, b, c = np.zeros(window + 1), np.zeros(window + 1), np.zeros(window + 1)
    for t in range(window, heading.shape[0]):
        e = 1.0
        for i in range(window):  # r_i = e^i r_0 + c_i; h_i - h_0 = a_i r_0 + b_i
            steady = gain * min(max(rudder[t - window + 1 + i], -dynamics.RUDDER_LIMIT), dynamics.RUDDER_LIMIT)
            a[i + 1] = a[i] + e * g
            b[i + 1] = b[i] + steady + (c[i] - steady) * g
            c[i + 1] = steady + (c[i] - steady) * decay
            e *= decay
        num, den = 0.0, 0.0
        for i in range(window + 1):
            num += a[i] * (heading[t - window + i] - heading[t - window] - b[i])
            den += a[i] * a[i]
        out[t] = e * num / den + c[window]


def yaw_rates(heading_deg: np.ndarray, rudder_deg: np.ndarray, window: int = YAW_WINDOW_S) -> np.ndarray:
    """The yaw rate at every second of a log, from the headings and rudders of the ``window`` s before.

    Under the exact one-second Nomoto step (:func:`shipstudy.sim.dynamics.nomoto_step`), the yaw
    rate ``window`` seconds back, ``r_0``, fixes every later heading given the rudder held over each
    second: ``h_i - h_0 = a_i r_0 + b_i``. ``r_0`` is fitted to the logged headings by least
    squares, then carried forward to ``t``. The headings' rounding to 0.01 deg is what limits it.

    Args:
        heading_deg: ``(T,)`` logged headings [deg]; rudder_deg: ``(T,)`` logged rudder [deg]
            (row ``t`` held over second ``t - 1 -> t``).

    Returns:
        ``(T,)`` [deg/s]; NaN for the first ``window`` seconds.
    """
    out = np.full(len(heading_deg), np.nan)
    unwrapped = np.degrees(np.unwrap(np.radians(np.asarray(heading_deg, float))))
    _yaw_least_squares(unwrapped, np.asarray(rudder_deg, float), int(window), dynamics.NOMOTO_K,
                       dynamics.NOMOTO_T, DECAY, out)
    return out


def decision_times(n_samples: int, horizon_s: int, stride_s: int = STRIDE_S) -> np.ndarray:
    """Samples ``(D,)`` of a run of ``n_samples`` seconds at which decisions are read: every
    ``stride_s`` s from :data:`YAW_WINDOW_S` on, with ``horizon_s`` seconds of the run after each."""
    return np.arange(YAW_WINDOW_S, n_samples - horizon_s - 1, stride_s, dtype=np.int64)


def run_decisions(run: logs.Run, horizon_s: int, delta: int, navigation: str = routes.DEFAULT,
                  stride_s: int = STRIDE_S) -> RunDecisions:
    """The decisions of one run (see the module docstring).

    Args:
        run: a validated run (:mod:`shipstudy.demos.logs`).
        horizon_s: seconds of the run each decision looks ahead (the plans' horizon).
        delta: the decision interval Δ [s] of the demonstrated actions (the DQN's).
        navigation: what the features are measured against (the profile's).
        stride_s: seconds between decisions.
    """
    t = decision_times(run.n_samples, horizon_s, stride_s)
    heading = run.own["heading_deg"].to_numpy()
    rudder = run.own["rudder_deg"].to_numpy()
    nav, waypoints = demonstrations.exercise_navigation(run, navigation)
    acts = demonstrations.rudder_actions(rudder, delta)
    n_actions = horizon_s // delta
    actions = np.stack([acts[s: s + horizon_s: delta][:n_actions] for s in t]) if len(t) else \
        np.zeros((0, n_actions), np.int64)
    own = np.column_stack([run.own_pos[t], heading[t], yaw_rates(heading, rudder)[t],
                           run.own["speed_ms"].to_numpy()[t]])
    channel = maps.channel_polygon(demonstrations.EXERCISE_MAP) if nav.channel_edges else np.zeros((0, 2))
    return RunDecisions(
        run_id=run.run_id, time=t, own=own, rudder=rudder[t], active=routes.replay(waypoints, run.own_pos)[t],
        actions=actions.astype(np.int8), waypoints=np.ascontiguousarray(waypoints, float),
        others_pos=np.ascontiguousarray(run.others_pos, float),
        others_vel=np.ascontiguousarray(geo.heading_vector(run.others_course, run.others_speed), float),
        logged_rudder=np.asarray(rudder, float), channel=features_compiled.channel_array(channel))


numba_cache.refresh_caches(globals(), numba_cache.fingerprint(dynamics.RUDDER_LIMIT))
