"""The random situations the transition matrix is estimated from: the sampling design (thesis §4.2.4).

The thesis placed the own ship at the centre of a 10 km square at 9.26 m/s with a random
destination, heading and rudder, and three other ships at 6.0 m/s converging on the destination.
:class:`SamplingDesign` states that design and a stratified variant of it; :func:`draw_situations`
draws ``n`` situations and actions, and :func:`block_situations` the reproducible block ``b`` of
a seed. :mod:`shipstudy.mdp.transitions` steps and counts them.

The **decision interval** (``SamplingDesign.step_seconds``, :func:`at_interval`) is how long an
action's rudder is held before the next state is read: 1 s, the thesis's MDP, by default. The
situations do not depend on it: the same seed and block give the same situations and actions at
every interval (common random numbers), so matrices at different intervals differ only by the
time the ships are stepped.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, fields, replace

import numpy as np

from shipstudy import errors, states
from shipstudy.errors import InputError
from shipstudy.geo import bearing, wrap_heading
from shipstudy.sim import dynamics, world as W

HALF_WIDTH = 5000.0
"""Half the side of the sampling square [m]; the own ship sits at its centre."""
N_SHIPS = 3
"""Other ships in each sampled situation."""
MIN_DEST_DISTANCE = 2000.0
"""Smallest distance from the own ship to its destination [m] (as ``scenario.random_encounter``)."""
BLOCK_SIZE = 16_384
"""Samples per random-number block; a block's numbers depend only on (seed, block index)."""
SEED_STREAM = 4
"""This stage's key in the seeds derived from the study's seed (``SeedSequence`` spawn key)."""


@dataclass(frozen=True)
class SamplingDesign:
    """How the starting situations are drawn. The default is the thesis's plain design.

    A different starting distribution changes ``P[s, a, :]`` only through the distribution of
    the situations *within* the windows of ``s``: ``P`` is the average of the one-step outcome
    over that within-state distribution. Any reweighting that depends on the state ``s`` alone
    leaves the within-state distribution, and so ``P``, unchanged. Both knobs below are of that
    kind, so the stratified design estimates the same ``P`` as the plain one, with more samples
    where the plain one has few (:func:`shipstudy.mdp.coverage.row_differences` checks it).
    Placing ships on purpose (say, on collision courses) would not be: it changes which
    encounters fill a D_CPA window.
    """

    name: str = "plain"
    """Name of the design, used in artifact names."""
    stratify_destination: bool = False
    """Draw the destination-angle window uniformly (7 windows), then the angle uniformly inside
    it, and set the heading from it; the plain heading is uniform, which gives the angle a
    uniform distribution too, but puts 36 % of samples in each of the two outer windows and
    3 % in the centre one. The within-window distribution is uniform either way."""
    keep_rate: float = 1.0
    """State-based thinning: a sample in state ``s`` is kept with probability
    ``min(1, tau / p(s))``, ``p`` the state distribution of a pilot run, ``tau`` set so that
    this share of samples is kept; the frequent states are thinned, the rare ones all kept.
    1 = no thinning. The budget counts kept samples; the candidates cost about half a sample."""
    pilot_samples: int = 200_000
    """Samples of the pilot run that estimates ``p`` for the thinning."""
    step_seconds: int = 1
    """Decision interval [s]: the action moves the rudder window once, then the rudder is held
    for ``step_seconds`` one-second steps of :func:`shipstudy.sim.world.step` (the other ships
    keep steering at the destination, and stop on it); ``s'`` is the state after the last step.
    1 is the thesis's MDP, where almost no action changes a window other than the rudder's; a
    longer interval lets the turn show in the destination angle and the D_CPA. It does not change
    the situations drawn, nor the thinning, which depends on the first state only."""

    def __post_init__(self):
        seconds = whole_seconds(self.step_seconds, f"sampling design {self.name!r}: ")
        object.__setattr__(self, "step_seconds", seconds)  # a plain int in artifact params


def whole_seconds(step_seconds, where: str = "") -> int:
    """A decision interval as an int >= 1 [s], or an :class:`~shipstudy.errors.InputError`
    naming ``step_seconds`` (prefixed by ``where``)."""
    return errors.whole_seconds(step_seconds, f"{where}step_seconds")


DESIGNS = {
    "plain": SamplingDesign(),
    "stratified": SamplingDesign("stratified", stratify_destination=True, keep_rate=0.25),
}
"""The designs compared by the audit (:mod:`shipstudy.mdp.coverage`): the thesis's, and one
stratified towards rare states."""


_INTERVAL_NAME = re.compile(r"^(?P<base>.+)-(?P<seconds>[0-9]+)s$")
"""A design at a decision interval, by name: ``BASE-Ns`` (see :func:`at_interval`)."""


def as_design(design: str | SamplingDesign) -> SamplingDesign:
    """The design named, or ``design`` itself if it is one.

    A name is a key of :data:`DESIGNS` (``"plain"``), or such a key at a decision interval of
    ``N`` seconds, ``"plain-5s"`` (:func:`at_interval`).
    """
    if isinstance(design, SamplingDesign):
        return design
    if isinstance(design, str) and design in DESIGNS:
        return DESIGNS[design]
    match = _INTERVAL_NAME.match(design) if isinstance(design, str) else None
    if match and match["base"] in DESIGNS:
        return at_interval(DESIGNS[match["base"]], int(match["seconds"]))
    raise InputError(f"unknown sampling design {design!r}: choose one of {sorted(DESIGNS)}, "
                     "or one of them at N seconds, NAME-Ns")


def at_interval(design: str | SamplingDesign, seconds: int) -> SamplingDesign:
    """The design at a decision interval of ``seconds`` [s] (``SamplingDesign.step_seconds``).

    Named ``f"{name}-{seconds}s"`` when ``seconds > 1`` (the name is used in artifact names);
    a 1-second design is returned unchanged at 1 s. A design already at another interval is
    first taken back to its 1-second name.

    Args:
        design: a design or its name (:func:`as_design`).
        seconds: whole seconds >= 1.

    Returns:
        The :class:`SamplingDesign`, equal to ``design`` but for its name and ``step_seconds``.
    """
    design, seconds = as_design(design), whole_seconds(seconds)
    if seconds == design.step_seconds:
        return design
    base = design.name.removesuffix(f"-{design.step_seconds}s") if design.step_seconds > 1 else design.name
    return replace(design, name=f"{base}-{seconds}s" if seconds != 1 else base, step_seconds=seconds)


# ---------------------------------------------------------------------------------------------
# Situations
# ---------------------------------------------------------------------------------------------


@dataclass
class Situations:
    """``n`` sampled situations and actions. The own ship is at the origin at 9.26 m/s; the other
    ships at 6.0 m/s steer at the own ship's destination."""

    heading: np.ndarray
    """Own headings ``(n,)`` [deg clockwise from north]."""
    yaw_rate: np.ndarray
    """Own yaw rates ``(n,)`` [deg/s, positive turning to starboard]."""
    rudder_index: np.ndarray
    """Own rudder windows ``(n,)`` int in 0..6 (values :data:`shipstudy.states.RUDDER_VALUES`)."""
    action: np.ndarray
    """Actions ``(n,)`` int: 0 port, 1 keep, 2 starboard."""
    destination: np.ndarray
    """Own destinations ``(n, 2)`` [m]."""
    others_pos: np.ndarray
    """Other ships' positions ``(n, N_SHIPS, 2)`` [m]."""
    u: np.ndarray
    """Uniform draws in [0, 1) ``(n,)`` for the state-based thinning (unused without)."""

    def __len__(self) -> int:
        return self.heading.shape[0]

    def take(self, index) -> "Situations":
        """The situations at ``index`` (int array or slice)."""
        return Situations(**{f.name: getattr(self, f.name)[index] for f in fields(self)})

    @staticmethod
    def concatenate(parts: list["Situations"]) -> "Situations":
        return Situations(**{f.name: np.concatenate([getattr(p, f.name) for p in parts])
                             for f in fields(Situations)})

    def to_world(self) -> W.World:
        """The situations as a foundation :class:`~shipstudy.sim.world.World` of ``n`` situations."""
        n = len(self)
        delta = self.destination[:, None, :] - self.others_pos
        return W.make_world(
            np.zeros((n, 2)), self.heading, dynamics.OWN_SPEED, self.destination,
            others_pos=self.others_pos, others_heading=bearing(delta[..., 0], delta[..., 1]),
            others_speed=dynamics.OTHER_SPEED,
            others_dest=np.broadcast_to(self.destination[:, None, :], self.others_pos.shape),
            own_rudder=states.RUDDER_VALUES[self.rudder_index], own_yaw_rate=self.yaw_rate)

    def next_rudder(self) -> np.ndarray:
        """Rudder angle ``(n,)`` [deg] held over the step: the window the action moves to."""
        return states.RUDDER_VALUES[states.next_rudder_index(self.rudder_index, self.action)]


def make_situations(heading, yaw_rate, rudder_index, action, destination, others_pos,
                    u=None) -> Situations:
    """Situations from plain values (scalars or lists for one situation, arrays for several).

    Args: as the fields of :class:`Situations`; ``u`` defaults to 0 (kept by any thinning).
    """
    heading = np.atleast_1d(np.asarray(heading, float))
    n = heading.shape[0]
    return Situations(heading, np.broadcast_to(np.asarray(yaw_rate, float), (n,)).copy(),
                      np.broadcast_to(np.asarray(rudder_index, int), (n,)).copy(),
                      np.broadcast_to(np.asarray(action, int), (n,)).copy(),
                      np.asarray(destination, float).reshape(n, 2),
                      np.asarray(others_pos, float).reshape(n, N_SHIPS, 2),
                      np.zeros(n) if u is None else np.broadcast_to(np.asarray(u, float), (n,)).copy())


def _draw_destinations(rng: np.random.Generator, n: int) -> np.ndarray:
    """Destinations ``(n, 2)`` uniform in the square, at least MIN_DEST_DISTANCE away (rejection)."""
    dest = rng.uniform(-HALF_WIDTH, HALF_WIDTH, (n, 2))
    redo = np.flatnonzero(np.hypot(dest[:, 0], dest[:, 1]) < MIN_DEST_DISTANCE)
    while redo.size:
        dest[redo] = rng.uniform(-HALF_WIDTH, HALF_WIDTH, (redo.size, 2))
        redo = redo[np.hypot(dest[redo, 0], dest[redo, 1]) < MIN_DEST_DISTANCE]
    return dest


def _stratified_headings(rng: np.random.Generator, destination: np.ndarray) -> np.ndarray:
    """Headings ``(n,)`` whose destination angle has a uniformly drawn window, uniform inside it."""
    values = states.DEST_ANGLE_VALUES
    centre = len(values) // 2
    half = values[centre:]
    bounds = np.concatenate([[0.0], (half[1:] + half[:-1]) / 2.0, [180.0]])  # of |angle|
    window = rng.integers(0, len(values), destination.shape[0])
    k = np.abs(window - centre)
    magnitude = rng.uniform(bounds[k], bounds[k + 1])
    angle = np.where(window == centre, rng.uniform(-bounds[1], bounds[1], window.size),
                     np.sign(window - centre) * magnitude)
    return wrap_heading(bearing(destination[:, 0], destination[:, 1]) - angle)


def draw_situations(rng: np.random.Generator, n: int,
                    design: str | SamplingDesign = "plain") -> Situations:
    """``n`` random situations and actions of a sampling design, drawn in a fixed order from ``rng``."""
    design = as_design(design)
    destination = _draw_destinations(rng, n)
    heading = (_stratified_headings(rng, destination) if design.stratify_destination
               else rng.uniform(0.0, 360.0, n))
    rudder_index = rng.integers(0, len(states.RUDDER_VALUES), n)
    yaw_rate = dynamics.NOMOTO_K * states.RUDDER_VALUES[rudder_index] * rng.uniform(0.0, 1.0, n)
    action = rng.integers(0, states.N_ACTIONS, n)
    others_pos = rng.uniform(-HALF_WIDTH, HALF_WIDTH, (n, N_SHIPS, 2))
    return Situations(heading, yaw_rate, rudder_index, action, destination, others_pos,
                      rng.uniform(0.0, 1.0, n))


def block_rng(seed: int, block: int, stream: int = SEED_STREAM) -> np.random.Generator:
    """The random generator of sample block ``block``: depends only on ``(seed, stream, block)``."""
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(stream, block)))


def block_situations(seed: int, block: int, design: str | SamplingDesign = "plain",
                     stream: int = SEED_STREAM) -> Situations:
    """The :data:`BLOCK_SIZE` situations of one block."""
    return draw_situations(block_rng(seed, block, stream), BLOCK_SIZE, design)


def sample_situations(n_samples: int, seed: int, design: str | SamplingDesign = "plain",
                      first: int = 0) -> Situations:
    """Samples ``first .. first + n_samples - 1`` of a seed's sequence, whatever blocks they span."""
    b0, b1 = first // BLOCK_SIZE, -(-(first + n_samples) // BLOCK_SIZE)
    sits = Situations.concatenate([block_situations(seed, b, design) for b in range(b0, b1)])
    start = first - b0 * BLOCK_SIZE
    return sits.take(slice(start, start + n_samples))
