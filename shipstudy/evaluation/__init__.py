"""The evaluation stage (thesis §5.3-§5.4): agents sailed on scenario families and measured.

``families`` generates seeded scenario variants, ``colregs`` finds and judges encounters,
``evaluate`` runs episodes and aggregates their metrics into the study's tables and figures.
"""
