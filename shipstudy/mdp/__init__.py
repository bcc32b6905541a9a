"""The MDP stage (thesis §4.2.4): the transition matrix ``P[s, a, s']`` and the solvers over it.

``transitions`` samples random simulator steps and counts them; ``transition_sampler`` is its compiled
sampling loop; ``coverage`` audits how well each state-action pair is sampled; ``solvers`` holds
value iteration, soft value iteration and visitation frequencies over ``P``, which
``transition_operator`` prepares for their repeated products; ``plots`` draws
this stage's figures.
"""
