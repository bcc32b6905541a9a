"""The demonstrations stage (thesis §3.1, §4.2.5): from a folder of CSV runs to expert trajectories.

``logs`` reads and validates the ShipDynamics, Traffic and Log files of each run; ``validate`` is
the command that checks a folder of them and prints what it holds; ``grading`` keeps the runs
whose mean teacher grade reaches the threshold; ``demonstrations`` turns the kept
runs into state-action trajectories on the 1715-state grid; ``plots`` draws this stage's figures.
"""
