"""The agents stage (thesis §4.1.2, §4.2.3, §5.4): policies that steer the ship.

``policies`` are the agents at the helm; ``dqn`` is the learner (``replay`` its memory), ``vecenv``
the batched training environments, ``task`` what the ship DQNs train on, ``penttinen`` the earlier
baseline, ``bc`` behavioural cloning, ``tabular`` the exact policies of the estimated MDP;
``registry`` names every agent of the study and builds, saves and loads them (``cli``: the ``train``
command); ``plots`` holds notebook 05's tables and figures (no stage module imports it).
"""
