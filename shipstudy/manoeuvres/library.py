"""The candidate plans of a decision: the demonstrated one, its perturbations, manoeuvres to every rudder window.

A plan is what the DQN could do: one action every Δ seconds over the horizon (0 port, 1 keep, 2
starboard), from the rudder window of the decision's rudder. The library is the study's own; it
is not the school's candidates (rudder commands held for a third of a student's look-ahead) nor
its horizons, and its size and horizon are chosen on held-out demonstrations
(:mod:`shipstudy.irl.trajectory`). Two kinds:

* ``local``: the demonstrated plan and its **perturbations**: each of its first
  :attr:`Library.perturbed` actions replaced by each of the two others (the rest as demonstrated),
  and a **burst** of ``m`` port or starboard actions at the start (:attr:`Library.bursts`), then the
  demonstrated ones. This asks what the expert would have met had she turned a little more or
  less, now or a little later, the rest of her sailing kept; it assumes the demonstration is
  only *locally* better than its neighbours (as Levine & Koltun 2012 do for continuous
  demonstrations), which suits closed-loop helmsmen whose later corrections no open-loop plan
  can show;
* ``wide``: those, and **manoeuvres**: the rudder taken one window per decision to each of the
  seven windows, held there for each of :attr:`Library.holds_s` seconds (and for the whole
  horizon), then back to midships one window per decision (:func:`manoeuvres`).

A candidate whose rudder windows are those of the demonstrated plan (a perturbation that a limit
window cancels, a manoeuvre that is what the expert did) is the demonstrated plan itself, and is
masked out (:func:`distinct`).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from shipstudy import states

MIDSHIPS = int(np.flatnonzero(states.RUDDER_VALUES == 0.0)[0])
"""The rudder window of 0 deg."""


@dataclass(frozen=True)
class Library:
    """A candidate-plan library (see the module docstring)."""

    kind: str = "local"
    """``local`` (the demonstrated plan's perturbations) or ``wide`` (and manoeuvres to every window)."""
    horizon_s: int = 60
    """Length of every plan [s]."""
    delta: int = 5
    """Seconds per action (the DQN's decision interval)."""
    perturbed: int = 3
    """How many of the demonstrated plan's first actions are each replaced by the two others."""
    bursts: tuple[int, ...] = (1, 2, 3)
    """Lengths of the runs of port or starboard actions put at the plan's start."""
    holds_s: tuple[int, ...] = (20, 60)
    """``wide``: how long the manoeuvres hold their window [s] (and the whole horizon)."""

    def __post_init__(self):
        if self.kind not in ("local", "wide"):
            raise ValueError(f"a library is 'local' or 'wide', not {self.kind!r}")
        if self.horizon_s % self.delta or self.horizon_s <= 0:
            raise ValueError(f"the horizon {self.horizon_s} s must be a positive multiple of Δ = {self.delta} s")

    @property
    def n_actions(self) -> int:
        """Actions per plan ``J``."""
        return self.horizon_s // self.delta

    @property
    def n_plans(self) -> int:
        """Plans per decision, the demonstrated one included."""
        local = 1 + 2 * self.perturbed + 2 * len(self.bursts)
        return local + (len(states.RUDDER_VALUES) * (len(self.holds_s) + 1) if self.kind == "wide" else 0)

    def to_dict(self) -> dict:
        return asdict(self)

    def label(self) -> str:
        return f"{self.kind}, {self.n_plans} plans, H={self.horizon_s} s"

    def plans(self, demonstrated: np.ndarray, window: np.ndarray) -> np.ndarray:
        """Every decision's plans ``(D, P, J)`` int8, plan 0 the demonstrated one.

        Args:
            demonstrated: ``(D, J)`` the demonstrated actions.
            window: ``(D,)`` the rudder window each decision starts from.
        """
        demo = np.asarray(demonstrated, np.int8)[:, : self.n_actions]
        out = [demo[:, None]]
        for j in range(min(self.perturbed, self.n_actions)):
            for shift in (1, 2):
                alt = demo.copy()
                alt[:, j] = (alt[:, j] + shift) % 3
                out.append(alt[:, None])
        for m in self.bursts:
            for action in (0, 2):
                alt = demo.copy()
                alt[:, :m] = action
                out.append(alt[:, None])
        if self.kind == "wide":
            out.append(manoeuvres(window, self.n_actions, self.holds_s, self.delta))
        return np.concatenate(out, axis=1)


def manoeuvres(window: np.ndarray, n_actions: int, holds_s=(20, 60), delta: int = 5) -> np.ndarray:
    """Plans ``(D, 7 (len(holds_s) + 1), J)`` int8: to each rudder window, one window per decision,
    held until ``hold`` seconds from the start (each of ``holds_s``, and the whole horizon), then
    back to midships one window per decision. Ordered by target window, then hold."""
    window = np.asarray(window, np.int64)
    targets = np.repeat(np.arange(len(states.RUDDER_VALUES)), len(holds_s) + 1)
    holds = np.tile(list(holds_s) + [n_actions * delta], len(states.RUDDER_VALUES))
    w = np.repeat(window[:, None], len(targets), axis=1)
    out = np.empty((len(window), len(targets), n_actions), np.int8)
    for j in range(n_actions):
        goal = np.where(j * delta < holds[None, :], targets[None, :], MIDSHIPS)
        step = np.sign(goal - w)
        out[:, :, j] = step + 1
        w = w + step
    return out


def windows_of(plans: np.ndarray, window: np.ndarray) -> np.ndarray:
    """The rudder window after each action of each plan ``(D, P, J)``, from windows ``(D,)``."""
    w = np.asarray(window, np.int64)[:, None].repeat(plans.shape[1], axis=1)
    out = np.empty(plans.shape, np.int64)
    for j in range(plans.shape[2]):
        w = np.clip(w + plans[:, :, j].astype(np.int64) - 1, 0, len(states.RUDDER_VALUES) - 1)
        out[:, :, j] = w
    return out


def distinct(plans: np.ndarray, window: np.ndarray) -> np.ndarray:
    """``(D, P)`` bool: True where a plan's rudder windows differ from the demonstrated plan's
    (plan 0, always True): the candidates a fit compares the demonstration with."""
    w = windows_of(plans, window)
    keep = np.any(w != w[:, :1], axis=2)
    keep[:, 0] = True
    return keep


def moves(plans: np.ndarray, window: np.ndarray) -> np.ndarray:
    """``(D, P, J)`` bool: where an action changes the rudder window (a window limit can cancel one)."""
    w = windows_of(plans, window)
    before = np.concatenate([np.asarray(window, np.int64)[:, None, None].repeat(plans.shape[1], 1), w[:, :, :-1]], 2)
    return w != before
