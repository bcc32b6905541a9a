"""The transition matrix ``P[s, a, s']`` from random one-second simulator steps, and how reliable it is.

Thesis §4.2.4. The thesis estimated the probability of moving from state ``s`` to state ``s'``
under action ``a`` by counting tens of millions of random one-second steps of the simulator,
and noted that rarely visited states get unreliable probabilities. This module does the same
sampling as one compiled, batched computation (:mod:`shipstudy.mdp.kernel`), keeps a slow per-sample
reference built from the foundation's :class:`~shipstudy.sim.world.World`, and audits coverage.

**Sampling design** (one sample = one situation, one action, one step):

* the own ship at the centre of a 10 km square, at 9.26 m/s, on a heading uniform in [0, 360);
* its destination uniform in the square, at least 2 km away (as
  :func:`shipstudy.sim.scenario.random_encounter`);
* its rudder on one of the 7 rudder windows, uniformly. The Nomoto model has a yaw-rate state
  that the discrete state does not hold; the rule here: the yaw rate is the rudder's steady rate
  ``K * rudder`` times a factor uniform in [0, 1), i.e. the ship is somewhere in its turn-up;
* three ships uniform in the square at 6.0 m/s, each steering straight at the own ship's
  destination (so encounters happen on the way);
* an action uniform in {port, keep, starboard}: the rudder moves one window
  (:func:`shipstudy.states.next_rudder_index`) and is held for one step of
  :func:`shipstudy.sim.world.step`;
* ``s`` and ``s'`` are the states (:func:`shipstudy.states.encode_many`) of the four features
  (:func:`shipstudy.features.observe`) before and after the step.

``P[s, a, :]`` is the count of each ``s'`` divided by the count of ``(s, a)``. The axis order is
the project's (see :mod:`shipstudy.mdp.solvers`). A pair ``(s, a)`` never sampled gets the
**rudder-shift rule**: it moves with certainty to ``s`` with the rudder window moved by ``a``
(:func:`fallback_next_state`), the physically plain guess, since in one second only the rudder
window changes in most samples.

**Reproducibility**: samples come in fixed blocks of :data:`BLOCK_SIZE`; block ``b`` draws from
``np.random.SeedSequence(seed, spawn_key=(SEED_STREAM, b))``, and counts are integer sums. The
counts therefore do not depend on the chunk size or the number of threads, and the samples of a
smaller budget are the first ones of a larger budget.

**Coverage** (the thesis's third difficulty): :func:`coverage` and :func:`state_table` count
samples per state and per pair against :data:`RELIABLE_SAMPLES`; :data:`DESIGNS` holds the plain
design and a stratified one that raises the coverage of rare states without biasing ``P``
(see :class:`SamplingDesign`).
"""

from __future__ import annotations

import os
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass, fields

import numpy as np
import pandas as pd

from shipstudy import artifacts, config, states
from shipstudy.errors import InputError
from shipstudy.geo import bearing, wrap_heading
from shipstudy.sim import dynamics, scenario, world as W

HALF_WIDTH = 5000.0
"""Half the side of the sampling square [m]; the own ship sits at its centre."""
N_SHIPS = 3
"""Other ships in each sampled situation."""
MIN_DEST_DISTANCE = 2000.0
"""Smallest distance from the own ship to its destination [m] (as ``scenario.random_encounter``)."""
BLOCK_SIZE = 16_384
"""Samples per random-number block; a block's numbers depend only on (seed, block index)."""
CHUNK_SIZE = 1 << 19
"""Default samples per batched kernel call (bounds memory: about 100 B per sample)."""
SEED_STREAM = 4
"""This stage's key in the seeds derived from the study's seed (``SeedSequence`` spawn key)."""
RELIABLE_SAMPLES = 30
"""Samples a pair ``(s, a)`` needs for its row to count as reliable. With ``n`` samples each
probability of the row has a standard error of at most ``0.5 / sqrt(n)``: 0.09 at 30."""
PILOT_STREAM = 1004
"""Spawn key of the pilot run that sets the thinning of the stratified design (see
:func:`acceptance_table`), kept apart from the samples that are counted."""
SAMPLER_VERSION = 1
"""Bumped whenever the sampling changes, so that stored matrices are rebuilt."""
UNSAMPLED_RULE = "rudder-shift"
"""Name of the rule for never-sampled pairs (recorded with the artifact)."""


@dataclass(frozen=True)
class SamplingDesign:
    """How the starting situations are drawn. The default is the thesis's plain design.

    A different starting distribution changes ``P[s, a, :]`` only through the distribution of
    the situations *within* the windows of ``s``: ``P`` is the average of the one-step outcome
    over that within-state distribution. Any reweighting that depends on the state ``s`` alone
    leaves the within-state distribution, and so ``P``, unchanged. Both knobs below are of that
    kind, so the stratified design estimates the same ``P`` as the plain one, with more samples
    where the plain one has few (:func:`row_differences` checks it). Placing ships on purpose
    (say, on collision courses) would not be: it changes which encounters fill a D_CPA window.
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


DESIGNS = {
    "plain": SamplingDesign(),
    "stratified": SamplingDesign("stratified", stratify_destination=True, keep_rate=0.25),
}
"""The designs compared by the audit: the thesis's, and one stratified towards rare states."""


def _design(design: str | SamplingDesign) -> SamplingDesign:
    if isinstance(design, SamplingDesign):
        return design
    try:
        return DESIGNS[design]
    except KeyError:
        raise InputError(f"unknown sampling design {design!r}: choose one of {sorted(DESIGNS)}") from None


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
    design = _design(design)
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


# ---------------------------------------------------------------------------------------------
# One step: fast kernel and per-sample reference
# ---------------------------------------------------------------------------------------------


def transition_states(sits: Situations, n_workers: int | None = None,
                      with_features: bool = False, accept: np.ndarray | None = None):
    """States before and after one step of every situation, by the compiled kernel.

    Args:
        sits: the situations and actions.
        n_workers: threads (default: all cores numba sees).
        with_features: also return the continuous features.
        accept: ``(n_states,)`` keep probabilities of the thinning (:func:`acceptance_table`);
            None keeps every sample.

    Returns:
        ``(s, s_next)``, each ``(n,)`` int32, ``s_next`` -1 where thinned out; with
        ``with_features`` also ``(n, 2, 4)`` features before/after in the order of
        :func:`shipstudy.features.observe`.
    """
    import numba

    from shipstudy.mdp import kernel as _fast

    n = len(sits)
    workers = min(n_workers or numba.config.NUMBA_NUM_THREADS, numba.config.NUMBA_NUM_THREADS)
    out = (np.empty(n, np.int32), np.empty(n, np.int32), np.empty((n if with_features else 0, 2, 4)))
    sit = (np.ascontiguousarray(sits.heading, float), np.ascontiguousarray(sits.yaw_rate, float),
           np.ascontiguousarray(sits.rudder_index, np.int64),
           np.ascontiguousarray(sits.action, np.int64),
           np.ascontiguousarray(sits.destination, float),
           np.ascontiguousarray(sits.others_pos, float), np.ascontiguousarray(sits.u, float))
    accept = np.ones(states.N_STATES) if accept is None else np.asarray(accept, float)
    previous = numba.get_num_threads()
    numba.set_num_threads(workers)
    try:
        _fast.transition_kernel(sit, accept, dynamics.OWN_SPEED, dynamics.OTHER_SPEED, out,
                                max(1, min(n, 8 * workers)))
    finally:
        numba.set_num_threads(previous)
    return out if with_features else out[:2]


def reference_states(sits: Situations) -> tuple[np.ndarray, np.ndarray]:
    """:func:`transition_states` without thinning, one situation at a time with the foundation (slow).

    Each situation becomes a :class:`~shipstudy.sim.world.World` of one; its state is read with
    :func:`shipstudy.sim.world.observe`, it is stepped with :func:`shipstudy.sim.world.step`.
    """
    s, s_next = np.empty(len(sits), np.int32), np.empty(len(sits), np.int32)
    for i in range(len(sits)):
        one = sits.take([i])
        world = one.to_world()
        s[i] = states.encode_observation(W.observe(world))[0]
        s_next[i] = states.encode_observation(W.observe(W.step(world, one.next_rudder())))[0]
    return s, s_next


def reference_situation(rng: np.random.Generator) -> Situations:
    """One situation of the plain design drawn the readable way, from the foundation's random encounter."""
    sc = scenario.random_encounter(rng, N_SHIPS, HALF_WIDTH)
    rudder_index = int(rng.integers(0, len(states.RUDDER_VALUES)))
    yaw_rate = dynamics.NOMOTO_K * states.RUDDER_VALUES[rudder_index] * rng.uniform(0.0, 1.0)
    return Situations(np.array([sc.agent.heading]), np.array([yaw_rate]), np.array([rudder_index]),
                      np.array([int(rng.integers(0, states.N_ACTIONS))]), sc.agent.destination[None],
                      np.array([[v.position for v in sc.vessels]]), np.zeros(1))


def reference_estimate(n_samples: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """The plain design estimated one sample at a time, readably (slow: about a thousand samples/s).

    Returns:
        ``(P, counts)`` as :func:`estimate` (its random numbers differ from :func:`estimate`'s).
    """
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(SEED_STREAM,)))
    counts = np.zeros((states.N_STATES, states.N_ACTIONS, states.N_STATES), np.int32)
    for _ in range(n_samples):
        one = reference_situation(rng)
        s, s_next = reference_states(one)
        counts[s[0], one.action[0], s_next[0]] += 1
    return transition_matrix(counts), counts


# ---------------------------------------------------------------------------------------------
# Counting and the matrix
# ---------------------------------------------------------------------------------------------


def acceptance_table(design: str | SamplingDesign, seed: int) -> np.ndarray:
    """Keep probability of each state under a design's thinning, ``(n_states,)`` (ones without).

    A pilot run of the design without thinning (its own random stream, :data:`PILOT_STREAM`)
    estimates the state distribution ``p``; ``accept = min(1, tau / p)`` with ``tau`` chosen so
    that the pilot would keep ``keep_rate`` of its samples; states the pilot never saw are kept.
    """
    design = _design(design)
    if design.keep_rate >= 1.0:
        return np.ones(states.N_STATES)
    pilot = SamplingDesign(design.name + "-pilot", design.stratify_destination)
    counts, _ = _count(design.pilot_samples, seed, pilot, stream=PILOT_STREAM, progress=False)
    p = counts.sum(axis=(1, 2)) / design.pilot_samples
    lo, hi = 0.0, float(p.max())
    for _ in range(60):  # bisection on tau: sum(min(p, tau)) = keep_rate
        tau = (lo + hi) / 2.0
        lo, hi = (tau, hi) if np.minimum(p, tau).sum() < design.keep_rate else (lo, tau)
    return np.where(p > 0, np.minimum(1.0, hi / np.maximum(p, 1e-300)), 1.0)


def _count(n_samples: int, seed: int, design: SamplingDesign, chunk_size: int = CHUNK_SIZE,
           n_workers: int | None = None, progress: bool = True, stream: int = SEED_STREAM,
           accept: np.ndarray | None = None) -> tuple[np.ndarray, int]:
    """Counts of the first ``n_samples`` kept samples, and how many candidates were drawn."""
    from tqdm.auto import tqdm

    from shipstudy.mdp import kernel as _fast

    flat = np.zeros(states.N_STATES * states.N_ACTIONS * states.N_STATES, np.int32)
    per_chunk = max(1, chunk_size // BLOCK_SIZE)
    rate = 1.0 if accept is None else design.keep_rate
    kept, block = 0, 0
    with ThreadPoolExecutor(max_workers=n_workers or os.cpu_count()) as pool, \
            tqdm(total=n_samples, unit="sample", unit_scale=True, disable=not progress,
                 desc=f"transitions ({design.name})") as bar:
        while kept < n_samples:
            need = -(-int((n_samples - kept) / rate * 1.05) // BLOCK_SIZE)  # a little spare
            blocks = range(block, block + min(per_chunk, max(need, 1)))
            block = blocks.stop
            sits = Situations.concatenate(
                list(pool.map(lambda b: block_situations(seed, b, design, stream), blocks)))
            s, s_next = transition_states(sits, n_workers, accept=accept)
            keep = np.flatnonzero(s_next >= 0)
            s_next[keep[n_samples - kept:]] = -1  # beyond the budget: the first ones count
            _fast.accumulate(flat, s, sits.action.astype(np.int32), s_next,
                             states.N_ACTIONS, states.N_STATES)
            bar.update(min(keep.size, n_samples - kept))
            kept += min(keep.size, n_samples - kept)
    return flat.reshape(states.N_STATES, states.N_ACTIONS, states.N_STATES), block * BLOCK_SIZE


def count_transitions(n_samples: int, seed: int, design: str | SamplingDesign = "plain",
                      chunk_size: int = CHUNK_SIZE, n_workers: int | None = None,
                      progress: bool = True) -> np.ndarray:
    """Counts of ``(s, a, s')`` over the first ``n_samples`` (kept) samples of a seed.

    Args:
        n_samples: samples (one-second steps) counted; with a thinning design, kept samples
            (about ``n_samples / keep_rate`` candidates are drawn).
        seed: the seed; each block's numbers come from ``(seed, block)`` (:func:`block_rng`).
        design: a name in :data:`DESIGNS` or a :class:`SamplingDesign`.
        chunk_size: samples per kernel call, rounded to whole blocks (memory, not results).
        n_workers: threads for drawing and for the kernel (default: all cores); not results.
        progress: show a tqdm bar.

    Returns:
        ``counts`` ``(n_states, n_actions, n_states)`` int32.
    """
    if not 0 <= n_samples < 2**31:
        raise ValueError(f"n_samples must be in [0, 2**31), got {n_samples}")
    design = _design(design)
    accept = acceptance_table(design, seed) if design.keep_rate < 1.0 else None
    return _count(n_samples, seed, design, chunk_size, n_workers, progress, accept=accept)[0]


def fallback_next_state() -> np.ndarray:
    """The rudder-shift rule: for each ``(s, a)``, ``s`` with its rudder window moved by ``a``.

    Returns:
        ``(n_states, n_actions)`` int next states.
    """
    w = states.window_indices(np.arange(states.N_STATES))  # (n_states, 4)
    out = np.empty((states.N_STATES, states.N_ACTIONS), int)
    for a in range(states.N_ACTIONS):
        moved = w.copy()
        moved[:, 0] = states.next_rudder_index(w[:, 0], a)
        out[:, a] = np.ravel_multi_index(tuple(moved.T), states.SHAPE)
    return out


def transition_matrix(counts: np.ndarray) -> np.ndarray:
    """``P[s, a, s']`` from counts; never-sampled pairs follow the rudder-shift rule.

    Args:
        counts: ``(n_states, n_actions, n_states)``.

    Returns:
        ``P`` of float64, same shape, every row summing to 1.
    """
    counts = np.asarray(counts)
    totals = counts.sum(axis=2, keepdims=True)
    P = counts / np.maximum(totals, 1)
    s, a = np.nonzero(totals[..., 0] == 0)
    P[s, a, fallback_next_state()[s, a]] = 1.0
    return P


def unsampled_pairs(counts: np.ndarray) -> np.ndarray:
    """The pairs ``(s, a)`` never sampled, ``(k, 2)`` int."""
    return np.argwhere(np.asarray(counts).sum(axis=2) == 0)


def estimate(n_samples: int, seed: int, design: str | SamplingDesign = "plain",
             chunk_size: int = CHUNK_SIZE, n_workers: int | None = None,
             progress: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Estimate ``P[s, a, s']`` from ``n_samples`` random one-second steps (thesis §4.2.4).

    Args: as :func:`count_transitions`.

    Returns:
        ``(P, counts)``: ``P`` float64 and ``counts`` int32, both ``(n_states, n_actions, n_states)``.
    """
    counts = count_transitions(n_samples, seed, design, chunk_size, n_workers, progress)
    return transition_matrix(counts), counts


# ---------------------------------------------------------------------------------------------
# The stored artifact
# ---------------------------------------------------------------------------------------------


def artifact_params(n_samples: int, seed: int, design: str | SamplingDesign = "plain") -> dict:
    """Everything that determines the counts (recorded beside the artifact)."""
    return {
        "stage": "transitions", "sampler_version": SAMPLER_VERSION, "n_samples": int(n_samples),
        "seed": int(seed), "design": asdict(_design(design)), "block_size": BLOCK_SIZE,
        "seed_stream": SEED_STREAM, "half_width_m": HALF_WIDTH, "n_ships": N_SHIPS,
        "min_dest_distance_m": MIN_DEST_DISTANCE, "own_speed_mps": dynamics.OWN_SPEED,
        "other_speed_mps": dynamics.OTHER_SPEED, "pilot_stream": PILOT_STREAM,
        "yaw_rate_rule": "K * rudder * U[0, 1)", "unsampled_rule": UNSAMPLED_RULE,
    }


def artifact_path(prof: config.Profile | None = None, design: str | SamplingDesign = "plain"):
    """Where the counts of a profile and design are stored (``data/interim/PROFILE/...``)."""
    return config.interim_path(f"transitions-{_design(design).name}.npz", prof)


def load_or_build(prof: config.Profile | None = None, design: str | SamplingDesign = "plain",
                  n_samples: int | None = None, verbose: bool = True):
    """The profile's transition matrix, estimated once and stored with its counts and parameters.

    Args:
        prof: the run profile (default ``config.profile()``); its ``n_transition_samples``
            (full: 20 million, quick: 1 million) and ``seed`` are used.
        design: sampling design (default the thesis's plain one).
        n_samples: overrides the profile's budget.
        verbose: say when it builds.

    Returns:
        ``(P, counts, record)``: ``P`` float64 and ``counts`` int32 of shape
        ``(n_states, n_actions, n_states)``; ``record`` has ``params`` and ``meta`` (seconds,
        samples per second, never-sampled pairs).
    """
    prof = prof or config.profile()
    n = prof.n_transition_samples if n_samples is None else int(n_samples)

    def build():
        import numba

        t0 = time.perf_counter()
        d = _design(design)
        accept = acceptance_table(d, prof.seed) if d.keep_rate < 1.0 else None
        counts, candidates = _count(n, prof.seed, d, progress=verbose, accept=accept)
        seconds = time.perf_counter() - t0
        flat = counts.reshape(-1)
        index = np.flatnonzero(flat).astype(np.int32)
        meta = {"seconds": seconds, "samples_per_second": n / max(seconds, 1e-9),
                "candidates": candidates, "threads": numba.get_num_threads(),
                "load_average_1min": os.getloadavg()[0],
                "n_unsampled_pairs": int(len(unsampled_pairs(counts))), "n_nonzero": int(index.size)}
        return {"count_index": index, "count_value": flat[index]}, meta

    arrays, record = artifacts.load_or_build(artifact_path(prof, design),
                                             artifact_params(n, prof.seed, design), build, verbose)
    counts = np.zeros(states.N_STATES * states.N_ACTIONS * states.N_STATES, np.int32)
    counts[arrays["count_index"]] = arrays["count_value"]
    counts = counts.reshape(states.N_STATES, states.N_ACTIONS, states.N_STATES)
    return transition_matrix(counts), counts, record


# ---------------------------------------------------------------------------------------------
# Coverage audit
# ---------------------------------------------------------------------------------------------


def expected_row_error(counts: np.ndarray) -> np.ndarray:
    """Expected total-variation error of each estimated row, ``(n_states, n_actions)``.

    From the normal approximation of the multinomial: ``E|p_hat - p| ~ sqrt(2 p (1 - p) / (pi n))``
    per entry, summed over ``s'`` and halved, with the estimate in place of ``p``. NaN for pairs
    never sampled. It is an optimistic figure for small ``n`` (unseen next states count zero).
    """
    counts = np.asarray(counts, float)
    n = counts.sum(axis=2)
    p = counts / np.maximum(n, 1)[..., None]
    err = 0.5 * np.sqrt(2.0 * p * (1.0 - p) / (np.pi * np.maximum(n, 1)[..., None])).sum(axis=2)
    return np.where(n > 0, err, np.nan)


def state_table(counts: np.ndarray, threshold: int = RELIABLE_SAMPLES) -> pd.DataFrame:
    """One row per state: its window values, samples per action, and whether its rows are reliable.

    Returns:
        DataFrame indexed by state with columns rudder, dest_angle, dcpa, max_dcpa_angle,
        samples, share, samples_port / samples_keep / samples_starboard, min_pair_samples,
        reliable (every action has at least ``threshold`` samples), worst_row_error
        (:func:`expected_row_error`, largest over the actions; inf if one was never sampled).
    """
    pair = np.asarray(counts).sum(axis=2)
    table = pd.DataFrame(states.decode_many(np.arange(states.N_STATES)), columns=states.FEATURE_NAMES)
    table.index.name = "state"
    table["samples"] = pair.sum(axis=1)
    table["share"] = table["samples"] / max(int(pair.sum()), 1)
    for a, name in enumerate(states.ACTION_NAMES):
        table[f"samples_{name}"] = pair[:, a]
    table["min_pair_samples"] = pair.min(axis=1)
    table["reliable"] = table["min_pair_samples"] >= threshold
    table["worst_row_error"] = np.where(pair > 0, expected_row_error(counts), np.inf).max(axis=1)
    return table


def rarest_states(counts: np.ndarray, k: int = 10, visited_only: bool = True) -> pd.DataFrame:
    """The ``k`` states with the fewest samples (by default among those sampled at least once)."""
    table = state_table(counts)
    if visited_only:
        table = table[table["samples"] > 0]
    return table.sort_values(["samples", "min_pair_samples"], kind="stable").head(k)


def coverage(counts: np.ndarray, threshold: int = RELIABLE_SAMPLES) -> dict:
    """Summary numbers of how well the samples cover the states and pairs.

    Returns:
        dict: samples, states_visited, states_below (states with fewer than ``threshold``
        samples), pairs_unsampled, pairs_below (pairs with fewer than ``threshold``),
        kl_to_uniform (KL divergence of the state distribution from uniform, nats),
        effective_states (``exp`` of its entropy), min_pair_samples, median_pair_samples,
        worst_row_error (largest :func:`expected_row_error` of a sampled pair).
    """
    pair = np.asarray(counts).sum(axis=2)
    per_state = pair.sum(axis=1)
    total = max(int(per_state.sum()), 1)
    q = per_state[per_state > 0] / total
    entropy = float(-(q * np.log(q)).sum())
    return {
        "samples": int(per_state.sum()),
        "states_visited": int((per_state > 0).sum()),
        "states_below": int((per_state < threshold).sum()),
        "pairs_unsampled": int((pair == 0).sum()),
        "pairs_below": int((pair < threshold).sum()),
        "kl_to_uniform": float(np.log(states.N_STATES) - entropy),
        "effective_states": float(np.exp(entropy)),
        "min_pair_samples": int(pair.min()),
        "median_pair_samples": float(np.median(pair)),
        "worst_row_error": float(np.nanmax(expected_row_error(counts), initial=0.0)),
    }


def pairs_below(counts_by_design: dict, thresholds=(30, 100, 300, 1000)) -> pd.DataFrame:
    """Number of (state, action) pairs with fewer samples than each threshold, one row per design."""
    return pd.DataFrame({name: {f"< {t}": int((counts.sum(axis=2) < t).sum()) for t in thresholds}
                         for name, counts in counts_by_design.items()}).T


def describe_transitions(sits: Situations) -> pd.DataFrame:
    """Features, windows and states before and after the step of a few situations, one row each."""
    s, s_next, feats = transition_states(sits, with_features=True)
    table = {}
    for when, k in (("before", 0), ("after", 1)):
        for j, name in enumerate(states.FEATURE_NAMES):
            table[f"{name} {when}"] = feats[:, k, j]
    table["action"] = [states.ACTION_NAMES[a] for a in sits.action]
    table["s"], table["s_next"] = s, s_next
    table["state before"] = [tuple(float(v) for v in states.decode(i)) for i in s]
    table["state after"] = [tuple(float(v) for v in states.decode(i)) for i in s_next]
    return pd.DataFrame(table)


def row_table(P: np.ndarray, counts: np.ndarray, state: int, action: int, k: int = 5) -> pd.DataFrame:
    """The ``k`` most likely next states of ``P[state, action, :]`` with their window values and counts."""
    order = np.argsort(-P[state, action], kind="stable")[:k]
    order = order[P[state, action, order] > 0]
    table = pd.DataFrame(states.decode_many(order), columns=states.FEATURE_NAMES, index=order)
    table.index.name = "next state"
    table["probability"] = P[state, action, order]
    table["samples"] = counts[state, action, order]
    return table


def coverage_table(counts_by_design: dict, records: dict | None = None,
                   threshold: int = RELIABLE_SAMPLES) -> pd.DataFrame:
    """The :func:`coverage` numbers of several estimates side by side, one row per design.

    Args:
        counts_by_design: design name -> counts.
        records: optional design name -> artifact record (adds the build's seconds and candidates).
    """
    rows = []
    for name, counts in counts_by_design.items():
        meta = (records or {}).get(name, {}).get("meta", {})
        rows.append({"design": name, **coverage(counts, threshold),
                     **{k: meta[k] for k in ("candidates", "seconds") if k in meta}})
    return pd.DataFrame(rows).set_index("design")


def feature_marginals(counts: np.ndarray) -> pd.DataFrame:
    """Share of samples in each window of each feature (long form: feature, value, share)."""
    per_state = np.asarray(counts).sum(axis=(1, 2)).reshape(states.SHAPE)
    total = max(per_state.sum(), 1)
    rows = []
    for k, (name, values) in enumerate(zip(states.FEATURE_NAMES, states.FEATURE_VALUES)):
        axes = tuple(j for j in range(4) if j != k)
        for v, share in zip(values, per_state.sum(axis=axes) / total):
            rows.append({"feature": name, "value": v, "share": share})
    return pd.DataFrame(rows)


def row_differences(counts_a: np.ndarray, counts_b: np.ndarray,
                    min_samples: int = 1000) -> pd.DataFrame:
    """How far two estimates' rows are apart, on pairs well sampled in both.

    For every pair with at least ``min_samples`` samples in both, the total-variation distance
    between the two rows, and the distance sampling noise alone would give (the two
    :func:`expected_row_error` figures, combined in quadrature).

    Returns:
        DataFrame indexed by (state, action) with n_a, n_b, tv, noise.
    """
    na, nb = np.asarray(counts_a).sum(axis=2), np.asarray(counts_b).sum(axis=2)
    s, a = np.nonzero((na >= min_samples) & (nb >= min_samples))
    pa = counts_a[s, a] / na[s, a][:, None]
    pb = counts_b[s, a] / nb[s, a][:, None]
    noise = np.hypot(expected_row_error(counts_a)[s, a], expected_row_error(counts_b)[s, a])
    return pd.DataFrame({"state": s, "action": a, "n_a": na[s, a], "n_b": nb[s, a],
                         "tv": 0.5 * np.abs(pa - pb).sum(axis=1), "noise": noise}
                        ).set_index(["state", "action"])


def compare_designs(n_samples: int, seed: int, designs=("plain", "stratified"),
                    threshold: int = RELIABLE_SAMPLES, progress: bool = True):
    """Coverage of several sampling designs at the same budget.

    Returns:
        ``(table, counts)``: a DataFrame with one row per design (the :func:`coverage` numbers,
        the candidates drawn and the seconds it took, pilot included) and a dict design name ->
        counts.
    """
    rows, all_counts = [], {}
    for design in designs:
        d = _design(design)
        t0 = time.perf_counter()
        accept = acceptance_table(d, seed) if d.keep_rate < 1.0 else None
        all_counts[d.name], candidates = _count(n_samples, seed, d, progress=progress,
                                                accept=accept)
        rows.append({"design": d.name, **coverage(all_counts[d.name], threshold),
                     "candidates": candidates, "seconds": time.perf_counter() - t0})
    return pd.DataFrame(rows).set_index("design"), all_counts


def homogeneity_test(counts_a: np.ndarray, counts_b: np.ndarray, min_samples: int = 100,
                     min_expected: float = 5.0) -> dict:
    """Chi-square test that two estimates have the same rows ``P[s, a, :]`` (e.g. two designs).

    For every pair with at least ``min_samples`` samples in both, the 2 x k contingency table of
    next states (next states with an expected count below ``min_expected`` in either estimate
    pooled into one column, dropped if still below); the statistics and degrees of freedom are
    summed over the pairs. The p-value uses the Wilson-Hilferty normal approximation of the
    chi-square distribution (good for the hundreds of degrees of freedom here).

    Returns:
        dict: pairs (tested), chi2, dof, z (standard normal score), p_value.
    """
    import math

    na, nb = counts_a.sum(axis=2), counts_b.sum(axis=2)
    chi2, dof, pairs = 0.0, 0, 0
    for s, a in zip(*np.nonzero((na >= min_samples) & (nb >= min_samples))):
        table = np.stack([counts_a[s, a], counts_b[s, a]]).astype(float)
        table = table[:, table.sum(axis=0) > 0]
        expected = table.sum(axis=1, keepdims=True) * table.sum(axis=0) / table.sum()
        small = expected.min(axis=0) < min_expected
        table = np.column_stack([table[:, ~small], table[:, small].sum(axis=1)])
        expected = table.sum(axis=1, keepdims=True) * table.sum(axis=0) / table.sum()
        table, expected = table[:, expected.min(axis=0) >= min_expected], \
            expected[:, expected.min(axis=0) >= min_expected]
        if table.shape[1] < 2:
            continue
        chi2 += float(((table - expected) ** 2 / expected).sum())
        dof += table.shape[1] - 1
        pairs += 1
    if dof == 0:
        return {"pairs": pairs, "chi2": 0.0, "dof": 0, "z": 0.0, "p_value": 1.0}
    z = ((chi2 / dof) ** (1 / 3) - (1 - 2 / (9 * dof))) / math.sqrt(2 / (9 * dof))
    return {"pairs": pairs, "chi2": chi2, "dof": dof, "z": z, "p_value": 0.5 * math.erfc(z / math.sqrt(2))}
