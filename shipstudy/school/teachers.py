"""The teachers: two graders who mark each run 0-10 from what they can see (thesis §3.1.1-§3.1.2).

In the thesis two teachers of Aboa Mare graded every simulator run (§3.1.1); the runs whose mean
grade was at least 7 became the expert demonstrations (68 of 135, §3.1.2). The thesis does not
say what the teachers marked. Here a teacher sees the recorded
run, not the student's intent, and marks it down from 10 for (largest loss in brackets):

* collisions: other ships that came within 150 m, each once (4 marks each, two counted);
* a close pass: the closest approach below :data:`CLOSE_PASS_M`, linearly (3);
* time at close range: seconds with a ship nearer than :data:`CLOSE_RANGE_M` (2);
* channel keeping: seconds outside the channel (3);
* path efficiency: straight distance over sailed distance (2);
* rudder smoothness: the mean rudder rate [deg/s] (1.5).

Each teacher adds a personal bias and noise to that common mark, and rounds to half points.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shipstudy.geo import points_in_polygon
from shipstudy.sim.dynamics import COLLISION_DISTANCE

CLOSE_PASS_M = 450.0
"""A closest approach below this costs marks, up to 3 at the collision distance [m]."""
CLOSE_RANGE_M = 300.0
"""Ships nearer than this are at close range [m]."""
CLOSE_TIME_S = 120.0
"""Each this many seconds at close range cost one mark [s]."""
OUTSIDE_TIME_S = 60.0
"""Each this many seconds outside the channel cost one mark [s]."""
EFFICIENCY_WEIGHT = 25.0
"""Marks lost per unit of path inefficiency ``1 - efficiency``."""
RUDDER_RATE_SCALE = 0.3
"""A mean rudder rate [deg/s] costing one mark."""


@dataclass
class RunMetrics:
    """What a teacher sees in one run."""

    collisions: int
    """Other ships that came within the collision distance (150 m)."""
    min_distance_m: float
    """Closest approach to any ship [m]."""
    close_time_s: float
    """Time with a ship within :data:`CLOSE_RANGE_M` [s]."""
    outside_s: float
    """Time outside the channel [s]."""
    path_efficiency: float
    """Straight start-end distance over the sailed distance, in (0, 1]."""
    rudder_rate: float
    """Mean absolute rudder rate [deg/s]."""


def run_metrics(own_pos: np.ndarray, rudder: np.ndarray, others_pos: np.ndarray,
                channel: np.ndarray | None) -> RunMetrics:
    """The measures of one run recorded once per second.

    Args:
        own_pos: ``(T, 2)`` own positions [m]; rudder: ``(T,)`` [deg].
        others_pos: ``(T, n, 2)`` other ships' positions [m].
        channel: channel polygon ``(m, 2)`` [m] or None.
    """
    dist = np.hypot(*np.moveaxis(others_pos - own_pos[:, None, :], -1, 0))  # (T, n)
    nearest = dist.min(axis=1) if dist.shape[1] else np.full(len(own_pos), np.inf)
    steps = np.hypot(*np.diff(own_pos, axis=0).T)
    straight = np.hypot(*(own_pos[-1] - own_pos[0]))
    outside = 0 if channel is None else int((~points_in_polygon(own_pos, channel)).sum())
    return RunMetrics(
        collisions=int((dist < COLLISION_DISTANCE).any(axis=0).sum()),
        min_distance_m=float(nearest.min()),
        close_time_s=float((nearest < CLOSE_RANGE_M).sum()),
        outside_s=float(outside),
        path_efficiency=float(straight / steps.sum()) if steps.sum() > 0 else 1.0,
        rudder_rate=float(np.abs(np.diff(rudder)).mean()) if len(rudder) > 1 else 0.0,
    )


def mark(m: RunMetrics) -> float:
    """The common mark 0-10 of a run before the teachers' own bias and noise."""
    close = np.clip((CLOSE_PASS_M - m.min_distance_m) / (CLOSE_PASS_M - COLLISION_DISTANCE), 0.0, 1.0)
    lost = (4.0 * min(m.collisions, 2)
            + 3.0 * close
            + min(m.close_time_s / CLOSE_TIME_S, 2.0)
            + min(m.outside_s / OUTSIDE_TIME_S, 3.0)
            + min(EFFICIENCY_WEIGHT * (1.0 - m.path_efficiency), 2.0)
            + min(m.rudder_rate / RUDDER_RATE_SCALE, 1.5))
    return float(np.clip(10.0 - lost, 0.0, 10.0))


@dataclass(frozen=True)
class Teacher:
    """A grader: personal bias and noise on the common mark."""

    bias: float
    """Added to every mark [grade points]."""
    noise: float
    """Standard deviation of the grader's scatter [grade points]."""


def sample_teachers(rng: np.random.Generator, n: int = 2) -> list[Teacher]:
    """``n`` teachers with biases ~ N(0, 0.4) and noise 0.3-0.7 grade points."""
    return [Teacher(float(rng.normal(0.0, 0.4)), float(rng.uniform(0.3, 0.7))) for _ in range(n)]


def grades(marks: np.ndarray, teachers: list[Teacher], rng: np.random.Generator) -> np.ndarray:
    """Grades ``(n_runs, n_teachers)`` in 0-10, rounded to half points, from marks ``(n_runs,)``."""
    bias = np.array([t.bias for t in teachers])
    noise = np.array([t.noise for t in teachers])
    scatter = rng.standard_normal((len(marks), len(teachers)))
    raw = np.asarray(marks, float)[:, None] + bias + noise * scatter
    return np.clip(np.round(raw * 2.0) / 2.0, 0.0, 10.0)
