"""Rates and means over episode records, with 95 % confidence intervals (thesis §5.3, §5.4).

Rates carry Wilson score intervals (:func:`wilson_interval`), means seeded percentile bootstrap
intervals (:func:`bootstrap_interval`), so the same records give the same intervals on every run.
:func:`aggregate` summarises a list of records (:func:`shipstudy.evaluation.metrics.episode_record`):
success, the event rates, the means of the numbers and the COLREGs encounters by type;
:func:`pooled` does it for one agent over several families, :func:`paired_difference` compares
two agents on the variants both sailed.
"""

from __future__ import annotations

import zlib
from statistics import NormalDist

import numpy as np

from shipstudy.evaluation import colregs
from shipstudy.evaluation.metrics import success

CONFIDENCE = 0.95
"""Level of every confidence interval."""
N_BOOTSTRAP = 2000
"""Bootstrap resamples of a mean."""
RATES = ("reached", "collided", "left_channel", "grounded")
"""Per-episode flags aggregated as rates."""
MEANS = ("min_distance_m", "min_dcpa_m", "time_to_destination_s", "path_ratio",
         "rudder_changes_per_min")
"""Per-episode numbers aggregated as means."""
JUDGED = ("head-on", "crossing-give-way", "crossing-stand-on", "overtaking")
"""Encounter types whose COLREGs compliance is judged (the others ask nothing of own ship)."""


# --- confidence intervals ---------------------------------------------------------------------

def wilson_interval(k: int, n: int, level: float = CONFIDENCE) -> tuple[float, float]:
    """Wilson score interval of a proportion ``k / n`` (NaNs when ``n == 0``)."""
    if n == 0:
        return float("nan"), float("nan")
    z = NormalDist().inv_cdf(0.5 + level / 2.0)
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return float(max(0.0, centre - half)), float(min(1.0, centre + half))


def bootstrap_interval(values, seed: int, level: float = CONFIDENCE,
                       n_boot: int = N_BOOTSTRAP) -> tuple[float, float]:
    """Percentile bootstrap interval of the mean of ``values`` (NaNs below two values).

    Args:
        values: ``(n,)`` finite numbers.
        seed: seeds the resampling, so the interval is the same on every run.
    """
    x = np.asarray(values, float)
    if x.size < 2:
        return float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    means = x[rng.integers(0, x.size, (n_boot, x.size))].mean(axis=1)
    lo, hi = np.quantile(means, [(1 - level) / 2, (1 + level) / 2])
    return float(lo), float(hi)


def rate(flags) -> dict:
    """``{"k", "n", "rate", "lo", "hi"}`` of a list of booleans, with its Wilson interval."""
    flags = [bool(f) for f in flags]
    k, n = sum(flags), len(flags)
    lo, hi = wilson_interval(k, n)
    return {"k": k, "n": n, "rate": k / n if n else float("nan"), "lo": lo, "hi": hi}


def mean(values, seed: int) -> dict:
    """``{"n", "mean", "lo", "hi"}`` of the finite ``values``, with a bootstrap interval."""
    x = np.asarray([v for v in values if v is not None and np.isfinite(v)], float)
    lo, hi = bootstrap_interval(x, seed)
    return {"n": int(x.size), "mean": float(x.mean()) if x.size else float("nan"), "lo": lo, "hi": hi}


# --- aggregates -------------------------------------------------------------------------------

def colregs_summary(records: list[dict]) -> dict:
    """Per encounter type: how many, compliance rate, side passed, whether own or give-way ship acted."""
    out = {}
    found = [e for r in records for e in r["encounters"]]
    for kind in colregs.ENCOUNTER_TYPES:
        enc = [e for e in found if e["type"] == kind]
        if not enc:
            continue
        judged = [e["compliant"] for e in enc if e["compliant"] is not None]
        out[kind] = {"n": len(enc), "compliant": rate(judged),
                     "passed_port": sum(e["passed"] == "port" for e in enc),
                     "passed_starboard": sum(e["passed"] == "starboard" for e in enc),
                     "own_acted": rate(e["own_acted"] for e in enc),
                     "give_way_acted": rate(e["give_way_acted"] for e in enc)}
    judged = [e["compliant"] for e in found if e["compliant"] is not None and e["type"] in JUDGED]
    out["all"] = {"n": len(found), "compliant": rate(judged)}
    return out


def aggregate(records: list[dict], seed: int = 0) -> dict:
    """Rates (Wilson) and means (bootstrap, seeded) over episode records, plus the COLREGs summary."""
    out = {"episodes": len(records), "success": rate(success(r) for r in records)}
    for key in RATES:
        out[key] = rate(r.get(key, False) for r in records)  # records written before grounding: none
    for key in MEANS:
        out[key] = mean([r[key] for r in records], seed=zlib.crc32(f"{seed}:{key}".encode()))
    out["colregs"] = colregs_summary(records)
    return out


def pooled(results: list[dict], agent: str, family_names=None, seed: int = 0) -> dict:
    """Aggregates of one agent's episodes pooled over families (all, or those named).

    Args:
        results: evaluation results (:func:`shipstudy.evaluation.runner.evaluate`).
    """
    records = [r for res in results if res["agent"] == agent
               and (family_names is None or res["family"] in family_names) for r in res["episodes"]]
    return aggregate(records, seed)


def paired_difference(results: list[dict], agent: str, other: str, key: str = "path_ratio",
                      family_names=None, seed: int = 0) -> dict:
    """Mean of ``agent``'s minus ``other``'s ``key`` over the episodes both have a value for.

    Both agents sail the same variants (same family, variant and seed), so the episodes pair up;
    the interval is a seeded bootstrap of the paired differences.

    Returns:
        ``{"n", "mean", "lo", "hi"}`` as :func:`mean`.
    """
    def values(name):
        return {(res["family"], rec["variant"]): rec[key] for res in results
                if res["agent"] == name and (family_names is None or res["family"] in family_names)
                for rec in res["episodes"] if np.isfinite(rec[key])}

    mine, theirs = values(agent), values(other)
    return mean([mine[k] - theirs[k] for k in mine if k in theirs], seed)
