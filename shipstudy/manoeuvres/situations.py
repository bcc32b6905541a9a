"""Expert situations to sail from: a random second of a kept run, as a scenario, with what the expert did next.

ML-IRL (:mod:`shipstudy.agents.mlirl`) and the behaviour criterion (:mod:`shipstudy.agents.visitation`)
start agents where the experts were, on the experts' routes and among the logged traffic, and
compare what the agents do next with what the experts did (their logged features). A situation is
a decision of :mod:`shipstudy.manoeuvres.decisions` (own ship, rudder, yaw rate, route, every
logged vessel) made a :class:`~shipstudy.sim.scenario.Scenario` of ``horizon_s`` seconds, its
vessels on straight lines at their logged course and speed (the school's traffic keeps its
courses, so this is the log; a real recording's turning vessels would need replaying).
"""

from __future__ import annotations

import numpy as np

from shipstudy import states
from shipstudy.demos import demonstrations, logs
from shipstudy.manoeuvres import basis, decisions as dec
from shipstudy.sim import dynamics, maps
from shipstudy.sim.scenario import Scenario, Vessel


class ExpertSituations:
    """Situations at the seconds of ``runs`` (see the module docstring), ``horizon_s`` long.

    Args:
        runs: the kept runs drawn from; navigation: what the features are measured against.
        horizon_s: the situations' length [s]; delta: seconds per decision of the demonstrated actions.
    """

    def __init__(self, runs: list[logs.Run], navigation: str, horizon_s: int, delta: int = 5):
        self.runs, self.navigation, self.horizon_s, self.delta = runs, navigation, int(horizon_s), int(delta)
        self.cache = {}
        self.slots = max(r.others_pos.shape[1] for r in runs)

    def _of(self, run: logs.Run):
        if run.run_id not in self.cache:
            d = dec.run_decisions(run, self.horizon_s, self.delta, self.navigation, stride_s=1)
            self.cache[run.run_id] = (d, demonstrations.run_features(run, self.navigation))
        return self.cache[run.run_id]

    def yaw_rate(self, run: logs.Run, i: int) -> float:
        """The restored yaw rate of situation ``i`` of ``run`` [deg/s]."""
        return float(self._of(run)[0].own[i, 3])

    def logged(self, run: logs.Run, i: int) -> np.ndarray:
        """The expert's features ``(horizon_s, 4)`` at the seconds after situation ``i`` of ``run``."""
        d, phi = self._of(run)
        t = int(d.time[i])
        return phi[t + 1: t + 1 + self.horizon_s]

    def draw(self, rng: np.random.Generator, n: int) -> list[tuple[logs.Run, int]]:
        """``n`` (run, decision index) pairs."""
        out = []
        for _ in range(n):
            run = self.runs[int(rng.integers(len(self.runs)))]
            out.append((run, int(rng.integers(self._of(run)[0].n_decisions))))
        return out

    def scenario(self, run: logs.Run, i: int) -> Scenario:
        d, _ = self._of(run)
        t = int(d.time[i])
        others = [Vessel(run.others_pos[t, j].copy(), float(run.others_course[t, j]), float(run.others_speed[t, j]))
                  for j in range(run.others_pos.shape[1])]
        x, y, heading, _, _ = d.own[i]
        agent = Vessel(np.array([x, y]), float(heading), dynamics.OWN_SPEED, d.waypoints[-1].copy())
        channel = maps.channel_polygon(demonstrations.EXERCISE_MAP)
        return Scenario(agent, others, self.horizon_s, channel, float(d.rudder[i]),
                        route=d.waypoints[d.active[i]:].copy(), name=f"expert-{run.run_id}-{t}", source=run.run_id)

    def expert_sums(self, run: logs.Run, i: int, gamma: float) -> np.ndarray:
        """The expert's discounted basis sum ``(N_TERMS,)`` over the horizon from situation ``i``."""
        d, _ = self._of(run)
        weight = gamma ** np.arange(1, self.horizon_s + 1)
        moved = d.actions[i] != states.KEEP
        return np.concatenate([weight @ basis.state_terms(self.logged(run, i)),
                               [moved @ (gamma ** (self.delta * np.arange(len(moved))))]])
