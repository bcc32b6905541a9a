"""Levine's objectworld: the standard test bed of nonlinear IRL, on which deep MaxEnt must beat linear.

The thesis's method, Deep MaxEnt IRL (§2.4.3, §4.2.6), was shown to work by Wulfmeier et al. (2015)
on this benchmark, introduced by Levine, Popović and Koltun (2011, "Nonlinear Inverse Reinforcement
Learning with Gaussian Processes", NIPS 24, §5). The study's ship reward has no such known answer at
thesis scale, so this module gives the IRL (:mod:`shipstudy.irl.maxent`) a seeded world whose reward
is known and nonlinear in its features: a fit that cannot win here cannot be trusted on the ship.

The paper's definition (§5), in short: an ``N x N`` grid with five actions (a step in each of the
four directions, or staying), each of which goes in another, random direction 30 % of the time;
objects on random cells, each with one of ``C`` inner and one of ``C`` outer colours; ``2C``
continuous features, the Euclidean distance to the nearest object of each inner and of each outer
colour; and a true reward that is positive within 3 cells of outer colour 1 *and* 2 cells of outer
colour 2, negative within 3 cells of outer colour 1 alone, zero elsewhere, the inner colours and any
further outer colours being distractors. (The text was read through the ``search`` tool's stored
pages, in the README of TroddenSpade/Maximum-Entropy-Deep-IRL, which quotes §5.)

Two details the text leaves open are taken from Levine's released MATLAB code
(``objectworldfeatures.m``, the reward tree of ``objectworlddefaultparams.m``): "within ``d``"
means a Euclidean distance strictly below ``d`` (the reward is then an exact function of the
continuous features, a tree of two thresholds), and a colour with no object is at distance
``sqrt(2) * N``. Alger's library (``irl/mdp/objectworld.py``) counts Manhattan distance ``<= d``
instead, and moves at random among all five actions, the intended one included; neither changes the
benchmark's point. Objects are placed as in Alger's library (a fixed number, on distinct cells)
rather than Levine's (each cell with probability 0.05), so that an instance has the size asked.

:func:`make_objectworld` builds a world, :func:`expert_demos` samples the demonstrations of its
optimal policy, :func:`evd` scores a learned reward. The module sees arrays only: it imports
NumPy and :mod:`shipstudy.mdp.solvers`.

A second generator of the same benchmark, :func:`make_reviewer_world` (:class:`ReviewerWorld`), is
Levine's objectworld as a reviewer of the study wrote it (issue 28): outer colours only, two
features (the Chebyshev distance to the nearest object of each colour, over 16), "within" as
``<=``, and wind that draws among all five moves, the chosen one included. A fit that wins on one
reading of the benchmark and loses on another has learnt the reading, not the method; the study's
deep fit is measured on both (:mod:`shipstudy.irl.diagnosis`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from shipstudy.mdp.solvers import expected_value_difference, optimal_policy

__all__ = ["ACTIONS", "GridWorld", "Objectworld", "make_objectworld", "transition_matrix", "distance_features",
           "levine_reward", "expert_demos", "evd", "REVIEWER_ACTIONS", "ReviewerWorld", "make_reviewer_world",
           "reviewer_transitions", "chebyshev_distances", "reviewer_reward"]

ACTIONS = ((0, 0), (-1, 0), (1, 0), (0, -1), (0, 1))
"""``(d_row, d_col)`` of each action: stay, up, down, west, east (cells per step)."""
WIND = 0.3
"""Levine's chance that a step goes in another direction than the one chosen (one of the four
other actions, uniformly)."""
NEAR_1 = 3.0
"""Radius around an object of outer colour 1 (index 0) inside which the reward is not 0 [cells]."""
NEAR_2 = 2.0
"""Radius around an object of outer colour 2 (index 1) that turns the -1 near colour 1 into +1 [cells]."""


@dataclass(frozen=True, eq=False)
class GridWorld:
    """What both generators' worlds hold (:class:`Objectworld`, :class:`ReviewerWorld`): a windy
    ``N x N`` grid (state ``s = row * N + col``, 5 actions) of objects, its dynamics, its true
    reward and the features the fits see; :func:`expert_demos` and :func:`evd` take either."""

    grid_size: int
    """``N``, cells along each side."""
    positions: np.ndarray
    """``(n_objects, 2)`` int: each object's ``(row, col)``."""
    outer: np.ndarray
    """``(n_objects,)`` int: each object's outer colour."""
    wind: float
    """Chance that the move is not simply the chosen one (how it is drawn then: the generator's)."""
    P: np.ndarray
    """``(N^2, 5, N^2)``: ``P[s, a, s']``, rows summing to 1."""
    reward: np.ndarray
    """``(N^2,)``: the true reward, in {-1, 0, 1}."""
    features: np.ndarray
    """``(N^2, n_features)``: the generator's distance features (see each generator)."""

    @property
    def n_states(self) -> int:
        """``N^2``."""
        return self.grid_size**2


@dataclass(frozen=True, eq=False)
class Objectworld(GridWorld):
    """One objectworld instance (Levine et al. 2011, §5): a windy grid of coloured objects.

    **Description.** An ``N x N`` grid; state ``s = row * N + col``. ``n_objects`` objects lie on
    distinct cells, each with an inner and an outer colour in ``0 .. n_colours - 1`` (the paper's
    colours 1 and 2 are indices 0 and 1).

    **Action space.** 5 actions (:data:`ACTIONS`): stay, up, down, west, east.

    **Transition dynamics.** ``P[s, a, s']``, shape ``(N^2, 5, N^2)``: with probability
    ``1 - wind`` the chosen move, otherwise one of the other four actions, uniformly
    (``wind / 4`` each); a move off the grid stays in place.

    **Reward** (per state, ``(N^2,)``): ``+1`` within Euclidean distance 3 of an object of outer
    colour 1 *and* within 2 of one of outer colour 2; ``-1`` within 3 of outer colour 1 only; ``0``
    elsewhere ("within" is strictly below).

    **Features** (``(N^2, 2 * n_colours)``, in cells): the Euclidean distance from the state's cell
    to the nearest object of each inner colour, then of each outer colour; ``sqrt(2) * N`` for a
    colour that no object has. They are not normalised (0 to about ``sqrt(2) * N``).

    **Arguments.** ``make_objectworld(grid_size=16, n_objects=25, n_colours=2, wind=0.3, seed=0)``.
    """

    inner: np.ndarray
    """``(n_objects,)`` int: each object's inner colour (a distractor)."""
    n_colours: int
    """Number of colours ``C``; the features are ``(N^2, 2 * C)``: distances to the nearest object of
    each inner, then outer, colour [cells]; the wind draws among the four other moves."""


def transition_matrix(grid_size: int, wind: float = WIND) -> np.ndarray:
    """The windy grid's ``P[s, a, s']``, shape ``(N^2, 5, N^2)``.

    Args:
        grid_size: ``N``.
        wind: chance in [0, 1] that the step is one of the four other actions (uniformly).
    """
    if not 0.0 <= wind <= 1.0:
        raise ValueError(f"wind must be in [0, 1], got {wind}")
    n, k = grid_size, len(ACTIONS)
    rows, cols = np.divmod(np.arange(n * n), n)
    # where each move lands from each state, (n_states, 5)
    lands = np.stack([np.clip(rows + dr, 0, n - 1) * n + np.clip(cols + dc, 0, n - 1) for dr, dc in ACTIONS], 1)
    chance = np.full((k, k), wind / (k - 1))  # chance[a, b]: move b happens when a is chosen
    np.fill_diagonal(chance, 1.0 - wind)
    P = np.zeros((n * n, k, n * n))
    for b in range(k):
        np.add.at(P, (np.arange(n * n)[:, None], np.arange(k)[None, :], lands[:, [b]]), chance[None, :, b])
    return P


def _nearest(grid_size: int, positions: np.ndarray, colours: np.ndarray, n_colours: int) -> np.ndarray:
    """Distance from each cell to the nearest object of each colour, ``(N^2, n_colours)`` [cells]."""
    rows, cols = np.divmod(np.arange(grid_size**2), grid_size)
    d = np.hypot(rows[:, None] - positions[None, :, 0], cols[:, None] - positions[None, :, 1])
    out = np.full((grid_size**2, n_colours), np.sqrt(2.0) * grid_size)
    for c in range(n_colours):
        if (colours == c).any():
            out[:, c] = d[:, colours == c].min(axis=1)
    return out


def distance_features(grid_size: int, positions, inner, outer, n_colours: int) -> np.ndarray:
    """Levine's continuous features: distances to the nearest object of each inner, then outer, colour.

    Args:
        grid_size: ``N``.
        positions: ``(n_objects, 2)`` int ``(row, col)``.
        inner, outer: ``(n_objects,)`` int colours.
        n_colours: ``C``.

    Returns:
        ``(N^2, 2 * C)`` [cells].
    """
    positions = np.asarray(positions)
    return np.concatenate([_nearest(grid_size, positions, np.asarray(inner), n_colours),
                           _nearest(grid_size, positions, np.asarray(outer), n_colours)], axis=1)


def levine_reward(grid_size: int, positions, outer, near_1: float = NEAR_1, near_2: float = NEAR_2) -> np.ndarray:
    """Levine's reward: +1 near outer colours 1 and 2, -1 near colour 1 only, 0 elsewhere.

    Args:
        grid_size: ``N``.
        positions: ``(n_objects, 2)`` int ``(row, col)``.
        outer: ``(n_objects,)`` int outer colours (colour 1 is index 0, colour 2 index 1).
        near_1, near_2: the radii [cells]; "near" is a Euclidean distance strictly below them.

    Returns:
        ``(N^2,)`` in {-1, 0, 1}.
    """
    d = _nearest(grid_size, np.asarray(positions), np.asarray(outer), 2)
    close_1, close_2 = d[:, 0] < near_1, d[:, 1] < near_2
    return np.where(close_1, np.where(close_2, 1.0, -1.0), 0.0)


def make_objectworld(grid_size: int = 16, n_objects: int = 25, n_colours: int = 2, wind: float = WIND,
                     seed: int = 0) -> Objectworld:
    """A seeded objectworld: objects on distinct random cells, colours drawn uniformly.

    Args:
        grid_size: ``N`` (Levine and Wulfmeier use 32, Alger's example 10; 16 here by default).
        n_objects: objects, at most ``N^2``.
        n_colours: colours ``C``, at least 2 (the reward needs outer colours 1 and 2).
        wind: chance of a step in another direction (Levine: 0.3).
        seed: seeds the placement and the colours (same seed, same world).

    Returns:
        The :class:`Objectworld`.
    """
    if n_colours < 2:
        raise ValueError(f"the reward needs at least 2 colours, got n_colours={n_colours}")
    if not 1 <= n_objects <= grid_size**2:
        raise ValueError(f"n_objects must be between 1 and grid_size^2 = {grid_size**2}, got {n_objects}")
    rng = np.random.default_rng(seed)
    cells = rng.choice(grid_size**2, size=n_objects, replace=False)
    positions = np.stack(np.divmod(cells, grid_size), axis=1)
    inner, outer = rng.integers(n_colours, size=(2, n_objects))
    return Objectworld(grid_size=grid_size, positions=positions, inner=inner, outer=outer, n_colours=n_colours,
                       wind=wind, P=transition_matrix(grid_size, wind),
                       reward=levine_reward(grid_size, positions, outer),
                       features=distance_features(grid_size, positions, inner, outer, n_colours))


def expert_demos(world: GridWorld, gamma: float, n_trajectories: int = 64, length: int = 32,
                 seed: int = 0) -> np.ndarray:
    """Demonstrations of the optimal policy of the true reward, under the windy dynamics.

    Start states are uniform over the grid; each step takes the optimal action (of the discounted
    problem, :func:`shipstudy.mdp.solvers.optimal_policy`), then the wind draws the next state.

    Args:
        world: the objectworld (either generator's).
        gamma: discount of the expert's problem (below 1).
        n_trajectories: trajectories.
        length: steps per trajectory.
        seed: seeds the start states and the wind.

    Returns:
        ``(n_trajectories, length, 2)`` int: ``(state, action)`` per step.
    """
    policy = optimal_policy(world.P, world.reward, gamma)
    rng = np.random.default_rng(seed)
    cumulative = world.P.cumsum(axis=2)
    s = rng.integers(world.n_states, size=n_trajectories)
    demos = np.zeros((n_trajectories, length, 2), dtype=np.int64)
    for t in range(length):
        a = policy[s]
        demos[:, t, 0], demos[:, t, 1] = s, a
        u = rng.random(n_trajectories)[:, None]
        s = np.minimum((cumulative[s, a] < u).sum(axis=1), world.n_states - 1)  # inverse-CDF draw
    return demos


def evd(world: GridWorld, learned_reward, gamma: float) -> float:
    """Expected value difference of a learned reward, from uniform start states.

    The true value lost by the policy optimal for ``learned_reward`` against the optimal policy
    (:func:`shipstudy.mdp.solvers.expected_value_difference`); 0 is perfect.

    Args:
        world: the objectworld (either generator's).
        learned_reward: ``(N^2,)``.
        gamma: discount (below 1).
    """
    return expected_value_difference(world.P, world.reward, np.asarray(learned_reward, dtype=float), gamma)


# ---------------------------------------------------------------------------------------------
# The reviewer's objectworld: a second generator of the same benchmark
# ---------------------------------------------------------------------------------------------

REVIEWER_ACTIONS = ((0, 0), (0, 1), (0, -1), (-1, 0), (1, 0))
"""``(d_row, d_col)`` of each action of :func:`make_reviewer_world`: stay, right, left, up, down."""
REVIEWER_NEAR = (3, 2)
"""Chebyshev radii [cells] of the reviewer's reward: near outer colour 0 is ``<= 3``, near colour 1 ``<= 2``."""


@dataclass(frozen=True, eq=False)
class ReviewerWorld(GridWorld):
    """Levine's objectworld as a reviewer wrote it (issue 28): another reading of the same benchmark.

    **Description.** An ``N x N`` grid (16 by default); state ``s = row * N + col``; ``n_objects``
    objects on distinct random cells, each of outer colour 0 or 1 at random (no inner colours).

    **Action space.** 5 actions (:data:`REVIEWER_ACTIONS`): stay, right, left, up, down.

    **Transition dynamics.** ``P[s, a, s']``, ``(N^2, 5, N^2)``: the chosen move with probability
    ``1 - wind``, otherwise one of the *five* moves uniformly, the chosen one included (so with
    ``wind = 0.3`` it gets ``0.7 + 0.06``, each other ``0.06``); a move off the grid stays. The
    study's :class:`Objectworld` draws among the four other moves instead.

    **Features** (``(N^2, 2)``, dimensionless): the Chebyshev distance from the cell to the nearest
    object of outer colour 0, then of colour 1, divided by 16 (a colour without objects: ``N / 16``).

    **Reward** (``(N^2,)``): ``+1`` where the distance to colour 0 is ``<= 3`` and to colour 1
    ``<= 2``; ``-1`` where only the first holds; ``0`` elsewhere (:data:`REVIEWER_NEAR`).

    **Arguments.** ``make_reviewer_world(grid_size=16, n_objects=25, wind=0.3, seed=0)``.
    :func:`expert_demos` and :func:`evd` take it as they take an :class:`Objectworld`.
    """


def reviewer_transitions(grid_size: int, wind: float = WIND) -> np.ndarray:
    """The reviewer's windy grid, ``(N^2, 5, N^2)``: the chosen move with ``1 - wind``, else any of the five.

    Args:
        grid_size: ``N``.
        wind: chance in [0, 1] that the move is drawn uniformly among all five actions.
    """
    if not 0.0 <= wind <= 1.0:
        raise ValueError(f"wind must be in [0, 1], got {wind}")
    n, k = grid_size, len(REVIEWER_ACTIONS)
    rows, cols = np.divmod(np.arange(n * n), n)
    lands = np.stack([np.clip(rows + dr, 0, n - 1) * n + np.clip(cols + dc, 0, n - 1)
                      for dr, dc in REVIEWER_ACTIONS], 1)  # (n_states, 5)
    chance = np.full((k, k), wind / k) + np.eye(k) * (1.0 - wind)  # chance[a, b]: move b when a is chosen
    P = np.zeros((n * n, k, n * n))
    for b in range(k):
        np.add.at(P, (np.arange(n * n)[:, None], np.arange(k)[None, :], lands[:, [b]]), chance[None, :, b])
    return P


def chebyshev_distances(grid_size: int, positions, outer) -> np.ndarray:
    """Chebyshev distance [cells] from each cell to the nearest object of outer colour 0 and 1, ``(N^2, 2)``
    (``N`` for a colour without objects)."""
    positions, outer = np.asarray(positions), np.asarray(outer)
    rows, cols = np.divmod(np.arange(grid_size**2), grid_size)
    d = np.maximum(np.abs(rows[:, None] - positions[None, :, 0]), np.abs(cols[:, None] - positions[None, :, 1]))
    out = np.full((grid_size**2, 2), float(grid_size))
    for c in (0, 1):
        if (outer == c).any():
            out[:, c] = d[:, outer == c].min(axis=1)
    return out


def reviewer_reward(grid_size: int, positions, outer) -> np.ndarray:
    """The reviewer's reward ``(N^2,)``: +1 within Chebyshev 3 of colour 0 and 2 of colour 1, -1 within
    3 of colour 0 only, 0 elsewhere (:data:`REVIEWER_NEAR`; "within" is ``<=``)."""
    d = chebyshev_distances(grid_size, positions, outer)
    near_0, near_1 = d[:, 0] <= REVIEWER_NEAR[0], d[:, 1] <= REVIEWER_NEAR[1]
    return np.where(near_0, np.where(near_1, 1.0, -1.0), 0.0)


def make_reviewer_world(grid_size: int = 16, n_objects: int = 25, wind: float = WIND, seed: int = 0) -> ReviewerWorld:
    """A seeded :class:`ReviewerWorld`: objects on distinct random cells, outer colours 0 or 1 at random.

    Args:
        grid_size: ``N``.
        n_objects: objects, at most ``N^2``.
        wind: chance that the move is drawn among all five.
        seed: seeds the placement and the colours (same seed, same world).
    """
    if not 1 <= n_objects <= grid_size**2:
        raise ValueError(f"n_objects must be between 1 and grid_size^2 = {grid_size**2}, got {n_objects}")
    rng = np.random.default_rng(seed)
    cells = rng.choice(grid_size**2, size=n_objects, replace=False)
    positions = np.stack(np.divmod(cells, grid_size), axis=1)
    outer = rng.integers(2, size=n_objects)
    return ReviewerWorld(grid_size=grid_size, positions=positions, outer=outer, wind=wind,
                         P=reviewer_transitions(grid_size, wind), reward=reviewer_reward(grid_size, positions, outer),
                         features=chebyshev_distances(grid_size, positions, outer) / 16.0)
