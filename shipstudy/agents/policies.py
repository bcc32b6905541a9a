"""The study's agents as policies: what each one does at the helm, given its trained parts (thesis §4.1.2, §4.2.3).

Every agent has ``name``, ``discrete``, ``reset(env)`` and ``act(observation, env) -> action``,
the contract of :mod:`shipstudy.sim.episode` (which plays them): ``discrete`` agents return a
Discrete(3) rudder-window action (port, keep, starboard), the others a rudder angle [deg,
positive to starboard]. The trained parts (networks, tables) come from
:mod:`shipstudy.agents.registry`, which builds each agent by name.

=======================  =============================================================================  ============
class                    what it is                                                                     acts by
=======================  =============================================================================  ============
:class:`Autopilot`       P-D heading autopilot towards the destination                                  rudder [deg]
:class:`QAgent`          a trained Q-network, greedy every ``decision_interval`` seconds                3 actions
:class:`TabularAgent`    a policy over the 1715 discrete states                                         3 actions
:class:`BCAgent`         behavioural cloning: a classifier's draw every ``decision_interval`` seconds   3 actions
:class:`PenttinenAgent`  the earlier agent: its Q-network while its rules say, the autopilot otherwise  rudder [deg]
:class:`ExpertAgent`     the school's best student model at the helm                                    rudder [deg]
=======================  =============================================================================  ============
"""

from __future__ import annotations

import numpy as np

from shipstudy import states
from shipstudy.agents import bc, penttinen
from shipstudy.agents.dqn import QNetwork
from shipstudy.sim.episode import episode_rng, seeded_episode_rng


class Agent:
    """Base class: ``act`` returns a Discrete(3) action (``discrete``) or a rudder angle [deg].

    ``navigation`` says what the agent's features are measured against (the environment it is
    sailed in, :mod:`shipstudy.sim.routes`): the navigation of the profile it was trained under.
    """

    name: str = "agent"
    discrete: bool = True
    navigation: str = "channel"

    def reset(self, env) -> None:
        """Called at the start of every episode (after ``env.reset``)."""

    def act(self, observation: np.ndarray, env=None) -> int | float:
        """The action for an observation ``(4,)`` (``env``: the environment, for agents that look)."""
        raise NotImplementedError

    def batched(self, seeds) -> "BatchPolicy | None":
        """The agent at the helm of ``len(seeds)`` episodes at once (:class:`BatchPolicy`), as ``reset``
        then ``act`` in each episode's environment (seeded by ``seeds``) would act; None when it acts
        one episode at a time only."""
        return None


class BatchPolicy:
    """An agent acting in ``B`` episodes that start together (:mod:`shipstudy.evaluation.batched`).

    ``act(observations (B, 4), world) -> actions (B,)`` at every second, ``world`` the batch's
    :class:`~shipstudy.sim.world.World`; each row is what the agent's ``act`` returns in that
    episode, bit for bit (its networks run on one observation at a time, as there, since a batched
    product rounds differently).
    """

    def __init__(self, agent: Agent, decide, every: int = 1):
        self.agent, self.decide, self.every, self.t = agent, decide, int(every), 0
        self.scenarios: list | None = None
        """The episodes' scenarios, set by the sailing (an agent that looks at a scenario's channel reads them)."""

    def act(self, observations: np.ndarray, world=None) -> np.ndarray:
        """The actions ``(B,)`` of one second: ``decide(observations, world)`` every ``every`` seconds,
        "keep" in between."""
        decide = self.t % self.every == 0
        self.t += 1
        if decide:
            return self.decide(np.asarray(observations), world)
        return np.full(len(observations), states.KEEP)


class Autopilot(Agent):
    """Heading autopilot towards the destination: P-D on the heading error
    (:func:`shipstudy.agents.penttinen.autopilot_rudder`).

    Reads the yaw rate from ``env.unwrapped.world`` (taken as 0 without an env).
    """

    name, discrete = "autopilot", False

    def __init__(self, kp: float = penttinen.AUTOPILOT_KP, kd: float = penttinen.AUTOPILOT_KD,
                 limit: float = penttinen.AUTOPILOT_LIMIT):
        self.kp, self.kd, self.limit = kp, kd, limit

    def act(self, observation, env=None) -> float:
        yaw_rate = 0.0 if env is None else float(env.unwrapped.world.own_yaw_rate[0])
        return float(penttinen.autopilot_rudder(observation[1], yaw_rate, self.kp, self.kd, self.limit))


class QAgent(Agent):
    """A trained Q-network acting greedily every ``decision_interval`` steps, keeping the rudder between."""

    def __init__(self, q_network: QNetwork, decision_interval: int = 1, name: str = "irl-dqn"):
        self.q_network, self.decision_interval, self.name = q_network, int(decision_interval), name
        self.t = 0

    def reset(self, env) -> None:
        self.t = 0

    def act(self, observation, env=None) -> int:
        decide = self.t % self.decision_interval == 0
        self.t += 1
        return int(self.q_network.greedy(np.asarray(observation)[None])[0]) if decide else states.KEEP

    def batched(self, seeds) -> BatchPolicy:
        greedy = lambda obs, world: np.array([self.q_network.greedy(o[None])[0] for o in obs])  # noqa: E731
        return BatchPolicy(self, greedy, self.decision_interval)


class TabularAgent(Agent):
    """A policy ``(N_STATES,)`` over the 1715 states, acting on the state the observation falls in,
    every ``decision_interval`` seconds (the Δ of the MDP it is optimal in), keeping the rudder between."""

    def __init__(self, policy: np.ndarray, name: str, decision_interval: int = 1):
        self.policy, self.name, self.decision_interval = np.asarray(policy, int), name, int(decision_interval)
        self.t = 0

    def reset(self, env) -> None:
        self.t = 0

    def act(self, observation, env=None) -> int:
        decide = self.t % self.decision_interval == 0
        self.t += 1
        return int(self.policy[int(states.encode_observation(observation))]) if decide else states.KEEP

    def batched(self, seeds) -> BatchPolicy:
        return BatchPolicy(self, lambda obs, world: self.policy[states.encode_observation(obs)], self.decision_interval)


class BCAgent(Agent):
    """Behavioural cloning: the classifier's action every ``decision_interval`` seconds, "keep" between.

    It draws each decision from the cloned probabilities (of the observation clipped into the
    experts' box, :func:`shipstudy.agents.bc.in_support`) rather than taking the likeliest action,
    chosen by the episodes' outcome (full profile, Δ = 5 s, three trainings, the variants of
    ``task.VALIDATION_SEED``, apart from the reported ones: 50 open-water episodes, 20 of each
    one-ship family). Both reach the destination in open water in all 50 episodes; with another
    ship the greedy clone, for which "keep" is the likeliest action nearly everywhere, collided in
    95 % of the overtakings, 65 % of the head-on and 70 % of the crossings from starboard (the same
    for all three trainings), the drawing one in 55-65 %, 0-15 % and 35-40 %. Each episode draws
    from :func:`shipstudy.sim.episode.episode_rng` (the environment's seed).

    Args:
        classifier: the network of :func:`shipstudy.agents.bc.train_bc` (4 features in, 3 logits out).
        seed: the draws' stream before the first ``reset``.
        greedy: act on the likeliest action (True) instead of drawing.
        decision_interval: seconds per decision [s], the Δ the classifier was trained at
            (:attr:`shipstudy.agents.bc.BCConfig.decision_interval`; a decision is the rudder-window
            change over the next Δ seconds); the window is held in between, as :class:`QAgent` does.
    """

    name = "bc"

    def __init__(self, classifier: QNetwork, seed: int = 0, greedy: bool = False,
                 decision_interval: int = bc.BCConfig.decision_interval):
        if int(decision_interval) < 1:
            raise ValueError(f"bc: decision_interval must be at least 1 s, got {decision_interval}")
        self.classifier, self.greedy, self.decision_interval = classifier, greedy, int(decision_interval)
        self.rng = np.random.default_rng(seed)
        self.t = 0

    def reset(self, env) -> None:
        self.rng = episode_rng(env)
        self.t = 0

    def probabilities(self, observation) -> np.ndarray:
        """Cloned action probabilities ``(3,)`` of one observation ``(4,)``, clipped into the experts' box first
        (:func:`shipstudy.agents.bc.in_support`), as the softmax of the logits."""
        logits = self.classifier.q_values(bc.in_support(self.classifier, observation)[None])[0].astype(float)
        p = np.exp(logits - logits.max())
        return p / p.sum()

    def act(self, observation, env=None) -> int:
        decide = self.t % self.decision_interval == 0
        self.t += 1
        if not decide:
            return states.KEEP
        return self._draw(observation, self.rng)

    def _draw(self, observation, rng: np.random.Generator) -> int:
        p = self.probabilities(observation)
        return int(p.argmax()) if self.greedy else int(rng.choice(len(p), p=p))

    def batched(self, seeds) -> BatchPolicy:
        rngs = [seeded_episode_rng(s) for s in seeds]  # each episode's stream, as reset would take it
        draw = lambda obs, world: np.array([self._draw(o, r) for o, r in zip(obs, rngs)])  # noqa: E731
        return BatchPolicy(self, draw, self.decision_interval)


class PenttinenAgent(Agent):
    """The earlier agent: its Q-network's rudder angle while its rules put it in control, the autopilot otherwise.

    Args:
        q_network: the trained network, ``rules.observation_size`` inputs, 15 rudder angles
            (:data:`shipstudy.agents.penttinen.RUDDER_ACTIONS`).
        rules: when the network is in control and what it sees
            (:class:`shipstudy.agents.penttinen.PenttinenRules`).
        name: the agent's name (``penttinen`` or ``penttinen-cpa``).
    """

    discrete = False

    def __init__(self, q_network: QNetwork, rules: penttinen.PenttinenRules, name: str = "penttinen"):
        if q_network.observation_size != rules.observation_size or q_network.n_actions != len(penttinen.RUDDER_ACTIONS):
            raise ValueError(f"{name}: a network of {q_network.observation_size} inputs and {q_network.n_actions} "
                             f"actions does not fit rules seeing {rules.state} with {len(penttinen.RUDDER_ACTIONS)} "
                             "rudder angles")
        self.q_network, self.rules, self.name = q_network, rules, name

    def act(self, observation, env=None) -> float:
        if env is None:
            raise ValueError(f"the {self.name} agent reads the other ships from env.unwrapped.world: pass env")
        world = env.unwrapped.world
        control = penttinen.in_control(world, self.rules)
        action = (self.q_network.greedy(penttinen.observe(world, self.rules)) if control[0]
                  else np.zeros(1, int))
        return float(penttinen.choose_rudder(world, control, action)[0])

    def batched(self, seeds) -> BatchPolicy:
        def steer(obs, world):
            control = penttinen.in_control(world, self.rules)
            seen = penttinen.observe(world, self.rules)
            action = np.array([self.q_network.greedy(seen[i:i + 1])[0] if c else 0 for i, c in enumerate(control)])
            return penttinen.choose_rudder(world, control, action)
        return BatchPolicy(self, steer)


class ExpertAgent(Agent):
    """The school's best student model at the helm (:class:`shipstudy.school.StudentController`).

    Each episode's student draws from :func:`shipstudy.sim.episode.episode_rng`.
    """

    name, discrete = "expert", False

    def __init__(self, seed: int = 0):
        self.rng = np.random.default_rng(seed)
        self.controller = None

    def reset(self, env) -> None:
        from shipstudy import school

        self.rng = episode_rng(env)
        self.controller = school.StudentController(school.best_student_skill(), self.rng)

    def act(self, observation, env=None) -> float:
        if self.controller is None:
            self.reset(env)
        return self.controller.control(env)
