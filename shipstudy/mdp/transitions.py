"""The transition matrix ``P[s, a, s']`` estimated from random simulator steps, at a decision interval.

Thesis §4.2.4. The thesis estimated the probability of moving from state ``s`` to state ``s'``
under action ``a`` by counting tens of millions of random one-second steps of the simulator,
and noted that rarely visited states get unreliable probabilities. This module does the same
sampling as one compiled, batched computation (:mod:`shipstudy.mdp.transition_sampler`) and keeps a slow
per-sample reference built from the foundation's :class:`~shipstudy.sim.world.World`; how well the
samples cover the states is audited in :mod:`shipstudy.mdp.coverage`.

**Sampling design** (one sample = one situation, one action, one decision interval):

* the own ship at the centre of a 10 km square, at 9.26 m/s, on a heading uniform in [0, 360);
* its destination uniform in the square, at least 2 km away (as
  :func:`shipstudy.sim.scenario.random_encounter`);
* its rudder on one of the 7 rudder windows, uniformly. The Nomoto model has a yaw-rate state
  that the discrete state does not hold; the rule here: the yaw rate is the rudder's steady rate
  ``K * rudder`` times a factor uniform in [0, 1), i.e. the ship is somewhere in its turn-up;
* three ships uniform in the square at 6.0 m/s, each steering straight at the own ship's
  destination (so encounters happen on the way);
* an action uniform in {port, keep, starboard}: the rudder moves one window
  (:func:`shipstudy.states.next_rudder_index`) and is held for ``step_seconds`` one-second steps
  of :func:`shipstudy.sim.world.step` (the decision interval, ``SamplingDesign.step_seconds``:
  1 s, one step, in the thesis; :func:`shipstudy.mdp.sampling.at_interval`);
* ``s`` and ``s'`` are the states (:func:`shipstudy.states.encode_many`) of the four features
  (:func:`shipstudy.features.observe`) before the first step and after the last.

``P[s, a, :]`` is the count of each ``s'`` divided by the count of ``(s, a)``. The axis order is
the project's (see :mod:`shipstudy.mdp.solvers`). A pair ``(s, a)`` never sampled gets the
**rudder-shift rule**: it moves with certainty to ``s`` with the rudder window moved by ``a``
(:func:`fallback_next_state`), the physically plain guess, since in one second only the rudder
window changes in most samples (:func:`rudder_shift_share` measures how often, at any interval).

**Reproducibility**: samples come in fixed blocks of :data:`BLOCK_SIZE`; block ``b`` draws from
``np.random.SeedSequence(seed, spawn_key=(SEED_STREAM, b))``, and counts are integer sums. The
counts therefore do not depend on the chunk size or the number of threads, and the samples of a
smaller budget are the first ones of a larger budget.

**Designs**: :data:`DESIGNS` holds the plain design and a stratified one that raises the coverage
of rare states without biasing ``P`` (see :class:`SamplingDesign`).

**The stage** (the study's one contract, :mod:`shipstudy.artifacts`): :func:`load_or_build` returns
``({"P": P, "counts": counts}, record)``; :func:`load_P` is its short form for ``P`` alone.
"""

from __future__ import annotations

import os
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict

import numpy as np

from shipstudy import artifacts, config, states
from shipstudy.mdp.sampling import (
    BLOCK_SIZE,
    HALF_WIDTH,
    MIN_DEST_DISTANCE,
    N_SHIPS,
    SEED_STREAM,
    SamplingDesign,
    Situations,
    as_design,
    block_situations,
    whole_seconds,
)
from shipstudy.sim import dynamics, scenario, world as W

CHUNK_SIZE = 1 << 19
"""Default samples per batched kernel call (bounds memory: about 100 B per sample)."""
PILOT_STREAM = 1004
"""Spawn key of the pilot run that sets the thinning of the stratified design (see
:func:`acceptance_table`), kept apart from the samples that are counted."""
SAMPLER_VERSION = 1
"""Bumped whenever the sampling changes, so that stored matrices are rebuilt."""
UNSAMPLED_RULE = "rudder-shift"
"""Name of the rule for never-sampled pairs (recorded with the artifact)."""

# ---------------------------------------------------------------------------------------------
# One step: fast kernel and per-sample reference
# ---------------------------------------------------------------------------------------------


def transition_states(sits: Situations, n_workers: int | None = None,
                      with_features: bool = False, accept: np.ndarray | None = None,
                      step_seconds: int = 1):
    """States before and after the decision interval of every situation, by the compiled kernel.

    Args:
        sits: the situations and actions.
        n_workers: threads (default: all cores numba sees).
        with_features: also return the continuous features.
        accept: ``(n_states,)`` keep probabilities of the thinning (:func:`acceptance_table`);
            None keeps every sample.
        step_seconds: the decision interval [s]: one-second steps the rudder is held for
            (``SamplingDesign.step_seconds``).

    Returns:
        ``(s, s_next)``, each ``(n,)`` int32, ``s_next`` -1 where thinned out; with
        ``with_features`` also ``(n, 2, 4)`` features before/after in the order of
        :func:`shipstudy.features.observe`.
    """
    import numba

    from shipstudy.mdp import transition_sampler

    n, n_steps = len(sits), whole_seconds(step_seconds)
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
        transition_sampler.transition_kernel(sit, accept, dynamics.OWN_SPEED, dynamics.OTHER_SPEED, n_steps, out,
                                max(1, min(n, 8 * workers)))
    finally:
        numba.set_num_threads(previous)
    return out if with_features else out[:2]


def reference_states(sits: Situations, step_seconds: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """:func:`transition_states` without thinning, one situation at a time with the foundation (slow).

    Each situation becomes a :class:`~shipstudy.sim.world.World` of one; its state is read with
    :func:`shipstudy.sim.world.observe`, it is stepped ``step_seconds`` times with
    :func:`shipstudy.sim.world.step`, the rudder the action selects held.
    """
    n_steps = whole_seconds(step_seconds)
    s, s_next = np.empty(len(sits), np.int32), np.empty(len(sits), np.int32)
    for i in range(len(sits)):
        one = sits.take([i])
        world, rudder = one.to_world(), one.next_rudder()
        s[i] = states.encode_observation(W.observe(world))[0]
        for _ in range(n_steps):
            world = W.step(world, rudder)
        s_next[i] = states.encode_observation(W.observe(world))[0]
    return s, s_next


def reference_situation(rng: np.random.Generator) -> Situations:
    """One situation of the plain design drawn the readable way, from the foundation's random encounter."""
    sc = scenario.random_encounter(rng, N_SHIPS, HALF_WIDTH)
    rudder_index = int(rng.integers(0, len(states.RUDDER_VALUES)))
    yaw_rate = dynamics.NOMOTO_K * states.RUDDER_VALUES[rudder_index] * rng.uniform(0.0, 1.0)
    return Situations(np.array([sc.agent.heading]), np.array([yaw_rate]), np.array([rudder_index]),
                      np.array([int(rng.integers(0, states.N_ACTIONS))]), sc.agent.destination[None],
                      np.array([[v.position for v in sc.vessels]]), np.zeros(1))


def reference_estimate(n_samples: int, seed: int, step_seconds: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """The plain design estimated one sample at a time, readably (slow: about a thousand samples/s).

    Args: as :func:`estimate`; ``step_seconds`` the decision interval [s].

    Returns:
        ``(P, counts)`` as :func:`estimate` (its random numbers differ from :func:`estimate`'s).
    """
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(SEED_STREAM,)))
    counts = np.zeros((states.N_STATES, states.N_ACTIONS, states.N_STATES), np.int32)
    for _ in range(n_samples):
        one = reference_situation(rng)
        s, s_next = reference_states(one, step_seconds)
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
    ``p`` is the distribution of the *first* state, which the decision interval does not change:
    the pilot steps one second whatever ``design.step_seconds``, and a design has the same table
    at every interval (its samples are the same situations, :func:`~shipstudy.mdp.sampling.at_interval`).
    """
    design = as_design(design)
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
    from shipstudy.mdp import transition_sampler
    from shipstudy.progress import progress_bar

    flat = np.zeros(states.N_STATES * states.N_ACTIONS * states.N_STATES, np.int32)
    per_chunk = max(1, chunk_size // BLOCK_SIZE)
    rate = 1.0 if accept is None else design.keep_rate
    kept, block = 0, 0
    with ThreadPoolExecutor(max_workers=n_workers or os.cpu_count()) as pool, \
            progress_bar(total=n_samples, unit="sample", unit_scale=True, progress=progress,
                         desc=f"transitions ({design.name})") as bar:
        while kept < n_samples:
            need = -(-int((n_samples - kept) / rate * 1.05) // BLOCK_SIZE)  # a little spare
            blocks = range(block, block + min(per_chunk, max(need, 1)))
            block = blocks.stop
            sits = Situations.concatenate(
                list(pool.map(lambda b: block_situations(seed, b, design, stream), blocks)))
            s, s_next = transition_states(sits, n_workers, accept=accept, step_seconds=design.step_seconds)
            keep = np.flatnonzero(s_next >= 0)
            s_next[keep[n_samples - kept:]] = -1  # beyond the budget: the first ones count
            transition_sampler.accumulate(flat, s, sits.action.astype(np.int32), s_next,
                             states.N_ACTIONS, states.N_STATES)
            bar.update(min(keep.size, n_samples - kept))
            kept += min(keep.size, n_samples - kept)
    return flat.reshape(states.N_STATES, states.N_ACTIONS, states.N_STATES), block * BLOCK_SIZE


def count_with_candidates(n_samples: int, seed: int, design: str | SamplingDesign = "plain",
                          chunk_size: int = CHUNK_SIZE, n_workers: int | None = None,
                          progress: bool = True) -> tuple[np.ndarray, int]:
    """:func:`count_transitions` and the number of candidate samples drawn for it.

    Returns:
        ``(counts, candidates)``: counts as :func:`count_transitions`; candidates whole blocks,
        more than ``n_samples`` under a thinning design (the pilot run not included).
    """
    if not 0 <= n_samples < 2**31:
        raise ValueError(f"n_samples must be in [0, 2**31), got {n_samples}")
    design = as_design(design)
    accept = acceptance_table(design, seed) if design.keep_rate < 1.0 else None
    return _count(n_samples, seed, design, chunk_size, n_workers, progress, accept=accept)


def count_transitions(n_samples: int, seed: int, design: str | SamplingDesign = "plain",
                      chunk_size: int = CHUNK_SIZE, n_workers: int | None = None,
                      progress: bool = True) -> np.ndarray:
    """Counts of ``(s, a, s')`` over the first ``n_samples`` (kept) samples of a seed.

    Args:
        n_samples: samples (decision intervals of ``design.step_seconds`` one-second steps)
            counted; with a thinning design, kept samples (about ``n_samples / keep_rate``
            candidates are drawn).
        seed: the seed; each block's numbers come from ``(seed, block)`` (:func:`block_rng`).
        design: a name in :data:`DESIGNS`, such a name at an interval (``"plain-5s"``), or a
            :class:`SamplingDesign` (:func:`~shipstudy.mdp.sampling.at_interval`).
        chunk_size: samples per kernel call, rounded to whole blocks (memory, not results).
        n_workers: threads for drawing and for the kernel (default: all cores); not results.
        progress: show a tqdm bar.

    Returns:
        ``counts`` ``(n_states, n_actions, n_states)`` int32.
    """
    return count_with_candidates(n_samples, seed, design, chunk_size, n_workers, progress)[0]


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


def rudder_shift_share(counts: np.ndarray, min_samples: int = 1) -> dict:
    """How often an action does nothing but move the rudder window: the rudder-shift rule's target.

    At a one-second interval almost every sample ends in ``s`` with only its rudder window moved
    (:func:`fallback_next_state`); a longer decision interval lets the other windows move.

    Args:
        counts: ``(n_states, n_actions, n_states)``.
        min_samples: pairs with fewer samples are left out.

    Returns:
        dict: ``pairs`` (pairs counted), ``share_pairs`` (share of them whose most likely next
        state is the rudder-shift target; a tie with it counts), ``share_samples`` (share of
        their samples that end on the target).
    """
    counts = np.asarray(counts)
    n = counts.sum(axis=2)
    s, a = np.nonzero(n >= max(min_samples, 1))
    on_target = counts[s, a, fallback_next_state()[s, a]]
    return {"pairs": int(s.size),
            "share_pairs": float((on_target >= counts[s, a].max(axis=1)).mean()) if s.size else np.nan,
            "share_samples": float(on_target.sum() / max(n[s, a].sum(), 1))}


def estimate(n_samples: int, seed: int, design: str | SamplingDesign = "plain",
             chunk_size: int = CHUNK_SIZE, n_workers: int | None = None,
             progress: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Estimate ``P[s, a, s']`` from ``n_samples`` random decision intervals (thesis §4.2.4: 1 s).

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
    """Everything that determines the counts (recorded beside the artifact).

    The design's fields hold the decision interval (``design["step_seconds"]`` [s]).
    """
    return {
        "stage": "transitions", "sampler_version": SAMPLER_VERSION, "n_samples": int(n_samples),
        "seed": int(seed), "design": asdict(as_design(design)), "block_size": BLOCK_SIZE,
        "seed_stream": SEED_STREAM, "half_width_m": HALF_WIDTH, "n_ships": N_SHIPS,
        "min_dest_distance_m": MIN_DEST_DISTANCE, "own_speed_mps": dynamics.OWN_SPEED,
        "other_speed_mps": dynamics.OTHER_SPEED, "pilot_stream": PILOT_STREAM,
        "yaw_rate_rule": "K * rudder * U[0, 1)", "unsampled_rule": UNSAMPLED_RULE,
    }


def artifact_path(prof: config.Profile | None = None, design: str | SamplingDesign = "plain"):
    """Where the counts of a profile and design are stored: ``data/interim/PROFILE/transitions-NAME.npz``,
    ``NAME`` the design's name (``plain``, ``plain-5s`` at a 5-second interval, see
    :func:`~shipstudy.mdp.sampling.at_interval`)."""
    return config.interim_path(f"transitions-{as_design(design).name}.npz", prof)


def _build(n_samples: int, seed: int, design: SamplingDesign, progress: bool) -> tuple[dict, dict]:
    """The stored arrays (the nonzero counts, sparse) and the build's meta."""
    import numba

    t0 = time.perf_counter()
    counts, candidates = count_with_candidates(n_samples, seed, design, progress=progress)
    seconds = time.perf_counter() - t0
    flat = counts.reshape(-1)
    index = np.flatnonzero(flat).astype(np.int32)
    meta = {"seconds": seconds, "samples_per_second": n_samples / max(seconds, 1e-9),
            "candidates": candidates, "threads": numba.get_num_threads(),
            "load_average_1min": os.getloadavg()[0],
            "n_unsampled_pairs": int(len(unsampled_pairs(counts))), "n_nonzero": int(index.size)}
    return {"count_index": index, "count_value": flat[index]}, meta


def load_or_build(prof: config.Profile | None = None, design: str | SamplingDesign = "plain",
                  n_samples: int | None = None, progress: bool = True) -> tuple[dict[str, np.ndarray], dict]:
    """The profile's transition matrix, estimated once and stored with its counts and parameters.

    Args:
        prof: the run profile (default ``config.profile()``); its ``n_transition_samples``
            (full: 20 million, quick: 1 million) and ``seed`` are used.
        design: sampling design (default the thesis's plain one, at 1 s); at another decision
            interval, ``sampling.at_interval(design, seconds)`` or its name (``"plain-5s"``).
        n_samples: overrides the profile's budget.
        progress: say when it builds, with a progress bar.

    Returns:
        ``(arrays, record)``: the stored arrays, the nonzero counts ``arrays["count_index"]`` (int32
        flat indices into ``(n_states, n_actions, n_states)``) and ``arrays["count_value"]``
        (:func:`counts_of` makes the counts of them, :func:`load_P` the matrix); ``record`` has
        ``params`` (:func:`artifact_params` and the code, :mod:`shipstudy.artifacts`) and ``meta``
        (seconds, samples per second, candidates, never-sampled pairs).
    """
    prof = prof or config.profile()
    n = prof.n_transition_samples if n_samples is None else int(n_samples)
    d = as_design(design)
    return artifacts.load_or_build(artifact_path(prof, d), artifact_params(n, prof.seed, d),
                                   lambda: _build(n, prof.seed, d, progress), progress)


def counts_of(arrays: dict[str, np.ndarray]) -> np.ndarray:
    """The transition counts ``(n_states, n_actions, n_states)`` int32 of :func:`load_or_build`'s stored arrays."""
    counts = np.zeros(states.N_STATES * states.N_ACTIONS * states.N_STATES, np.int32)
    counts[arrays["count_index"]] = arrays["count_value"]
    return counts.reshape(states.N_STATES, states.N_ACTIONS, states.N_STATES)


def load_P(prof: config.Profile | None = None, design: str | SamplingDesign = "plain",
           n_samples: int | None = None, progress: bool = True) -> np.ndarray:
    """``P[s, a, s']`` ``(n_states, n_actions, n_states)`` of :func:`load_or_build`'s counts
    (:func:`transition_matrix`)."""
    return transition_matrix(counts_of(load_or_build(prof, design, n_samples, progress)[0]))
