"""What a student sees ahead: the four features of many predicted situations, compiled (thesis §4.2.1).

A student scores every candidate rudder command by the features of the situations it predicts
(:mod:`shipstudy.school.students`): for 135 runs, 9 candidates and 3 look-ahead times that is
some 3600 situations per decision, 900 decisions per run. :func:`predicted_features` computes
their destination angle, D_CPA and max-D_CPA angle with the compiled feature kernel
(:func:`shipstudy.features_compiled.observe_many`), the features :func:`shipstudy.features.observe` gives
(``tests/test_features_compiled.py`` checks it).

What a student perceives beyond the features is given as arguments, not computed here: the ships
it has noticed (its lookout) as the ``valid`` mask, and its misjudgement of distances is applied
to the D_CPA by the caller (:func:`shipstudy.school.students.scores`). The situations share their
other ships: several own-ship predictions (candidates) see the same other ships at the same time,
so the other ships are given once per group (``group`` maps each situation to its row of the
other-ship arrays).
"""

from __future__ import annotations

import numpy as np

from shipstudy import features_compiled
from shipstudy.geo import heading_vector


def predicted_features(own_pos, own_heading, own_speed, destination, group, others_pos,
                       others_heading, others_speed, valid, channel=None) -> np.ndarray:
    """Destination angle, D_CPA and max-D_CPA angle of ``N`` situations sharing other ships.

    Args:
        own_pos: ``(N, 2)`` [m]; own_heading: ``(N,)`` [deg]; own_speed: ``(N,)`` or scalar [m/s].
        destination: ``(N, 2)`` [m].
        group: ``(N,)`` int, the row of the other-ship arrays each situation sees.
        others_pos: ``(G, n, 2)`` [m]; others_heading, others_speed: ``(G, n)`` [deg], [m/s].
        valid: ``(G, n)`` bool, False for padding and for ships not noticed.
        channel: polygon ``(m, 2)`` [m] whose edge enters the D_CPA trace, or None (see
            :mod:`shipstudy.features`).

    Returns:
        ``(N, 3)``: destination angle [deg], D_CPA [m], max-D_CPA angle [deg]:
        :func:`shipstudy.features.observe`'s columns 1-3 (see :mod:`shipstudy.features_compiled`).
    """
    n = np.shape(own_pos)[0]
    out = np.empty((n, 4))
    features_compiled.observe_many(
        np.zeros(n), np.ascontiguousarray(own_pos, float), np.ascontiguousarray(own_heading, float),
        np.ascontiguousarray(np.broadcast_to(own_speed, (n,)), float),
        np.ascontiguousarray(destination, float), np.ascontiguousarray(group, np.int64),
        np.ascontiguousarray(others_pos, float),
        np.ascontiguousarray(heading_vector(others_heading, others_speed), float),
        np.ascontiguousarray(valid, np.bool_), features_compiled.channel_array(channel), out)
    return out[:, 1:]
