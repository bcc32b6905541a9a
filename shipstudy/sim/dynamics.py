"""Ship dynamics: a first-order Nomoto steering model for the own ship, straight lines for the others.

Own ship (the study's stand-in for the thesis's "Simple Ship Sim", §3.2.1, whose ship physics the
thesis does not give): constant speed, heading driven by the rudder
through the first-order Nomoto model

    T * dr/dt + r = K * delta,        dpsi/dt = r,

with ``psi`` the heading [deg], ``r`` the yaw rate [deg/s], ``delta`` the rudder angle [deg,
positive to starboard], ``K`` the rudder gain [1/s] and ``T`` the time constant [s]. With the
rudder held over a step of ``dt`` seconds the model is integrated exactly (zero-order hold):

    r(t+dt)   = K*delta + (r - K*delta) * exp(-dt/T)
    psi(t+dt) = psi + K*delta*dt + (r - K*delta) * T * (1 - exp(-dt/T)).

The position moves at the ship's speed along the mean of the step's start and end headings.
Other ships keep their course and speed; a ship given a destination steers straight at it and
stops on arrival.
"""

from __future__ import annotations

import numpy as np

NOMOTO_K = 0.05
"""Nomoto rudder gain K [1/s]: steady yaw rate [deg/s] per degree of rudder. With T, a medium
merchant ship of about 150 m at 18 kn (K' = K L / U ~ 0.8, T' = T U / L ~ 1.9): 27 deg of rudder
gives 1.35 deg/s, a turning radius of about 390 m at 9.26 m/s."""
NOMOTO_T = 30.0
"""Nomoto time constant T [s]."""
DT = 1.0
"""Simulator time step [s]: the thesis's logging interval and simulator step (§3.1.1, §3.2.1)."""
OWN_SPEED = 9.26
"""Default own-ship speed [m/s] (18 kn): the thesis's fixed speed, the experts' average (§3.3.1, §4.2.4)."""
OTHER_SPEED = 6.0
"""Default speed of other ships in the transition sampling [m/s] (the thesis's, §4.2.4)."""
RUDDER_LIMIT = 35.0
"""Largest rudder angle the dynamics accept [deg]; the school's students steer within it."""
COLLISION_DISTANCE = 150.0
"""Two ships whose centres are closer than this have collided [m] (about one ship length)."""
ARRIVAL_RADIUS = 250.0
"""The own ship has arrived when its centre is this close to the destination [m]."""


def nomoto_step(heading, yaw_rate, rudder, dt=DT, K=NOMOTO_K, T=NOMOTO_T):
    """Exact one-step integration of the first-order Nomoto model with the rudder held.

    Args:
        heading: heading [deg]; yaw_rate: [deg/s]; rudder: [deg, positive to starboard].
        dt: step [s]; K: gain [1/s]; T: time constant [s].

    Returns:
        ``(heading, yaw_rate)`` after the step; heading unwrapped (not reduced mod 360).
    """
    rudder = np.clip(np.asarray(rudder, float), -RUDDER_LIMIT, RUDDER_LIMIT)
    steady = K * rudder
    decay = np.exp(-dt / T)
    excess = np.asarray(yaw_rate, float) - steady
    new_heading = np.asarray(heading, float) + steady * dt + excess * T * (1.0 - decay)
    return new_heading, steady + excess * decay


def nomoto_heading_closed_form(t, heading0, yaw_rate0, rudder, K=NOMOTO_K, T=NOMOTO_T):
    """Heading [deg] at time ``t`` [s] under a constant rudder, from the model's analytic solution."""
    steady = K * rudder
    return heading0 + steady * t + (yaw_rate0 - steady) * T * (1.0 - np.exp(-np.asarray(t, float) / T))


def advance(pos, heading_start, heading_end, speed, dt=DT) -> np.ndarray:
    """Position ``(..., 2)`` [m] after ``dt`` at ``speed`` along the mean of two headings [deg]."""
    mean = np.radians((np.asarray(heading_start, float) + np.asarray(heading_end, float)) / 2.0)
    step = np.asarray(speed, float) * dt
    return np.asarray(pos, float) + np.stack([step * np.sin(mean), step * np.cos(mean)], axis=-1)
