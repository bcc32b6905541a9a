"""Small MDPs solvable by hand, shared by the MDP and IRL tests."""

import numpy as np


def branch() -> np.ndarray:
    """State 0 leads to 1 (action 0) or to 2 (action 1); states 1 and 2 are absorbing."""
    P = np.zeros((3, 2, 3))
    P[0, 0, 1] = P[0, 1, 2] = 1.0
    P[1, :, 1] = P[2, :, 2] = 1.0
    return P
