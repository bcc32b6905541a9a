"""Simulated manoeuvres: the experts' decisions restored from the logs and candidate plans rolled out from them.

The study's answer to the tabular MDP's lost geometry (thesis §4.2.4-§4.2.6; a departure, see the
README): instead of an aggregated ``P[s, a, s']``, the reward is learned from what the
simulator itself says each choice would have led to. For every decision of a kept run
(:mod:`~shipstudy.manoeuvres.decisions`: own ship, yaw rate, rudder, route and every logged
vessel, restored from the CSV logs), a library of candidate plans
(:mod:`~shipstudy.manoeuvres.library`, sequences of the DQN's rudder-window actions, the
demonstrated one among them) is rolled out in the compiled simulator
(:mod:`~shipstudy.manoeuvres.rollout`), and the thesis's four features along each plan are
summed through a basis (:mod:`~shipstudy.manoeuvres.basis`). :mod:`~shipstudy.manoeuvres.stage`
stores the result per profile; the fits that read it (:mod:`shipstudy.irl.trajectory`) see arrays
only.
"""
