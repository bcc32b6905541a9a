"""The evaluation stage (thesis §5.3-§5.4): agents sailed on scenario families and measured.

``families`` generates seeded scenario variants, ``colregs`` finds and judges encounters in a
recorded track, ``metrics`` measures one episode, ``stats`` aggregates episodes with confidence
intervals, ``runner`` sails agents on families, ``report`` makes the tables (with the spread over an
agent's trainings), ``claims`` the reading of the thesis's claims, ``results_markdown`` writes both as
``figures/results.md`` (``readme`` copies its tables into the README), ``plots`` the thesis's figures
5.5 and 5.6, ``cli`` the ``evaluate`` command.
Episodes themselves are recorded by :mod:`shipstudy.sim.episode`.
"""
