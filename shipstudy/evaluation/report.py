"""The evaluation's results as tables, markdown and a plain reading of the thesis's claims (thesis §5.3, §5.4).

Every table puts the thesis's own situations first (fig. 5.5 a-d and the Rotterdam run of
fig. 5.6, :data:`shipstudy.evaluation.families.THESIS_FAMILIES`) and this study's additions after
(:data:`~shipstudy.evaluation.families.ADDED_FAMILIES`). Tables (pandas DataFrames of display
strings: rates in percent with their 95 % Wilson interval, means with their 95 % bootstrap
interval) are made from :func:`shipstudy.evaluation.runner.evaluate`'s results:
:func:`pooled_table` (each agent pooled over the thesis's situations, then over the additions),
:func:`table` (one row per agent and family), :func:`pivot`, :func:`colregs_table`; per recorded
episode, :func:`episodes_frame` and :func:`encounters_frame`. What the numbers say about the thesis's three claims is
read by :mod:`shipstudy.evaluation.claims`; :mod:`shipstudy.evaluation.results_markdown` writes the tables and
those readings as ``figures/results.md``; :func:`json_safe` makes results ready for JSON.

**Trainings.** Results may hold further trainings of an agent (``NAME.rR``,
:mod:`shipstudy.agents.replicates`): the tables keep one row per agent, its first training's episodes
(with their intervals), and put beside them the mean and the range over its trainings
(:func:`spread`, written ``96 % [94-97]``: square brackets for a range over trainings, round ones for
an interval over episodes). The readings quote the range, read each claim's verdict on every
training, and call two agents different only where their intervals *and* their ranges over
trainings do not overlap.
"""

from __future__ import annotations

import numpy as np

from shipstudy.agents.replicates import split_name
from shipstudy.evaluation import colregs, families
from shipstudy.evaluation.metrics import episode_record
from shipstudy.evaluation.stats import JUDGED, pooled
from shipstudy.sim.episode import Episode, outcome

# --- tables -----------------------------------------------------------------------------------

MEAN_COLUMNS = {"min_distance_m": ("min dist [m]", 0), "min_dcpa_m": ("min D_CPA [m]", 0),
                "time_to_destination_s": ("time [s]", 0), "path_ratio": ("path ratio", 3),
                "rudder_changes_per_min": ("rudder / min", 1)}
"""Display name and decimals of each mean in the tables."""


def format_rate(d: dict) -> str:
    """``"83 % (44-97)"``: a rate in percent with its interval; ``-`` when nothing was counted."""
    if not d["n"]:
        return "-"
    return f"{100 * d['rate']:.0f} % ({100 * d['lo']:.0f}-{100 * d['hi']:.0f})"


def format_mean(d: dict, digits: int) -> str:
    """``"1.05 (1.02-1.09)"``, ``"-0.15 (-0.34 to -0.02)"``: a mean with its interval; ``-`` when
    there are no values."""
    if not d["n"]:
        return "-"
    text = f"{d['mean']:.{digits}f}"
    if not np.isfinite(d["lo"]):
        return text
    dash = " to " if d["lo"] < 0 else "-"
    return text + f" ({d['lo']:.{digits}f}{dash}{d['hi']:.{digits}f})"


def summary_row(agg: dict) -> dict[str, str]:
    """One table row of display strings from :func:`aggregate`'s output."""
    row = {"episodes": str(agg["episodes"]), "success": format_rate(agg["success"]),
           "reached": format_rate(agg["reached"]), "collided": format_rate(agg["collided"]),
           "left channel": format_rate(agg["left_channel"]), "grounded": format_rate(agg["grounded"])}
    for key, (label, digits) in MEAN_COLUMNS.items():
        row[label] = format_mean(agg[key], digits)
    row["COLREGs"] = format_rate(agg["colregs"]["all"]["compliant"])
    return row


def agent_names(results: list[dict]) -> list[str]:
    """The agents in ``results``, in the order they first appear; a further training (``NAME.rR``) is
    left out where its agent is there (it is one of that agent's :func:`trainings`)."""
    present = {r["agent"] for r in results}
    return list(dict.fromkeys(r["agent"] for r in results
                              if not split_name(r["agent"])[1] or split_name(r["agent"])[0] not in present))


def trainings(results: list[dict], agent: str) -> list[str]:
    """The names under which ``agent``'s trainings are in ``results``: ``agent`` itself first, then
    ``agent.r1``, ``agent.r2`` ... by replicate."""
    names = {r["agent"] for r in results if split_name(r["agent"])[0] == agent}
    return sorted(names, key=lambda n: split_name(n)[1])


def spread(results: list[dict], agent: str, family_names=None, key: str = "success", seed: int = 0) -> dict:
    """One pooled figure of every training of ``agent`` (:func:`trainings`) over ``family_names`` (all: None):
    a rate (``success``, ``collided`` ...: its share) or a mean (``path_ratio`` ...: over the episodes that have it).

    Returns:
        ``{"n": trainings, "rates": [...], "mean", "lo": smallest, "hi": largest}`` (``rates``: each training's
        figure, a share in 0-1 or a mean; the trainings with nothing counted left out).
    """
    rates = []
    for name in trainings(results, agent):
        d = pooled(results, name, family_names, seed)[key]
        if d["n"]:
            rates.append(d["rate"] if "rate" in d else d["mean"])
    if not rates:
        return {"n": 0, "rates": [], "mean": float("nan"), "lo": float("nan"), "hi": float("nan")}
    return {"n": len(rates), "rates": rates, "mean": float(np.mean(rates)), "lo": min(rates), "hi": max(rates)}


def format_spread(d: dict) -> str:
    """``"95 % [93-96]"``: the mean rate over trainings and their range; ``-`` for fewer than two trainings."""
    if d["n"] < 2:
        return "-"
    return f"{100 * d['mean']:.0f} % [{100 * d['lo']:.0f}-{100 * d['hi']:.0f}]"


def _spread_row(results: list[dict], agent: str, names, seed: int) -> dict[str, str]:
    """The pooled table's columns over ``agent``'s trainings."""
    d = spread(results, agent, names, "success", seed)
    return {"trainings": str(max(d["n"], 1)), "success over trainings": format_spread(d),
            "collided over trainings": format_spread(spread(results, agent, names, "collided", seed))}


def situations(results: list[dict]) -> dict[str, list[str]]:
    """The families in ``results`` by group, the thesis's situations first
    (:func:`shipstudy.evaluation.families.split`: ``{"thesis": [...], "added": [...], ...}``)."""
    return families.split(r["family"] for r in results)


def _by_group(results: list[dict], row) -> dict[tuple[str, str], dict]:
    """``{(group, agent): row(agent, group's families)}`` for every group an agent sailed."""
    return {(group, a): row(a, names) for group, names in situations(results).items()
            for a in agent_names(results)
            if any(r["agent"] == a and r["family"] in names for r in results)}


def _frame(rows: dict[tuple[str, str], dict]):
    import pandas as pd

    index = pd.MultiIndex.from_tuples(list(rows), names=["situations", "agent"])
    return pd.DataFrame(list(rows.values()), index=index).fillna("-")


def pooled_table(results: list[dict], seed: int = 0):
    """Each agent's episodes pooled over the thesis's situations, then over the study's additions
    (then over any other scenario files): one row per (situations, agent), in that order; the rates are
    those of the agent's first training, with the mean and range of success and collision over its
    trainings beside them (:func:`spread`; ``-`` for an agent trained once or not trained)."""
    def row(agent, names):
        cells = summary_row(pooled(results, agent, names, seed))
        head = {k: cells.pop(k) for k in ("episodes", "success")}
        return {**head, **_spread_row(results, agent, names, seed), **cells}

    return _frame(_by_group(results, row))


def table(results: list[dict]):
    """The metrics table, one row per (agent, family), the thesis's families first (DataFrame of
    display strings).

    Args:
        results: from :func:`evaluate` / :func:`evaluate_all`.
    """
    import pandas as pd

    order = [f for names in situations(results).values() for f in names]
    names = agent_names(results)
    rows = sorted((r for r in results if r["agent"] in names),
                  key=lambda r: (names.index(r["agent"]), order.index(r["family"])))
    index = pd.MultiIndex.from_tuples([(r["agent"], r["family"]) for r in rows],
                                      names=["agent", "family"])
    return pd.DataFrame([summary_row(r["aggregates"]) for r in rows], index=index)


def pivot(results: list[dict], key: str = "success"):
    """One rate (``success``, ``reached``, ``collided``, ``left_channel``, ``grounded``) by agent and family, the
    thesis's families first."""
    import pandas as pd

    cells = {(r["agent"], r["family"]): format_rate(r["aggregates"][key]) for r in results}
    fams = [f for names in situations(results).values() for f in names]
    return pd.DataFrame([[cells.get((a, f), "") for f in fams] for a in agent_names(results)],
                        index=pd.Index(agent_names(results), name="agent"), columns=fams)


def pivot_spread(results: list[dict], key: str = "success"):
    """One rate by agent and family, mean and range over each agent's trainings (:func:`format_spread`),
    for the agents trained more than once."""
    import pandas as pd

    fams = [f for names in situations(results).values() for f in names]
    agents = [a for a in agent_names(results) if len(trainings(results, a)) > 1]
    return pd.DataFrame([[format_spread(spread(results, a, [f], key)) for f in fams] for a in agents],
                        index=pd.Index(agents, name="agent"), columns=fams)


def _colregs_row(c: dict) -> dict[str, str]:
    row = {kind: format_rate(c[kind]["compliant"]) if kind in c else "-" for kind in JUDGED}
    if "head-on" in c:
        row["head-on passed port / stbd"] = (f"{c['head-on']['passed_port']} / "
                                             f"{c['head-on']['passed_starboard']}")
    if "crossing-give-way" in c:
        row["give-way acted"] = format_rate(c["crossing-give-way"]["own_acted"])
    row["all judged"] = format_rate(c["all"]["compliant"])
    return row


def colregs_table(results: list[dict], seed: int = 0):
    """COLREGs by agent, pooled over the thesis's situations, then over the additions: compliance
    per encounter type and passing sides, one row per (situations, agent)."""
    return _frame(_by_group(results, lambda a, names: _colregs_row(
        pooled(results, a, names, seed)["colregs"])))


def episodes_frame(episodes: list[Episode]):
    """One row of metrics per recorded episode (pandas DataFrame, numbers rounded for reading)."""
    import pandas as pd

    rows = []
    for ep in episodes:
        rec = episode_record(ep)
        rows.append({"scenario": rec["scenario"], "outcome": outcome(ep),
                     "time [s]": rec["steps"] * ep.track.dt, "min dist [m]": rec["min_distance_m"],
                     "min D_CPA [m]": rec["min_dcpa_m"], "path ratio": rec["path_ratio"],
                     "rudder / min": rec["rudder_changes_per_min"],
                     "encounters": len(rec["encounters"]),
                     "COLREGs compliant": sum(e["compliant"] is True for e in rec["encounters"])})
    return pd.DataFrame(rows).set_index("scenario").round(
        {"min dist [m]": 0, "min D_CPA [m]": 0, "path ratio": 3, "rudder / min": 1})


def encounters_frame(episode: Episode):
    """The COLREGs encounters of one episode, one row per other ship met (pandas DataFrame)."""
    import pandas as pd

    rows = [e.to_dict() for e in colregs.encounters(episode.track)]
    columns = list(colregs.Encounter.__dataclass_fields__)
    return pd.DataFrame(rows, columns=columns).set_index("ship").round(
        {"onset_s": 0, "cpa_s": 0, "distance_m": 0})


def markdown(df) -> str:
    """A DataFrame as a GitHub markdown table (index included), without extra packages."""
    names = [n or "" for n in df.index.names]
    header = names + [str(c) for c in df.columns]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for idx, row in zip(df.index, df.itertuples(index=False)):
        keys = list(idx) if isinstance(idx, tuple) else [idx]
        lines.append("| " + " | ".join(str(v) for v in [*keys, *row]) + " |")
    return "\n".join(lines)


# --- JSON ------------------------------------------------------------------------------------

def json_safe(obj):
    """``obj`` with NaN and infinities replaced by None and NumPy scalars by Python ones."""
    if isinstance(obj, dict):
        return {k: json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [json_safe(v) for v in obj]
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return float(obj) if np.isfinite(obj) else None
    return obj
