"""The IRL stage (thesis §2.4.3, §4.2.6): a reward over the states, learned from the demonstrations.

``maxent`` holds linear and deep Maximum-Entropy IRL (Ziebart 2008; Wulfmeier et al. 2015) and the
re-creation of the thesis's library; ``reward`` is the stage that fits the study's rewards and
keeps them as artifacts; ``plots`` draws this stage's figures. The hidden intent the fits are
judged against lives with the synthetic school (:mod:`shipstudy.school.groundtruth`).
"""
