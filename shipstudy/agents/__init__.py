"""The agents stage (thesis §4.1.2, §4.2.3, §5.4): policies that steer the ship.

``dqn`` is the learner, ``vecenv`` the batched training environments, ``penttinen`` the earlier
baseline agent, ``registry`` names every agent of the study and builds, saves and loads them.
"""
