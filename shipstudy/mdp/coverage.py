"""How well the random steps cover the states: the audit of the transition matrix (thesis §4.2.4).

The thesis noted that rarely visited states get unreliable probabilities, its third difficulty.
This module measures it on the counts ``(n_states, n_actions, n_states)`` of
:mod:`shipstudy.mdp.transitions`: samples per state and per pair against :data:`RELIABLE_SAMPLES`
(:func:`coverage`, :func:`state_table`, :func:`rarest_states`, :func:`pairs_below`), the expected
error of each estimated row (:func:`expected_row_error`, :func:`row_table`), and the comparison of
the plain and the stratified sampling designs, which should estimate the same rows
(:func:`compare_designs`, :func:`coverage_table`, :func:`feature_marginals`,
:func:`row_differences`, :func:`homogeneity_test`). :func:`describe_transitions` shows a few
single samples, features and states before and after their step.
"""

from __future__ import annotations

import time

import numpy as np
import pandas as pd

from shipstudy import states
from shipstudy.mdp import sampling, transitions

RELIABLE_SAMPLES = 30
"""Samples a pair ``(s, a)`` needs for its row to count as reliable. With ``n`` samples each
probability of the row has a standard error of at most ``0.5 / sqrt(n)``: 0.09 at 30."""


def expected_row_error(counts: np.ndarray) -> np.ndarray:
    """Expected total-variation error of each estimated row, ``(n_states, n_actions)``.

    From the normal approximation of the multinomial: ``E|p_hat - p| ~ sqrt(2 p (1 - p) / (pi n))``
    per entry, summed over ``s'`` and halved, with the estimate in place of ``p``. NaN for pairs
    never sampled. It is an optimistic figure for small ``n`` (unseen next states count zero).
    """
    counts = np.asarray(counts, float)
    n = counts.sum(axis=2)
    p = counts / np.maximum(n, 1)[..., None]
    err = 0.5 * np.sqrt(2.0 * p * (1.0 - p) / (np.pi * np.maximum(n, 1)[..., None])).sum(axis=2)
    return np.where(n > 0, err, np.nan)


def state_table(counts: np.ndarray, threshold: int = RELIABLE_SAMPLES) -> pd.DataFrame:
    """One row per state: its window values, samples per action, and whether its rows are reliable.

    Returns:
        DataFrame indexed by state with columns rudder, dest_angle, dcpa, max_dcpa_angle,
        samples, share, samples_port / samples_keep / samples_starboard, min_pair_samples,
        reliable (every action has at least ``threshold`` samples), worst_row_error
        (:func:`expected_row_error`, largest over the actions; inf if one was never sampled).
    """
    pair = np.asarray(counts).sum(axis=2)
    table = pd.DataFrame(states.decode_many(np.arange(states.N_STATES)), columns=states.FEATURE_NAMES)
    table.index.name = "state"
    table["samples"] = pair.sum(axis=1)
    table["share"] = table["samples"] / max(int(pair.sum()), 1)
    for a, name in enumerate(states.ACTION_NAMES):
        table[f"samples_{name}"] = pair[:, a]
    table["min_pair_samples"] = pair.min(axis=1)
    table["reliable"] = table["min_pair_samples"] >= threshold
    table["worst_row_error"] = np.where(pair > 0, expected_row_error(counts), np.inf).max(axis=1)
    return table


def rarest_states(counts: np.ndarray, k: int = 10, visited_only: bool = True) -> pd.DataFrame:
    """The ``k`` states with the fewest samples (by default among those sampled at least once)."""
    table = state_table(counts)
    if visited_only:
        table = table[table["samples"] > 0]
    return table.sort_values(["samples", "min_pair_samples"], kind="stable").head(k)


def coverage(counts: np.ndarray, threshold: int = RELIABLE_SAMPLES) -> dict:
    """Summary numbers of how well the samples cover the states and pairs.

    Returns:
        dict: samples, states_visited, states_below (states with fewer than ``threshold``
        samples), pairs_unsampled, pairs_below (pairs with fewer than ``threshold``),
        kl_to_uniform (KL divergence of the state distribution from uniform, nats),
        effective_states (``exp`` of its entropy), min_pair_samples, median_pair_samples,
        worst_row_error (largest :func:`expected_row_error` of a sampled pair).
    """
    pair = np.asarray(counts).sum(axis=2)
    per_state = pair.sum(axis=1)
    total = max(int(per_state.sum()), 1)
    q = per_state[per_state > 0] / total
    entropy = float(-(q * np.log(q)).sum())
    return {
        "samples": int(per_state.sum()),
        "states_visited": int((per_state > 0).sum()),
        "states_below": int((per_state < threshold).sum()),
        "pairs_unsampled": int((pair == 0).sum()),
        "pairs_below": int((pair < threshold).sum()),
        "kl_to_uniform": float(np.log(states.N_STATES) - entropy),
        "effective_states": float(np.exp(entropy)),
        "min_pair_samples": int(pair.min()),
        "median_pair_samples": float(np.median(pair)),
        "worst_row_error": float(np.nanmax(expected_row_error(counts), initial=0.0)),
    }


def pairs_below(counts_by_design: dict, thresholds=(30, 100, 300, 1000)) -> pd.DataFrame:
    """Number of (state, action) pairs with fewer samples than each threshold, one row per design."""
    return pd.DataFrame({name: {f"< {t}": int((counts.sum(axis=2) < t).sum()) for t in thresholds}
                         for name, counts in counts_by_design.items()}).T


def describe_transitions(sits: sampling.Situations) -> pd.DataFrame:
    """Features, windows and states before and after the step of a few situations, one row each."""
    s, s_next, feats = transitions.transition_states(sits, with_features=True)
    table = {}
    for when, k in (("before", 0), ("after", 1)):
        for j, name in enumerate(states.FEATURE_NAMES):
            table[f"{name} {when}"] = feats[:, k, j]
    table["action"] = [states.ACTION_NAMES[a] for a in sits.action]
    table["s"], table["s_next"] = s, s_next
    table["state before"] = [tuple(float(v) for v in states.decode(i)) for i in s]
    table["state after"] = [tuple(float(v) for v in states.decode(i)) for i in s_next]
    return pd.DataFrame(table)


def row_table(P: np.ndarray, counts: np.ndarray, state: int, action: int, k: int = 5) -> pd.DataFrame:
    """The ``k`` most likely next states of ``P[state, action, :]`` with their window values and counts."""
    order = np.argsort(-P[state, action], kind="stable")[:k]
    order = order[P[state, action, order] > 0]
    table = pd.DataFrame(states.decode_many(order), columns=states.FEATURE_NAMES, index=order)
    table.index.name = "next state"
    table["probability"] = P[state, action, order]
    table["samples"] = counts[state, action, order]
    return table


def coverage_table(counts_by_design: dict, records: dict | None = None,
                   threshold: int = RELIABLE_SAMPLES) -> pd.DataFrame:
    """The :func:`coverage` numbers of several estimates side by side, one row per design.

    Args:
        counts_by_design: design name -> counts.
        records: optional design name -> artifact record (adds the build's seconds and candidates).
    """
    rows = []
    for name, counts in counts_by_design.items():
        meta = (records or {}).get(name, {}).get("meta", {})
        rows.append({"design": name, **coverage(counts, threshold),
                     **{k: meta[k] for k in ("candidates", "seconds") if k in meta}})
    return pd.DataFrame(rows).set_index("design")


def feature_marginals(counts: np.ndarray) -> pd.DataFrame:
    """Share of samples in each window of each feature (long form: feature, value, share)."""
    per_state = np.asarray(counts).sum(axis=(1, 2)).reshape(states.SHAPE)
    total = max(per_state.sum(), 1)
    rows = []
    for k, (name, values) in enumerate(zip(states.FEATURE_NAMES, states.FEATURE_VALUES)):
        axes = tuple(j for j in range(4) if j != k)
        for v, share in zip(values, per_state.sum(axis=axes) / total):
            rows.append({"feature": name, "value": v, "share": share})
    return pd.DataFrame(rows)


def row_differences(counts_a: np.ndarray, counts_b: np.ndarray,
                    min_samples: int = 1000) -> pd.DataFrame:
    """How far two estimates' rows are apart, on pairs well sampled in both.

    For every pair with at least ``min_samples`` samples in both, the total-variation distance
    between the two rows, and the distance sampling noise alone would give (the two
    :func:`expected_row_error` figures, combined in quadrature).

    Returns:
        DataFrame indexed by (state, action) with n_a, n_b, tv, noise.
    """
    na, nb = np.asarray(counts_a).sum(axis=2), np.asarray(counts_b).sum(axis=2)
    s, a = np.nonzero((na >= min_samples) & (nb >= min_samples))
    pa = counts_a[s, a] / na[s, a][:, None]
    pb = counts_b[s, a] / nb[s, a][:, None]
    noise = np.hypot(expected_row_error(counts_a)[s, a], expected_row_error(counts_b)[s, a])
    return pd.DataFrame({"state": s, "action": a, "n_a": na[s, a], "n_b": nb[s, a],
                         "tv": 0.5 * np.abs(pa - pb).sum(axis=1), "noise": noise}
                        ).set_index(["state", "action"])


def compare_designs(n_samples: int, seed: int, designs=("plain", "stratified"),
                    threshold: int = RELIABLE_SAMPLES, progress: bool = True):
    """Coverage of several sampling designs at the same budget.

    Returns:
        ``(table, counts)``: a DataFrame with one row per design (the :func:`coverage` numbers,
        the candidates drawn and the seconds it took, pilot included) and a dict design name ->
        counts.
    """
    rows, all_counts = [], {}
    for design in designs:
        d = sampling.as_design(design)
        t0 = time.perf_counter()
        all_counts[d.name], candidates = transitions.count_with_candidates(n_samples, seed, d, progress=progress)
        rows.append({"design": d.name, **coverage(all_counts[d.name], threshold),
                     "candidates": candidates, "seconds": time.perf_counter() - t0})
    return pd.DataFrame(rows).set_index("design"), all_counts


def homogeneity_test(counts_a: np.ndarray, counts_b: np.ndarray, min_samples: int = 100,
                     min_expected: float = 5.0) -> dict:
    """Chi-square test that two estimates have the same rows ``P[s, a, :]`` (e.g. two designs).

    For every pair with at least ``min_samples`` samples in both, the 2 x k contingency table of
    next states (next states with an expected count below ``min_expected`` in either estimate
    pooled into one column, dropped if still below); the statistics and degrees of freedom are
    summed over the pairs. The p-value uses the Wilson-Hilferty normal approximation of the
    chi-square distribution (good for the hundreds of degrees of freedom here).

    Returns:
        dict: pairs (tested), chi2, dof, z (standard normal score), p_value.
    """
    import math

    na, nb = counts_a.sum(axis=2), counts_b.sum(axis=2)
    chi2, dof, pairs = 0.0, 0, 0
    for s, a in zip(*np.nonzero((na >= min_samples) & (nb >= min_samples))):
        table = np.stack([counts_a[s, a], counts_b[s, a]]).astype(float)
        table = table[:, table.sum(axis=0) > 0]
        expected = table.sum(axis=1, keepdims=True) * table.sum(axis=0) / table.sum()
        small = expected.min(axis=0) < min_expected
        table = np.column_stack([table[:, ~small], table[:, small].sum(axis=1)])
        expected = table.sum(axis=1, keepdims=True) * table.sum(axis=0) / table.sum()
        table, expected = table[:, expected.min(axis=0) >= min_expected], \
            expected[:, expected.min(axis=0) >= min_expected]
        if table.shape[1] < 2:
            continue
        chi2 += float(((table - expected) ** 2 / expected).sum())
        dof += table.shape[1] - 1
        pairs += 1
    if dof == 0:
        return {"pairs": pairs, "chi2": 0.0, "dof": 0, "z": 0.0, "p_value": 1.0}
    z = ((chi2 / dof) ** (1 / 3) - (1 - 2 / (9 * dof))) / math.sqrt(2 / (9 * dof))
    return {"pairs": pairs, "chi2": chi2, "dof": dof, "z": z, "p_value": 0.5 * math.erfc(z / math.sqrt(2))}
