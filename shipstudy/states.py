"""The 1715-state grid of the thesis (§3.3, §4.2.1): four features, each cut into windows.

A state is the tuple of window values of four continuous features:

===========================  ======================================  =====
feature                      window values                           count
===========================  ======================================  =====
rudder angle [deg]           -27, -15, -6, 0, 6, 15, 27              7
destination angle [deg]      -67, -32, -12, 0, 12, 32, 67            7
D_CPA [m]                    150, 500, 950, 1500, 2150, 2900, 3750   7
max-D_CPA angle [deg]        -15, -6, 0, 6, 15                       5
===========================  ======================================  =====

The values are the thesis's (§3.3.1-3.3.3, Table 3.1); the D_CPA windows are finer where danger
is (150, 500, 950 m ...). The thesis gives the window values, not their edges: here windows are
bounded by the midpoints between neighbouring values (:func:`window_edges`; D_CPA: 325, 725, 1225,
1825, 2525 and 3325 m), and the outer windows are open to the ends of the range. Angles are
positive to starboard (see :mod:`shipstudy.geo`). The angle features are binned symmetrically
(the bin of ``-x`` is the mirror of the bin of ``x``), so that mirroring a situation mirrors its
state exactly.

The state index is row-major over (rudder, destination angle, D_CPA, max-D_CPA angle):
``index = ((i_rudder * 7 + i_dest) * 7 + i_dcpa) * 5 + i_maxdcpa``.

Actions (thesis §3.3.1, Table 3.2): 0 = rudder one window to port, 1 = keep, 2 = one window to starboard.
"""

from __future__ import annotations

import bisect

import numpy as np

RUDDER_VALUES = np.array([-27.0, -15.0, -6.0, 0.0, 6.0, 15.0, 27.0])
"""Rudder window values [deg], positive to starboard."""
DEST_ANGLE_VALUES = np.array([-67.0, -32.0, -12.0, 0.0, 12.0, 32.0, 67.0])
"""Destination-angle window values [deg], positive to starboard."""
DCPA_VALUES = np.array([150.0, 500.0, 950.0, 1500.0, 2150.0, 2900.0, 3750.0])
"""D_CPA window values [m], over the range 0-4200 m: the thesis's (§3.3.3), finer where danger is."""
MAX_DCPA_ANGLE_VALUES = np.array([-15.0, -6.0, 0.0, 6.0, 15.0])
"""Max-D_CPA-angle window values [deg], positive to starboard."""

FEATURE_NAMES = ("rudder", "dest_angle", "dcpa", "max_dcpa_angle")
FEATURE_VALUES = (RUDDER_VALUES, DEST_ANGLE_VALUES, DCPA_VALUES, MAX_DCPA_ANGLE_VALUES)
SHAPE = tuple(len(v) for v in FEATURE_VALUES)
"""Number of windows per feature: (7, 7, 7, 5)."""
N_STATES = int(np.prod(SHAPE))
"""1715 states."""
N_ACTIONS = 3
PORT, KEEP, STARBOARD = 0, 1, 2
ACTION_NAMES = ("port", "keep", "starboard")
_SYMMETRIC = (True, True, False, True)


def window_edges(values: np.ndarray, symmetric: bool = False) -> np.ndarray:
    """The inner window edges of a feature: the midpoints between neighbouring window values.

    Args:
        values: the window values ``(n,)``, increasing.
        symmetric: give the edges of the non-negative half only (``(n // 2,)``), as the
            symmetric angle features are binned on ``|x|`` and reflected.

    Returns:
        ``(n - 1,)`` edges, or ``(n // 2,)`` when ``symmetric``.
    """
    values = np.asarray(values, float)
    if symmetric:
        values = values[len(values) // 2:]
    return (values[1:] + values[:-1]) / 2.0


_RUDDER_EDGES = window_edges(RUDDER_VALUES, symmetric=True).tolist()
"""Inner edges of the rudder windows' non-negative half [deg] (the rudder is binned on its magnitude)."""


def _window_index(values: np.ndarray, x: np.ndarray, symmetric: bool) -> np.ndarray:
    """Index of the window holding each ``x``; windows bounded by midpoints of ``values``."""
    x = np.asarray(x, dtype=float)
    if np.isnan(x).any():
        raise ValueError("cannot encode NaN into a state window")
    edges = window_edges(values, symmetric)
    if not symmetric:
        return np.searchsorted(edges, x, side="right")
    # Symmetric: window of |x| on the non-negative half, then reflected, so bin(-x) = mirror(bin(x)).
    centre = len(values) // 2
    k = np.searchsorted(edges, np.abs(x), side="left")  # |x| on an edge stays in the inner window
    return np.where(x < 0, centre - k, centre + k)


def feature_windows(rudder, dest_angle, dcpa, max_dcpa_angle) -> np.ndarray:
    """Window indices of the four features, shape ``(..., 4)`` of int."""
    cols = [
        _window_index(vals, x, sym)
        for vals, x, sym in zip(FEATURE_VALUES, (rudder, dest_angle, dcpa, max_dcpa_angle), _SYMMETRIC)
    ]
    return np.stack(np.broadcast_arrays(*cols), axis=-1)


def rudder_window(rudder: float) -> int:
    """The rudder window of one angle [deg]: ``feature_windows(rudder, 0, 0, 0)[0]`` without NumPy's
    per-call cost (the gymnasium environment's ``step_rudder`` asks it every second)."""
    x = float(rudder)
    if x != x:
        raise ValueError("cannot encode NaN into a state window")
    k = bisect.bisect_left(_RUDDER_EDGES, abs(x))  # searchsorted(side="left"), as _window_index
    centre = len(RUDDER_VALUES) // 2
    return centre - k if x < 0 else centre + k


def encode_many(rudder, dest_angle, dcpa, max_dcpa_angle) -> np.ndarray:
    """State indices of continuous feature values; all arguments broadcast together.

    Args:
        rudder: rudder angle [deg], positive to starboard.
        dest_angle: destination angle [deg], positive to starboard.
        dcpa: D_CPA feature [m].
        max_dcpa_angle: max-D_CPA angle [deg], positive to starboard.

    Returns:
        Integer array of state indices in ``[0, N_STATES)``, of the broadcast shape.
    """
    w = feature_windows(rudder, dest_angle, dcpa, max_dcpa_angle)
    return np.ravel_multi_index(tuple(np.moveaxis(w, -1, 0)), SHAPE)


def encode_observation(obs: np.ndarray) -> np.ndarray:
    """State indices of observations of shape ``(..., 4)`` ordered as :data:`FEATURE_NAMES`."""
    obs = np.asarray(obs, dtype=float)
    return encode_many(obs[..., 0], obs[..., 1], obs[..., 2], obs[..., 3])


def encode(rudder: float, dest_angle: float, dcpa: float, max_dcpa_angle: float) -> int:
    """State index of one set of continuous feature values (see :func:`encode_many`)."""
    return int(encode_many(rudder, dest_angle, dcpa, max_dcpa_angle))


def decode_many(index) -> np.ndarray:
    """Window values of state indices: array of shape ``(..., 4)`` ordered as :data:`FEATURE_NAMES`."""
    index = np.asarray(index)
    if index.size and (index.min() < 0 or index.max() >= N_STATES):
        raise ValueError(f"state index out of range [0, {N_STATES})")
    idx = np.unravel_index(index, SHAPE)
    return np.stack([vals[i] for vals, i in zip(FEATURE_VALUES, idx)], axis=-1)


def decode(index: int) -> tuple[float, float, float, float]:
    """Window values ``(rudder, dest_angle, dcpa, max_dcpa_angle)`` of one state index."""
    return tuple(float(v) for v in decode_many(index))


def window_indices(index) -> np.ndarray:
    """Per-feature window indices of state indices, shape ``(..., 4)``."""
    return np.stack(np.unravel_index(np.asarray(index), SHAPE), axis=-1)


def mirror_state(index):
    """The mirrored state: rudder, destination angle and max-D_CPA angle negated (D_CPA kept)."""
    w = np.stack(np.unravel_index(np.asarray(index), SHAPE), axis=0)
    for k, sym in enumerate(_SYMMETRIC):
        if sym:
            w[k] = SHAPE[k] - 1 - w[k]
    out = np.ravel_multi_index(tuple(w), SHAPE)
    return int(out) if np.ndim(out) == 0 else out


def mirror_action(action):
    """The mirrored action: port and starboard swapped, keep kept."""
    out = 2 - np.asarray(action)
    return int(out) if np.ndim(out) == 0 else out


def next_rudder_index(rudder_index, action):
    """Rudder window index after an action, clipped to the 7 windows."""
    return np.clip(np.asarray(rudder_index) + np.asarray(action) - 1, 0, len(RUDDER_VALUES) - 1)


def state_features(normalise: bool = True) -> np.ndarray:
    """The thesis's 4-feature representation of every state, shape ``(N_STATES, 4)``.

    Args:
        normalise: scale each feature by its largest absolute window value, to [-1, 1].
    """
    phi = decode_many(np.arange(N_STATES))
    if normalise:
        phi = phi / np.array([np.abs(v).max() for v in FEATURE_VALUES])
    return phi


def one_hot_features() -> np.ndarray:
    """One-hot representation of every state, shape ``(N_STATES, N_STATES)``."""
    return np.eye(N_STATES)
