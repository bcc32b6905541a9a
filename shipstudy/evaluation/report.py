"""The evaluation's results as tables, markdown and a plain reading of the thesis's claims (thesis §5.3, §5.4).

Tables (pandas DataFrames of display strings: rates in percent with their 95 % Wilson interval,
means with their 95 % bootstrap interval) are made from :func:`shipstudy.evaluation.runner.evaluate`'s
results: :func:`table` (one row per agent and family, or per agent pooled), :func:`pivot`,
:func:`colregs_table`; per recorded episode, :func:`episodes_frame` and :func:`encounters_frame`.
:func:`reading` writes what the numbers say about the thesis's three claims, by the fixed rules of
:data:`CLAIM_BAR` and non-overlapping intervals; :func:`write_results` writes it all as markdown,
:func:`json_safe` makes results ready for JSON.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from shipstudy import config
from shipstudy.evaluation import colregs
from shipstudy.evaluation.metrics import episode_record
from shipstudy.evaluation.stats import JUDGED, paired_difference, pooled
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
           "left channel": format_rate(agg["left_channel"])}
    for key, (label, digits) in MEAN_COLUMNS.items():
        row[label] = format_mean(agg[key], digits)
    row["COLREGs"] = format_rate(agg["colregs"]["all"]["compliant"])
    return row


def table(results: list[dict], by_agent: bool = False, seed: int = 0):
    """The metrics table (pandas DataFrame of display strings).

    Args:
        results: from :func:`evaluate` / :func:`evaluate_all`.
        by_agent: pool each agent's episodes over all families (one row per agent) instead of
            one row per (agent, family).
    """
    import pandas as pd

    if by_agent:
        agents = list(dict.fromkeys(r["agent"] for r in results))
        rows = {a: summary_row(pooled(results, a, seed=seed)) for a in agents}
        return pd.DataFrame.from_dict(rows, orient="index").rename_axis("agent")
    index = pd.MultiIndex.from_tuples([(r["agent"], r["family"]) for r in results],
                                      names=["agent", "family"])
    return pd.DataFrame([summary_row(r["aggregates"]) for r in results], index=index)


def pivot(results: list[dict], key: str = "success"):
    """One rate (``success``, ``reached``, ``collided``, ``left_channel``) by agent and family."""
    import pandas as pd

    cells = {(r["agent"], r["family"]): format_rate(r["aggregates"][key]) for r in results}
    agents = list(dict.fromkeys(a for a, _ in cells))
    fams = list(dict.fromkeys(f for _, f in cells))
    return pd.DataFrame([[cells.get((a, f), "") for f in fams] for a in agents],
                        index=pd.Index(agents, name="agent"), columns=fams)


def colregs_table(results: list[dict], seed: int = 0):
    """COLREGs by agent, pooled over families: compliance per encounter type and passing sides."""
    import pandas as pd

    rows = {}
    for a in dict.fromkeys(r["agent"] for r in results):
        c = pooled(results, a, seed=seed)["colregs"]
        row = {kind: format_rate(c[kind]["compliant"]) if kind in c else "-" for kind in JUDGED}
        if "head-on" in c:
            row["head-on passed port / stbd"] = (f"{c['head-on']['passed_port']} / "
                                                 f"{c['head-on']['passed_starboard']}")
        if "crossing-give-way" in c:
            row["give-way acted"] = format_rate(c["crossing-give-way"]["own_acted"])
        row["all judged"] = format_rate(c["all"]["compliant"])
        rows[a] = row
    return pd.DataFrame.from_dict(rows, orient="index").rename_axis("agent").fillna("-")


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


# --- the thesis's claims, read from the numbers ---------------------------------------------------

CLAIM_BAR = 0.8
"""A claim on success is read as supported when the lower 95 % bound of the success rate is at
least this, and as not supported when the upper bound is below it."""
THESIS_AGENT = "irl-dqn"
"""The thesis's agent: a DQN steering by the Deep MaxEnt IRL reward."""


def _verdict(d: dict) -> str:
    if not d["n"]:
        return "not tested (no episodes)"
    if d["lo"] >= CLAIM_BAR:
        return "supported"
    if d["hi"] < CLAIM_BAR:
        return "not supported"
    return f"not settled by {d['n']} episodes"


def _pct(d: dict) -> str:
    return f"{d['k']} of {d['n']} ({format_rate(d)})"


def _claim_control(results: list[dict], agent: str, seed: int) -> str:
    agg = pooled(results, agent, seed=seed)
    mine = [r for r in results if r["agent"] == agent]
    worst = min(mine, key=lambda r: r["aggregates"]["success"]["rate"])
    return (f"**1. Full AI control.** {agent} steered alone, by rudder only, in {agg['episodes']} "
            f"episodes over {len(mine)} families. It reached its destination without collision or "
            f"leaving the channel in {_pct(agg['success'])}; it collided in "
            f"{_pct(agg['collided'])} and left the channel in {_pct(agg['left_channel'])}. Its "
            f"weakest family was {worst['family']} ({format_rate(worst['aggregates']['success'])}). "
            f"Read against a bar of {100 * CLAIM_BAR:.0f} % success at the lower 95 % bound, the "
            f"claim is **{_verdict(agg['success'])}** in these runs.")


def _claim_multi(results: list[dict], agent: str, seed: int) -> str:
    multi = sorted({r["family"] for r in results if r["vessels"] >= 2})
    if not multi:
        return "**2. Multi-ship situations.** Not tested: no family with two or more other ships."
    agg = pooled(results, agent, multi, seed)
    text = (f"**2. Multi-ship situations.** On {', '.join(multi)} ({agg['episodes']} episodes), "
            f"{agent} succeeded in {_pct(agg['success'])} and collided in {_pct(agg['collided'])}; "
            f"its mean smallest distance to another ship was "
            f"{format_mean(agg['min_distance_m'], 0)} m.")
    others = [a for a in dict.fromkeys(r["agent"] for r in results) if a != agent]
    if others:
        text += " For comparison: " + "; ".join(
            f"{a} {format_rate(pooled(results, a, multi, seed)['success'])}" for a in others) + "."
    return text + f" Against the same bar, the claim is **{_verdict(agg['success'])}** here."


def _claim_efficiency(results: list[dict], agent: str, seed: int) -> str:
    head = "**3. More efficient than strict COLREGs.** "
    traffic = sorted({r["family"] for r in results if r["vessels"] >= 1})
    aggs = {a: pooled(results, a, traffic, seed) for a in dict.fromkeys(r["agent"] for r in results)}
    rivals = {a: g for a, g in aggs.items() if a != agent and g["colregs"]["all"]["compliant"]["n"]}
    if not rivals or not traffic:
        return head + "Not tested: it needs other agents' encounters to compare with."
    ref = max(rivals, key=lambda a: rivals[a]["colregs"]["all"]["compliant"]["rate"])
    me, them = aggs[agent]["colregs"]["all"]["compliant"], aggs[ref]["colregs"]["all"]["compliant"]
    text = (f"{head}In the families with traffic, the most COLREGs-compliant other agent is {ref}: "
            f"compliance {format_rate(them)}, against {format_rate(me)} for {agent}; success "
            f"{format_rate(aggs[ref]['success'])} against {format_rate(aggs[agent]['success'])}. ")
    if not me["n"] or them["rate"] <= me["rate"]:
        return text + (f"No other agent follows the rules more closely than {agent}, so there is no "
                       "stricter agent to be more efficient than: **not tested** here.")
    diff = paired_difference(results, agent, ref, "path_ratio", traffic, seed)
    text += (f"On the {diff['n']} variants both reached, {agent}'s path ratio minus {ref}'s is "
             f"{format_mean(diff, 3)}. ")
    if aggs[agent]["success"]["hi"] < aggs[ref]["success"]["lo"]:
        return text + ("Its success rate is measurably lower than the stricter agent's, and shorter "
                       "paths on the few variants it does reach are not more efficient navigation: "
                       "the claim is **not supported**.")
    if diff["n"] < 2:
        return text + "Too few episodes reached by both to compare path lengths: **not tested**."
    if diff["hi"] < 0:
        return text + ("Its paths are measurably shorter than the stricter agent's: the claim is "
                       "**supported** on path length.")
    if diff["lo"] > 0:
        return text + "Its paths are measurably longer: the claim is **not supported**."
    return text + "The interval holds 0: **no difference in efficiency is shown**."


def reading(results: list[dict], agent: str = THESIS_AGENT, seed: int = 0) -> str:
    """A plain reading of the thesis's three claims, written from the numbers in ``results``.

    Every figure quoted is computed here from the episode records; the verdicts follow the
    stated rules (:data:`CLAIM_BAR`, non-overlapping 95 % intervals), nothing else.
    """
    if agent not in {r["agent"] for r in results}:
        agent = results[0]["agent"]
    return "\n\n".join([_claim_control(results, agent, seed), _claim_multi(results, agent, seed),
                        _claim_efficiency(results, agent, seed)])


def write_results(results: list[dict], prof: config.Profile | None = None, path=None,
                  agent: str = THESIS_AGENT) -> Path:
    """Write the comparison tables and the reading as markdown (default ``figure_path("results.md")``)."""
    prof = prof or config.profile()
    path = Path(path) if path is not None else config.figure_path("results.md", prof)
    seed = results[0]["seed"] if results else prof.seed
    parts = [
        "# Scenario evaluation (thesis §5.3, §5.4)",
        f"Written by `shipstudy.evaluation.report.write_results` (notebook 06), profile `{prof.name}`, seed "
        f"{seed}. Rates are in percent with 95 % Wilson intervals, means with 95 % bootstrap "
        "intervals; success = reached without collision or leaving the channel.",
        "## All families pooled, by agent", markdown(table(results, by_agent=True, seed=seed)),
        "## Success by agent and family", markdown(pivot(results, "success")),
        "## COLREGs compliance by encounter type (rules 13-17)", markdown(colregs_table(results, seed)),
        "## Every agent on every family", markdown(table(results)),
        "## What the numbers say about the thesis's claims", reading(results, agent, seed),
    ]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n\n".join(parts) + "\n")
    return path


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
