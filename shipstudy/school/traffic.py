"""The exercise of one run: where the own ship starts and ends, and the traffic (thesis §3.1.1, §3.2.2).

As in the thesis's simulator runs (§3.1.1), the own ship sails the channel from west to east. The
thesis names two main situations, overtaking and crossing a south-to-north flow of ships; the
school draws traffic of five kinds per run, from the run's random stream:

==============  ==============================================================================
kind            what
==============  ==============================================================================
``overtaken``   slower ships in the channel, same direction (3.5-6.5 m/s), met along the route
``overtaking``  a faster ship (10.5-12.5 m/s) coming up from astern and passing the own ship
``head-on``     a ship coming west along the channel (5-7.5 m/s), meeting the own ship
``crossing``    a flow of 3-4 ships crossing the channel south to north (4.5-7.5 m/s), spaced
                1.5-2.8 km apart, timed so that the own ship meets the flow and picks a gap
``anchored``    stationary ships just outside the channel edges
==============  ==============================================================================

Every ship keeps a straight course at constant speed (:func:`shipstudy.sim.world.step`). Each
encounter is placed by where it happens: the along-route distance at which the own ship (at
9.26 m/s) meets it, from which the ship's position at time 0 follows. The numbers of ships scale
with the route's length (:data:`RATES`, per 40 km), so a short test route has the same density.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from shipstudy.school.route import Route
from shipstudy.sim import dynamics

START_ALONG_M = (600.0, 900.0)
"""Range of the own ship's start along the route [m] (inside the west cut)."""
START_OFFSET_M = 150.0
"""Largest start offset across the route [m]."""
START_HEADING_DEG = 3.0
"""Largest start heading off the route's bearing [deg]."""
END_MARGIN_M = 600.0
"""The destination lies this far inside the east cut [m] (full-length route)."""
RATES = {"overtaken": 2.5, "overtaking": 0.5, "head-on": 0.35, "crossing": 1.2, "anchored": 2.0}
"""Mean number of encounters of each kind per 40 km of route (a crossing is a flow of ships)."""
REFERENCE_LENGTH_M = 40_000.0
"""Route length the :data:`RATES` refer to [m]."""


@dataclass
class RunPlan:
    """Initial situation of one run, local frame."""

    own_pos: np.ndarray
    """Own ship's start ``(2,)`` [m]."""
    own_heading: float
    """Own ship's start heading [deg]."""
    destination: np.ndarray
    """Own ship's destination ``(2,)`` [m], on the route's centre line."""
    finish_along: float
    """The run ends when the own ship crosses this along-route distance [m] (the destination's)."""
    pos: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    """Other ships' positions at time 0 ``(n, 2)`` [m]."""
    heading: np.ndarray = field(default_factory=lambda: np.zeros(0))
    """Other ships' courses ``(n,)`` [deg]."""
    speed: np.ndarray = field(default_factory=lambda: np.zeros(0))
    """Other ships' speeds ``(n,)`` [m/s]."""
    kinds: list[str] = field(default_factory=list)
    """Kind of each other ship (see the module docstring)."""

    @property
    def vessel_ids(self) -> list[str]:
        """``T01``, ``T02``, ... in the order of the arrays."""
        return [f"T{i + 1:02d}" for i in range(len(self.kinds))]


def _count(rng: np.random.Generator, rate: float) -> int:
    """Stochastic rounding of ``rate``: its floor, plus one with the probability of its fraction."""
    return int(np.floor(rate + rng.random()))


def _meeting(rng, route, plan, lead: float, tail: float) -> tuple[float, float]:
    """Own ship's start and a random along-route distance [m] at least ``lead`` past the start and
    ``tail`` before the finish (both shrunk on short routes to a fifth of the route each)."""
    start = float(route.coordinates(plan.own_pos)[0])
    span = plan.finish_along - start
    return start, rng.uniform(start + min(lead, 0.2 * span), plan.finish_along - min(tail, 0.2 * span))


def _in_lane(rng, route, plan, kind, speed_range, offset=300.0):
    """Ships sailing along the route, met by the own ship at a random along-route distance."""
    start, meet = _meeting(rng, route, plan, 3000.0, 2500.0)
    speed = rng.uniform(*speed_range)
    t_meet = (meet - start) / dynamics.OWN_SPEED
    westbound = kind == "head-on"
    along = meet + speed * t_meet if westbound else meet - speed * t_meet
    lateral = rng.uniform(-offset, offset * (0.25 if westbound else 1.0))  # westbound keeps north
    heading = route.bearing + (180.0 if westbound else 0.0)
    return route.point(along, lateral), heading % 360.0, speed


def _crossing_flow(rng, route, plan):
    """A flow of ships crossing south to north; the own ship reaches the flow near one of them."""
    start, cross = _meeting(rng, route, plan, 6000.0, 4000.0)
    n = int(rng.integers(3, 5))
    speed = rng.uniform(4.5, 7.5)
    heading = (route.bearing - 90.0 + rng.uniform(-20.0, 20.0)) % 360.0
    spacing = rng.uniform(1500.0, 2800.0, n - 1)
    gaps = np.concatenate([[0.0], np.cumsum(spacing)])  # along the flow [m]
    lead = gaps - gaps[int(rng.integers(0, n))] + rng.uniform(-0.6, 0.6) * spacing.mean()
    t_cross = (cross - start) / dynamics.OWN_SPEED + lead / speed  # when each ship crosses
    direction = np.array([np.sin(np.radians(heading)), np.cos(np.radians(heading))])
    pos = route.point(cross) - t_cross[:, None] * speed * direction
    return pos, np.full(n, heading), np.full(n, speed)


def _anchored(rng, route, plan):
    """A stationary ship just outside one edge of the channel."""
    _, along = _meeting(rng, route, plan, 2000.0, 1000.0)
    port, starboard = route.edges(along)
    side = rng.integers(0, 2)
    lateral = (starboard if side else port) + (1 if side else -1) * rng.uniform(150.0, 700.0)
    return route.point(along, lateral), float(rng.uniform(0.0, 360.0)), 0.0


def sample_plan(rng: np.random.Generator, route: Route, length: float | None = None) -> RunPlan:
    """The start, destination and traffic of one run.

    Args:
        rng: the run's random stream.
        route: the channel.
        length: own-ship route length [m] from the start to the destination (default: to
            :data:`END_MARGIN_M` inside the east cut).

    Returns:
        The :class:`RunPlan`.
    """
    start = rng.uniform(*START_ALONG_M)
    finish = route.length - END_MARGIN_M if length is None else start + float(length)
    plan = RunPlan(route.point(start, rng.uniform(-START_OFFSET_M, START_OFFSET_M)),
                   float((route.bearing + rng.uniform(-START_HEADING_DEG, START_HEADING_DEG)) % 360.0),
                   route.point(finish), float(finish))
    scale = (finish - start) / REFERENCE_LENGTH_M
    pos, heading, speed, kinds = [], [], [], []
    for kind in RATES:
        for _ in range(_count(rng, RATES[kind] * scale)):
            if kind == "crossing":
                p, h, s = _crossing_flow(rng, route, plan)
            elif kind == "anchored":
                p, h, s = _anchored(rng, route, plan)
            else:
                speeds = {"overtaken": (3.5, 6.5), "overtaking": (10.5, 12.5), "head-on": (5.0, 7.5)}
                p, h, s = _in_lane(rng, route, plan, kind, speeds[kind])
            p = np.atleast_2d(p)
            pos.append(p)
            heading.append(np.broadcast_to(h, len(p)))
            speed.append(np.broadcast_to(s, len(p)))
            kinds += [kind] * len(p)
    if kinds:
        plan.pos, plan.heading, plan.speed = (np.concatenate(pos), np.concatenate(heading),
                                              np.concatenate(speed))
    plan.kinds = kinds
    return plan
