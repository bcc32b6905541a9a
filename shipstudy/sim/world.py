"""Batched world state and stepping: many independent situations advanced by one NumPy computation.

A :class:`World` holds ``B`` independent situations, each with one own ship and up to
``n_ships`` other ships (padded, with a ``valid`` mask). An other ship either keeps her course (or
steers straight at her destination), or is **replayed**: moved along a recorded track, second by
second, not by physics (:mod:`shipstudy.sim.ais`), her course and speed the recorded ones.
The gymnasium environment steps a world with ``B = 1``; the transition sampling and the school
step large batches. Both use :func:`step`, so the physics are the same everywhere.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np

from shipstudy import features
from shipstudy.geo import bearing, heading_vector, wrap_heading
from shipstudy.sim import dynamics, routes

OBSERVATION_LOW = np.array([-dynamics.RUDDER_LIMIT, -180.0, 0.0, float(features.TRACE_ANGLES.min())], np.float32)
"""Lower bounds of the four features :func:`observe` gives, the environments' observation ``Box``: rudder
[deg, the rudder limit], destination angle [deg, a relative angle in (-180, 180]], D_CPA [m], max-D_CPA
angle [deg, the trace's first angle]."""
OBSERVATION_HIGH = np.array([dynamics.RUDDER_LIMIT, 180.0, features.DCPA_CAP, float(features.TRACE_ANGLES.max())],
                            np.float32)
"""Upper bounds of the four features, as :data:`OBSERVATION_LOW` (the D_CPA's: its cap)."""


def clip_observation(features_: np.ndarray) -> np.ndarray:
    """Features ``(..., 4)`` clipped into the observation box, as float32: what an environment observes."""
    return np.clip(features_, OBSERVATION_LOW, OBSERVATION_HIGH).astype(np.float32)


@dataclass
class World:
    """``B`` situations. Shapes: own ship ``(B,)`` / ``(B, 2)``; others ``(B, n)`` / ``(B, n, 2)``."""

    own_pos: np.ndarray
    """Own-ship positions ``(B, 2)`` [m, local frame]."""
    own_heading: np.ndarray
    """Own-ship headings ``(B,)`` [deg clockwise from north]."""
    own_yaw_rate: np.ndarray
    """Own-ship yaw rates ``(B,)`` [deg/s]."""
    own_rudder: np.ndarray
    """Own-ship rudder angles ``(B,)`` [deg, positive to starboard]."""
    own_speed: np.ndarray
    """Own-ship speeds ``(B,)`` [m/s]."""
    destination: np.ndarray
    """Own-ship destinations ``(B, 2)`` [m]: the active waypoint of each route (the last one is the
    destination proper), which the destination angle is measured to."""
    others_pos: np.ndarray
    """Other ships' positions ``(B, n, 2)`` [m]."""
    others_heading: np.ndarray
    """Other ships' headings ``(B, n)`` [deg]."""
    others_speed: np.ndarray
    """Other ships' speeds ``(B, n)`` [m/s]."""
    others_dest: np.ndarray
    """Other ships' destinations ``(B, n, 2)`` [m]; NaN where a ship has none."""
    valid: np.ndarray
    """Which of the ``n`` slots hold a ship ``(B, n)`` (False: padding, ignored everywhere)."""
    waypoints: np.ndarray
    """Each own ship's start then route ``(B, m, 2)`` [m], NaN-padded (:mod:`shipstudy.sim.routes`);
    a ship without a route has its start and its destination."""
    active: np.ndarray
    """Index into ``waypoints`` of each ship's active waypoint ``(B,)`` (``>= 1``)."""
    clock: np.ndarray
    """Seconds since the start of each situation ``(B,)`` (int)."""
    replayed: np.ndarray
    """Which other ships are replayed ``(B, n)`` (False: moved by :func:`step`'s straight lines)."""
    replay_pos: np.ndarray
    """Recorded positions of the replayed ships at seconds ``0 .. T-1`` ``(B, n, T, 2)`` [m]
    (``T = 0`` when none is; past the recording a ship stays at its last position)."""
    replay_heading: np.ndarray
    """Recorded courses ``(B, n, T)`` [deg]."""
    replay_speed: np.ndarray
    """Recorded speeds ``(B, n, T)`` [m/s]."""

    @property
    def batch_size(self) -> int:
        return self.own_pos.shape[0]

    def copy(self) -> "World":
        return replace(self, **{f.name: getattr(self, f.name).copy() for f in fields(self)})

    def take(self, index) -> "World":
        """The situations at ``index`` (an int array or slice) as a new world."""
        return World(**{f.name: getattr(self, f.name)[index] for f in fields(self)})


def make_world(own_pos, own_heading, own_speed, destination, others_pos=None, others_heading=None,
               others_speed=None, others_dest=None, own_rudder=0.0, own_yaw_rate=None,
               valid=None, route=None, replay=None) -> World:
    """A world from arrays, broadcasting scalars; the yaw rate defaults to the rudder's steady rate.

    ``route``: ``(B, k, 2)`` or ``(k, 2)`` [m] waypoints ending at the destination, NaN-padded
    (default: the destination alone). The switch rule is applied at the start position, so a
    ship that starts past a waypoint's switch line is bound for the next one.
    ``replay``: ``(replayed (B, n), pos (B, n, T, 2), heading (B, n, T), speed (B, n, T))`` of the
    replayed ships (see :class:`World`); they start at their second 0.
    """
    own_pos = np.atleast_2d(np.asarray(own_pos, float))
    B = own_pos.shape[0]
    vec = lambda x: np.broadcast_to(np.asarray(x, float), (B,)).copy()  # noqa: E731
    if others_pos is None:
        others_pos = np.zeros((B, 0, 2))
    others_pos = np.asarray(others_pos, float).reshape(B, -1, 2)
    n = others_pos.shape[1]
    mat = lambda x: np.broadcast_to(np.asarray(x, float), (B, n)).copy()  # noqa: E731
    rudder = vec(own_rudder)
    final = np.broadcast_to(np.asarray(destination, float), (B, 2))
    route = final[:, None, :] if route is None else np.broadcast_to(
        np.asarray(route, float).reshape(-1, 2) if np.ndim(route) == 2 else np.asarray(route, float),
        (B,) + np.shape(route)[-2:])
    waypoints = np.concatenate([own_pos[:, None, :], route], axis=1)
    active = routes.advance(waypoints, np.ones(B, int), own_pos)
    world = World(
        own_pos=own_pos.copy(),
        own_heading=vec(own_heading),
        own_yaw_rate=dynamics.NOMOTO_K * rudder if own_yaw_rate is None else vec(own_yaw_rate),
        own_rudder=rudder,
        own_speed=vec(own_speed),
        destination=waypoints[np.arange(B), active].copy(),
        others_pos=others_pos.copy(),
        others_heading=mat(0.0 if others_heading is None else others_heading),
        others_speed=mat(0.0 if others_speed is None else others_speed),
        others_dest=(np.full((B, n, 2), np.nan) if others_dest is None
                     else np.broadcast_to(np.asarray(others_dest, float), (B, n, 2)).copy()),
        valid=np.ones((B, n), bool) if valid is None else np.broadcast_to(valid, (B, n)).copy(),
        waypoints=waypoints,
        active=active,
        clock=np.zeros(B, int),
        **_replay_fields(B, n, replay),
    )
    if replay is not None:
        place_replayed(world)
    return world


def _replay_fields(B: int, n: int, replay) -> dict:
    if replay is None:
        return {"replayed": np.zeros((B, n), bool), "replay_pos": np.zeros((B, n, 0, 2)),
                "replay_heading": np.zeros((B, n, 0)), "replay_speed": np.zeros((B, n, 0))}
    replayed, pos, heading, speed = replay
    T = np.shape(pos)[-2]
    return {"replayed": np.broadcast_to(np.asarray(replayed, bool), (B, n)).copy(),
            "replay_pos": np.broadcast_to(np.asarray(pos, float), (B, n, T, 2)).copy(),
            "replay_heading": np.broadcast_to(np.asarray(heading, float), (B, n, T)).copy(),
            "replay_speed": np.broadcast_to(np.asarray(speed, float), (B, n, T)).copy()}


def place_replayed(world: World) -> None:
    """Put the replayed ships where their recordings are at each situation's clock (in place)."""
    T = world.replay_pos.shape[2]
    if T == 0 or not world.replayed.any():
        return
    b, j = np.nonzero(world.replayed)
    k = np.minimum(world.clock[b], T - 1)
    world.others_pos[b, j] = world.replay_pos[b, j, k]
    world.others_heading[b, j] = world.replay_heading[b, j, k]
    world.others_speed[b, j] = world.replay_speed[b, j, k]


def set_route(world: World, i: int, route) -> None:
    """Put situation ``i`` on ``route`` ``(k, 2)`` [m] from its position now (in place; the padding
    of ``world.waypoints`` widens when the route is longer than any before)."""
    route = np.asarray(route, float).reshape(-1, 2)
    grow = len(route) + 1 - world.waypoints.shape[1]
    if grow > 0:
        pad = np.full((world.batch_size, grow, 2), np.nan)
        world.waypoints = np.concatenate([world.waypoints, pad], axis=1)
    world.waypoints[i] = np.nan
    world.waypoints[i, : len(route) + 1] = routes.with_start(world.own_pos[i], route)
    world.active[i] = routes.advance(world.waypoints[i: i + 1], np.ones(1, int), world.own_pos[i][None])[0]
    world.destination[i] = world.waypoints[i, world.active[i]]


def step(world: World, rudder, dt: float = dynamics.DT) -> World:
    """Advance every situation by ``dt`` seconds with the own ship's rudder set to ``rudder``.

    Args:
        world: the situations.
        rudder: ``(B,)`` or scalar rudder angle [deg] held over the step (clipped to ±35).

    Returns:
        A new :class:`World`; ``world`` is left unchanged.
    """
    rudder = np.broadcast_to(np.clip(np.asarray(rudder, float), -dynamics.RUDDER_LIMIT,
                                     dynamics.RUDDER_LIMIT), world.own_heading.shape)
    heading, yaw_rate = dynamics.nomoto_step(world.own_heading, world.own_yaw_rate, rudder, dt)
    own_pos = dynamics.advance(world.own_pos, world.own_heading, heading, world.own_speed, dt)

    # Other ships: those with a destination steer straight at it and stop on arrival.
    has_dest = ~np.isnan(world.others_dest[..., 0])
    delta = np.where(has_dest[..., None], world.others_dest - world.others_pos, 0.0)
    dist = np.hypot(delta[..., 0], delta[..., 1])
    o_heading = np.where(has_dest & (dist > 1e-9), bearing(delta[..., 0], delta[..., 1]),
                         world.others_heading)
    arriving = has_dest & (dist <= world.others_speed * dt)
    o_speed = np.where(arriving, 0.0, world.others_speed)
    moved = world.others_pos + heading_vector(o_heading, o_speed) * dt
    o_pos = np.where(arriving[..., None], world.others_dest, moved)
    active = routes.advance(world.waypoints, world.active, own_pos)
    out = replace(
        world,
        own_pos=own_pos,
        active=active,
        destination=world.waypoints[np.arange(world.batch_size), active],
        own_heading=wrap_heading(heading),
        own_yaw_rate=yaw_rate,
        own_rudder=rudder.copy(),
        others_pos=o_pos,
        others_heading=o_heading,
        others_speed=o_speed,
        clock=world.clock + int(round(dt)),
    )
    place_replayed(out)
    return out


def observe(world: World, channel: np.ndarray | None = None) -> np.ndarray:
    """The four features ``(B, 4)`` of every situation (see :func:`shipstudy.features.observe`), the
    destination angle to the active waypoint; ``channel``: a polygon ``(m, 2)`` [m] whose edge enters
    every situation's D_CPA trace, or None."""
    return features.observe(world.own_rudder, world.own_pos, world.own_heading, world.own_speed,
                            world.destination, world.others_pos, world.others_heading,
                            world.others_speed, world.valid, channel)


def final_destination(world: World) -> np.ndarray:
    """The last waypoint of each route ``(B, 2)`` [m]: the destination proper."""
    last = np.sum(~np.isnan(world.waypoints[..., 0]), axis=1) - 1
    return world.waypoints[np.arange(world.batch_size), last]


def closest_distance(world: World) -> np.ndarray:
    """Distance from the own ship to the nearest other ship ``(B,)`` [m] (inf with none)."""
    d = np.hypot(*np.moveaxis(world.others_pos - world.own_pos[:, None, :], -1, 0))
    d = np.where(world.valid, d, np.inf)
    return d.min(axis=1) if d.shape[1] else np.full(world.batch_size, np.inf)


def collided(world: World, distance: float = dynamics.COLLISION_DISTANCE) -> np.ndarray:
    """Whether the own ship is closer than ``distance`` [m] to any other ship ``(B,)``."""
    return closest_distance(world) < distance


def grounded(world: World, land) -> np.ndarray:
    """Whether each own ship is on land ``(B,)`` (``land``: a :class:`shipstudy.sim.land.LandMask`
    every situation shares, or None: never)."""
    return np.zeros(world.batch_size, bool) if land is None else land.on_land(world.own_pos)


def arrived(world: World, radius: float = dynamics.ARRIVAL_RADIUS) -> np.ndarray:
    """Whether the own ship is within ``radius`` [m] of its destination ``(B,)`` (the last waypoint,
    once it is the active one)."""
    delta = world.destination - world.own_pos
    on_last = world.active == np.sum(~np.isnan(world.waypoints[..., 0]), axis=1) - 1
    return on_last & (np.hypot(delta[:, 0], delta[:, 1]) < radius)
