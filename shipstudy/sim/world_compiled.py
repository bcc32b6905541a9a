"""The world's step, observation and events, compiled: the fast twin of :mod:`shipstudy.sim.world`.

:func:`shipstudy.sim.world.step`, :func:`shipstudy.sim.world.observe` and the events of the
environments (arrival, collision, channel exit) are the readable NumPy reference; the gymnasium
environment and the batched training environment step through the functions here instead
(``compiled=True``, their default), which do the same arithmetic one situation at a time in numba,
without NumPy's temporaries and per-call overhead:

* :func:`step`: the own ship's exact Nomoto step and the mean-heading advance
  (:mod:`shipstudy.sim.dynamics`), the other ships' straight lines (steering at a destination
  and stopping on it), the route's switch rule (:func:`shipstudy.sim.routes.advance`) and the
  clock; replayed ships are then placed by the NumPy code (``world.place_replayed``);
* :func:`observe_events`: the four features of every situation by :func:`shipstudy.features_compiled.observe_one`
  (with the channel's edge in the D_CPA trace when asked), and the events, running aground
  included (the land raster looked up by :func:`shipstudy.sim.land.on_land_one`).

**Exactness.** The physics repeat the reference's operations in its order (the same ``exp``,
``sin`` and ``cos``), so positions, headings, yaw rates, the
active waypoints and the events are the reference's bit for bit; so are the features: the D_CPA
trace of :mod:`shipstudy.features_compiled` gives the reference's D_CPA and max-D_CPA angle, and the two
bearings that need ``arctan2`` (an other ship's to her destination, the own ship's to hers) are
taken by NumPy before the kernel runs, since NumPy's ``arctan2`` differs from libm's in the last
bit. ``tests/test_world_compiled.py`` checks seeded
rollouts of both environments against the NumPy path: the same observations, rewards and events.

Channels: each situation may have its own polygon; :class:`Channels` concatenates the polygons
the situations use into one vertex array, with each situation's ``[start, stop)`` rows.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
from numba import njit

from shipstudy import features_compiled, geo, numba_cache
from shipstudy.sim import dynamics, land as L, routes, world as W

_DECAY = float(np.exp(-dynamics.DT / dynamics.NOMOTO_T))
"""Yaw-rate decay over one step, ``exp(-dt / T)``, as ``dynamics.nomoto_step`` computes it."""


# --- one step of the physics -------------------------------------------------------------------


@njit(cache=True, inline="always")
def own_ship_step(x, y, heading, yaw_rate, rudder, speed, dt, decay) -> tuple[float, float, float, float]:
    """The own ship ``dt`` seconds on with the rudder held: ``(x, y, heading, yaw_rate)`` after it.

    :func:`shipstudy.sim.dynamics.nomoto_step` (the rudder clipped to ±35, ``decay = exp(-dt / T)``
    given, as the caller computes it once) then :func:`shipstudy.sim.dynamics.advance` along the
    mean of the two headings, their operations in their order; the heading is returned unwrapped.
    The compiled callers all step the own ship by it: :func:`step` here, the transition sampler
    (:mod:`shipstudy.mdp.transition_sampler`) and the students' look-ahead (:func:`shipstudy.school.students.predict`).
    """
    steady = dynamics.NOMOTO_K * min(max(rudder, -dynamics.RUDDER_LIMIT), dynamics.RUDDER_LIMIT)
    excess = yaw_rate - steady
    heading1 = heading + steady * dt + excess * dynamics.NOMOTO_T * (1.0 - decay)
    mean = np.radians((heading + heading1) / 2.0)
    step = speed * dt
    return x + step * np.sin(mean), y + step * np.cos(mean), heading1, steady + excess * decay


@njit(cache=True, inline="always")
def next_waypoint(waypoints, n_waypoints, active, x, y) -> int:
    """:func:`shipstudy.sim.routes.advance` of one ship now at ``(x, y)``: its active waypoint after the move.

    Args:
        waypoints: the start then the route ``(m, 2)`` [m] (NaN-padded beyond ``n_waypoints``).
        n_waypoints: how many rows of ``waypoints`` are waypoints.
        active: the active waypoint before the move (``>= 1``).
    """
    last = n_waypoints - 1
    k = min(active, last)
    lx, ly = waypoints[k, 0] - waypoints[k - 1, 0], waypoints[k, 1] - waypoints[k - 1, 1]
    length = np.hypot(lx, ly)
    ahead = min(routes.SWITCH_AHEAD_M, 0.5 * length)
    progress = ((x - waypoints[k, 0]) * lx + (y - waypoints[k, 1]) * ly) / (length if length > 0 else 1.0)
    if k < last and progress >= -ahead:
        k += 1
    return k


@njit(cache=True)
def _step_world(dt, decay, rudder, own_pos, own_heading, own_yaw, own_speed, others_pos, others_heading,
                others_speed, others_dest, dest_bearing, waypoints, n_waypoints, active,
                new_own_pos, new_heading, new_yaw, new_others_pos, new_others_heading, new_others_speed,
                new_active, new_destination) -> None:
    """``world.step`` of ``B`` situations into the ``new_*`` arrays (see the module docstring);
    ``dest_bearing`` ``(B, n)`` [deg]: each other ship's bearing to her destination (NaN: none)."""
    for i in range(own_pos.shape[0]):
        x, y, heading, new_yaw[i] = own_ship_step(own_pos[i, 0], own_pos[i, 1], own_heading[i], own_yaw[i],
                                                  rudder[i], own_speed[i], dt, decay)
        new_own_pos[i, 0], new_own_pos[i, 1] = x, y
        new_heading[i] = np.mod(heading, 360.0)
        # other ships: straight on, or straight at the destination and stop on it
        for j in range(others_pos.shape[1]):
            px, py, h, v = others_pos[i, j, 0], others_pos[i, j, 1], others_heading[i, j], others_speed[i, j]
            has_dest = not np.isnan(others_dest[i, j, 0])
            arriving = False
            if has_dest:
                dx, dy = others_dest[i, j, 0] - px, others_dest[i, j, 1] - py
                dist = np.hypot(dx, dy)
                if dist > 1e-9:
                    h = dest_bearing[i, j]
                arriving = dist <= v * dt
            if arriving:
                v = 0.0
                new_others_pos[i, j, 0], new_others_pos[i, j, 1] = others_dest[i, j, 0], others_dest[i, j, 1]
            else:
                hr = np.radians(h)
                new_others_pos[i, j, 0] = px + v * np.sin(hr) * dt
                new_others_pos[i, j, 1] = py + v * np.cos(hr) * dt
            new_others_heading[i, j], new_others_speed[i, j] = h, v
        k = next_waypoint(waypoints[i], n_waypoints[i], active[i], x, y)
        new_active[i] = k
        new_destination[i, 0], new_destination[i, 1] = waypoints[i, k, 0], waypoints[i, k, 1]


def step(world: W.World, rudder, dt: float = dynamics.DT) -> W.World:
    """:func:`shipstudy.sim.world.step`, compiled: a new world, ``world`` left unchanged.

    Args:
        world: the situations.
        rudder: ``(B,)`` or scalar rudder angle [deg] held over the step (clipped to ±35).
        dt: the step [s].
    """
    B, n = world.batch_size, world.others_pos.shape[1]
    rudder = np.ascontiguousarray(np.broadcast_to(np.asarray(rudder, float), (B,)))
    decay = _DECAY if dt == dynamics.DT else float(np.exp(-dt / dynamics.NOMOTO_T))
    out = dict(own_pos=np.empty((B, 2)), own_heading=np.empty(B), own_yaw_rate=np.empty(B),
               others_pos=np.empty((B, n, 2)), others_heading=np.empty((B, n)), others_speed=np.empty((B, n)),
               active=np.empty(B, np.int64), destination=np.empty((B, 2)))
    n_waypoints = np.sum(~np.isnan(world.waypoints[..., 0]), axis=1)
    delta = world.others_dest - world.others_pos
    with np.errstate(invalid="ignore"):  # NumPy's arctan2, not libm's: the reference's last bits
        dest_bearing = geo.bearing(delta[..., 0], delta[..., 1])
    _step_world(float(dt), decay, rudder, world.own_pos, world.own_heading, world.own_yaw_rate, world.own_speed,
                world.others_pos, world.others_heading, world.others_speed, world.others_dest, dest_bearing,
                world.waypoints, n_waypoints, np.asarray(world.active, np.int64), *out.values())
    new = replace(world, own_rudder=np.clip(rudder, -dynamics.RUDDER_LIMIT, dynamics.RUDDER_LIMIT),
                  clock=world.clock + int(round(dt)), **out)
    W.place_replayed(new)
    return new


# --- observation and events ------------------------------------------------------------------


class Channels:
    """The channel polygons of ``B`` situations as the kernel takes them (one vertex array, rows per situation).

    ``set(i, polygon)`` gives situation ``i`` its polygon (None: open water); polygons are told
    apart by identity, so situations sharing one array share its rows.
    """

    def __init__(self, n: int):
        self.vertices = np.zeros((0, 2))
        self.start = np.zeros(n, np.int64)
        self.stop = np.zeros(n, np.int64)
        self._rows: dict[int, tuple[int, int, np.ndarray]] = {}

    def set(self, i: int, polygon) -> None:
        if polygon is None:
            self.start[i] = self.stop[i] = 0
            return
        key = id(polygon)
        if key not in self._rows or self._rows[key][2] is not polygon:
            poly = features_compiled.channel_array(polygon)
            self._rows[key] = (len(self.vertices), len(self.vertices) + len(poly), polygon)
            self.vertices = np.concatenate([self.vertices, poly])
        self.start[i], self.stop[i] = self._rows[key][:2]

    def take(self, index) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(vertices, start, stop)`` of the situations at ``index`` (all: None)."""
        if index is None:
            return self.vertices, self.start, self.stop
        return self.vertices, self.start[index], self.stop[index]


@njit(cache=True)
def _observe_events(rudder, own_pos, own_heading, own_speed, destination, bearing, others_pos, others_heading,
                    others_speed, valid, vertices, start, stop, edges, at_last, collision, radius,
                    land, land_x0, land_y0, land_cell, obs, arrived, collided, left, grounded, closest) -> None:
    """Features ``obs (B, 4)`` and events of ``B`` situations (see :func:`observe_events`);
    ``bearing`` ``(B,)`` [deg]: of each destination from the own ship; ``land``: the raster every
    situation shares (``(0, 0)``: none)."""
    n = others_pos.shape[1]
    vel = np.empty((n, 2))
    trace = np.empty(features_compiled.N_TRACE)
    no_channel = vertices[:0]
    for i in range(own_pos.shape[0]):
        x, y = own_pos[i, 0], own_pos[i, 1]
        for j in range(n):
            vel[j, 0], vel[j, 1] = features_compiled.ship_velocity(others_heading[i, j], others_speed[i, j])
        polygon = vertices[start[i]:stop[i]]
        features_compiled.dcpa_trace(x, y, own_heading[i], own_speed[i], others_pos[i], vel, valid[i],
                           polygon if edges else no_channel, trace)
        obs[i, 0], obs[i, 1] = rudder[i], features_compiled.relative_angle(bearing[i], own_heading[i])
        obs[i, 2], obs[i, 3] = trace[features_compiled.ZERO], features_compiled.max_dcpa_angle(trace)
        near = np.inf
        for j in range(n):
            if valid[i, j]:
                near = min(near, np.hypot(others_pos[i, j, 0] - x, others_pos[i, j, 1] - y))
        closest[i] = near
        collided[i] = near < collision
        arrived[i] = at_last[i] and np.hypot(destination[i, 0] - x, destination[i, 1] - y) < radius
        left[i] = stop[i] > start[i] and not features_compiled.inside(x, y, polygon)
        grounded[i] = L.on_land_one(land, land_x0, land_y0, land_cell, x, y)


def observe_events(world: W.World, channels: Channels, edges: bool, index=None, land=None
                   ) -> tuple[np.ndarray, dict[str, np.ndarray], np.ndarray]:
    """The features and events of the situations of ``world`` (a batch taken at ``index`` of ``channels``).

    Args:
        world: the situations.
        channels: their channel polygons (for the events; for the features too when ``edges``).
        edges: whether the channel's edge enters the D_CPA trace (``navigation.channel_edges``).
        index: which of ``channels``' situations ``world`` holds (None: all).
        land: the :class:`shipstudy.sim.land.LandMask` every situation shares, or None (no land).

    Returns:
        ``(obs (B, 4) float64, events, closest (B,) [m])``: the features of
        :func:`shipstudy.sim.world.observe`; ``events`` ``arrived``, ``collided``, ``left_channel``,
        ``grounded`` ``(B,)`` bool, as :func:`~shipstudy.sim.world.arrived`,
        :func:`~shipstudy.sim.world.collided`, leaving the polygon and
        :func:`~shipstudy.sim.world.grounded`; ``closest`` as :func:`~shipstudy.sim.world.closest_distance`.
    """
    B = world.batch_size
    vertices, start, stop = channels.take(index)
    at_last = world.active == np.sum(~np.isnan(world.waypoints[..., 0]), axis=1) - 1
    obs, closest = np.empty((B, 4)), np.empty(B)
    delta = world.destination - world.own_pos
    bearing = geo.bearing(delta[:, 0], delta[:, 1])  # NumPy's arctan2, as features.destination_angle
    arrived, collided, left, grounded = (np.empty(B, np.bool_) for _ in range(4))
    grid, x0, y0, cell = (L.NO_LAND, 0.0, 0.0, 1.0) if land is None else (land.grid, land.x0, land.y0, land.cell)
    _observe_events(world.own_rudder, world.own_pos, world.own_heading, world.own_speed, world.destination,
                    bearing, world.others_pos, world.others_heading, world.others_speed, world.valid, vertices,
                    start, stop, bool(edges), at_last, dynamics.COLLISION_DISTANCE, dynamics.ARRIVAL_RADIUS,
                    grid, float(x0), float(y0), float(cell), obs, arrived, collided, left, grounded, closest)
    return obs, {"arrived": arrived, "collided": collided, "left_channel": left, "grounded": grounded}, closest


STEP_FINGERPRINT = numba_cache.fingerprint(
    Path(__file__), Path(L.__file__), features_compiled.KERNEL_FINGERPRINT, _DECAY, dynamics.DT, dynamics.NOMOTO_K,
    dynamics.NOMOTO_T, dynamics.RUDDER_LIMIT, routes.SWITCH_AHEAD_M)
"""What this module's compiled functions are made from (its source, the kernels', the constants they
freeze): a module whose compiled code calls :func:`own_ship_step` includes it in its own stamp."""

numba_cache.refresh_caches(globals(), STEP_FINGERPRINT)
