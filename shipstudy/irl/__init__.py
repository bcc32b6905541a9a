"""The IRL stage (thesis §2.4.3, §4.2.6): a reward over the states, learned from the demonstrations.

``problem`` holds what every fit shares (its validated inputs, the demos' statistics, its result);
``maxent`` linear and deep Maximum-Entropy IRL (Ziebart 2008; Wulfmeier et al. 2015); ``alger`` the
re-creation of the thesis's Theano library; ``metrics`` the measures of recovery; ``reward`` is
the stage that fits the study's rewards and keeps them as artifacts; ``plots`` draws this stage's
figures. The hidden intent the fits are judged against lives with the synthetic school
(:mod:`shipstudy.school.groundtruth`).
"""
