"""The situations the ship DQNs train in: random open-water encounters, the school's channel runs (thesis §4.2.3).

A *sampler* draws one scenario from a random generator (:data:`Sampler`); the batched training
environment (:class:`shipstudy.agents.vecenv.ShipVecEnv`) starts every new episode on one.
:func:`encounter` draws an open-water encounter with ships converging on own ship's direct route,
:class:`ChannelSituations` a situation of a school's run in the channel, and
:func:`mixture_sampler` draws from several samplers with given weights (the share of channel
situations, :attr:`shipstudy.config.Profile.channel_share`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from shipstudy.geo import heading_vector
from shipstudy.sim import dynamics, routes
from shipstudy.sim.scenario import Scenario, Vessel

Sampler = Callable[[np.random.Generator], Scenario]
"""Draws one scenario from a random generator."""

DESTINATION_RANGE = (2000.0, 5000.0)
"""Distance of a random encounter's destination from the own ship's start [m]."""
OTHER_SPEED_RANGE = (3.0, 8.0)
"""Speeds of the other ships of a random encounter [m/s]."""
MEETING_FRACTION = (0.25, 0.8)
"""Where on the own ship's direct route an other ship is aimed at, as a share of the route."""
MEETING_SPREAD = 300.0
"""Standard deviation of the miss distance an other ship is aimed with, across its course [m]."""
MIN_START_DISTANCE = 1000.0
"""Other ships start at least this far from the own ship [m]."""
TURN_RATE_GUESS = 1.0
"""Mean turn rate assumed when timing a meeting after the own ship's first turn [deg/s]."""


def encounter(rng: np.random.Generator, n_vessels: int | None = None, max_vessels: int = 3) -> Scenario:
    """A random open-water encounter: own ship, destination 2-5 km away, 0-3 ships converging.

    Like :func:`shipstudy.sim.scenario.random_encounter` (random heading, destination in any
    direction), but the other ships keep straight courses that cross the own ship's direct route
    to the destination at about the time the own ship gets there, each from a random direction,
    at a random speed and with a random miss distance (:data:`MEETING_SPREAD`): converging ships,
    not ships parked on the destination.

    Args:
        rng: the generator drawn from.
        n_vessels: number of other ships; None draws 0 to ``max_vessels`` uniformly.

    Returns:
        The :class:`~shipstudy.sim.scenario.Scenario` (local frame, own ship at the origin).
    """
    n = int(rng.integers(0, max_vessels + 1)) if n_vessels is None else int(n_vessels)
    heading = float(rng.uniform(0.0, 360.0))
    dist = float(rng.uniform(*DESTINATION_RANGE))
    dest_angle = float(rng.uniform(-180.0, 180.0))
    dest = heading_vector(heading + dest_angle, dist)
    vessels = []
    while len(vessels) < n:
        frac = rng.uniform(*MEETING_FRACTION)
        t_meet = frac * dist / dynamics.OWN_SPEED + abs(dest_angle) / TURN_RATE_GUESS
        course = float(rng.uniform(0.0, 360.0))
        speed = float(rng.uniform(*OTHER_SPEED_RANGE))
        miss = rng.normal(0.0, MEETING_SPREAD) * heading_vector(course + 90.0, 1.0)
        start = frac * dest - heading_vector(course, speed * t_meet) + miss
        if np.hypot(*start) >= MIN_START_DISTANCE:
            vessels.append(Vessel(start, course, speed))
    steps = int(3 * dist / dynamics.OWN_SPEED) + 300
    return Scenario(Vessel(np.zeros(2), heading, dynamics.OWN_SPEED, dest), vessels, steps, None, 0.0,
                    name=f"encounter-{n}", source="<random>")


def encounter_sampler(n_vessels: int | None = None, max_vessels: int = 3) -> Sampler:
    """A sampler of :func:`encounter` scenarios with ``n_vessels`` ships (None: 0 to ``max_vessels``)."""
    return lambda rng: encounter(rng, n_vessels, max_vessels)


def encounter_parameters() -> dict:
    """The constants of :func:`encounter`, for the parameters of an artifact trained on encounters."""
    return {"destination_range_m": DESTINATION_RANGE, "other_speed_range_mps": OTHER_SPEED_RANGE,
            "meeting_fraction": MEETING_FRACTION, "meeting_spread_m": MEETING_SPREAD,
            "min_start_distance_m": MIN_START_DISTANCE, "turn_rate_guess_deg_s": TURN_RATE_GUESS,
            "own_speed_mps": dynamics.OWN_SPEED}


@dataclass
class ChannelSituations:
    """Starting situations in the channel taken from the school's runs (a scenario sampler).

    One situation per run and start second: the own ship where the student's was, on its
    heading, bound for the student's position 2-5 km further along the run's track (by the
    channel's centreline route when ``centreline`` is given); the other
    ships where the run's traffic was at that second, on their courses and speeds, which they keep.
    """

    runs: list
    """The :class:`shipstudy.demos.logs.Run` s drawn from."""
    channel: np.ndarray
    """Channel polygon ``(m, 2)`` [m], e.g. ``shipstudy.sim.maps.channel_polygon("eurogeul")``."""
    distance_range: tuple[float, float] = DESTINATION_RANGE
    """The destination lies this far ahead along the run's track [m]."""
    step_factor: float = 3.0
    """Step limit as a multiple of the straight-line time to the destination (plus 300 s)."""
    description: dict = field(default_factory=dict)
    """What the runs are (dataset, run ids), for an artifact's parameters."""
    centreline: tuple[np.ndarray, np.ndarray] | None = None
    """West and east centres of the channel (``shipstudy.sim.maps.centreline``): the own ship then
    sails the centreline route to its destination (:func:`shipstudy.sim.routes.centreline_route`);
    None: the destination alone."""

    @property
    def max_vessels(self) -> int:
        return max(r.others_pos.shape[1] for r in self.runs)

    def parameters(self) -> dict:
        return {"distance_range_m": self.distance_range, "step_factor": self.step_factor,
                "own_speed_mps": dynamics.OWN_SPEED, **self.description}

    def __call__(self, rng: np.random.Generator) -> Scenario:
        run = self.runs[int(rng.integers(len(self.runs)))]
        pos = run.own_pos
        along = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pos, axis=0).T))])
        starts = np.flatnonzero(along[-1] - along >= self.distance_range[0])
        t0 = int(starts[rng.integers(len(starts))]) if len(starts) else 0
        t1 = min(int(np.searchsorted(along, along[t0] + rng.uniform(*self.distance_range))), len(pos) - 1)
        others = [Vessel(run.others_pos[t0, j].copy(), float(run.others_course[t0, j]),
                         float(run.others_speed[t0, j])) for j in range(run.others_pos.shape[1])]
        steps = int(self.step_factor * np.hypot(*(pos[t1] - pos[t0])) / dynamics.OWN_SPEED) + 300
        agent = Vessel(pos[t0].copy(), float(run.own["heading_deg"].iloc[t0]), dynamics.OWN_SPEED, pos[t1].copy())
        route = None if self.centreline is None else routes.centreline_route(*self.centreline, pos[t0], pos[t1])
        return Scenario(agent, others, steps, self.channel, 0.0, route=route, name=f"channel-{run.run_id}",
                        source=run.run_id)


def mixture_sampler(samplers: list[tuple[float, Sampler]]) -> Sampler:
    """A sampler drawing from one of ``samplers`` with the given weights, per episode."""
    weights = np.array([w for w, _ in samplers], float)
    weights /= weights.sum()
    return lambda rng: samplers[int(rng.choice(len(samplers), p=weights))][1](rng)
