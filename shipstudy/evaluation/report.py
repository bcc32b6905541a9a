"""The evaluation's results as tables, markdown and a plain reading of the thesis's claims (thesis §5.3, §5.4).

Every table puts the thesis's own situations first (fig. 5.5 a-d and the Rotterdam run of
fig. 5.6, :data:`shipstudy.evaluation.families.THESIS_FAMILIES`) and this study's additions after
(:data:`~shipstudy.evaluation.families.ADDED_FAMILIES`). Tables (pandas DataFrames of display
strings: rates in percent with their 95 % Wilson interval, means with their 95 % bootstrap
interval) are made from :func:`shipstudy.evaluation.runner.evaluate`'s results:
:func:`pooled_table` (each agent pooled over the thesis's situations, then over the additions),
:func:`table` (one row per agent and family), :func:`pivot`, :func:`colregs_table`; per recorded
episode, :func:`episodes_frame` and :func:`encounters_frame`. :func:`reading` writes what the
numbers say about the thesis's three claims, read on the thesis's situations only, by the fixed
rules of :data:`CLAIM_BAR` and non-overlapping intervals (:func:`readings`: for several agents,
:func:`readings_markdown`: with a heading each); :func:`write_results` writes it all as markdown,
:func:`json_safe` makes results ready for JSON.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from shipstudy import config
from shipstudy.errors import InputError
from shipstudy.evaluation import colregs, families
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
           "left channel": format_rate(agg["left_channel"]), "grounded": format_rate(agg["grounded"])}
    for key, (label, digits) in MEAN_COLUMNS.items():
        row[label] = format_mean(agg[key], digits)
    row["COLREGs"] = format_rate(agg["colregs"]["all"]["compliant"])
    return row


def agent_names(results: list[dict]) -> list[str]:
    """The agents in ``results``, in the order they first appear."""
    return list(dict.fromkeys(r["agent"] for r in results))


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
    (then over any other scenario files): one row per (situations, agent), in that order."""
    return _frame(_by_group(results, lambda a, names: summary_row(pooled(results, a, names, seed))))


def table(results: list[dict]):
    """The metrics table, one row per (agent, family), the thesis's families first (DataFrame of
    display strings).

    Args:
        results: from :func:`evaluate` / :func:`evaluate_all`.
    """
    import pandas as pd

    order = [f for names in situations(results).values() for f in names]
    names = agent_names(results)
    rows = sorted(results, key=lambda r: (names.index(r["agent"]), order.index(r["family"])))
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


# --- the thesis's claims, read from the numbers ---------------------------------------------------

CLAIM_BAR = 0.8
"""A claim on success is read as supported when the lower 95 % bound of the success rate is at
least this, and as not supported when the upper bound is below it."""
THESIS_AGENT = "irl-dqn"
"""The thesis's agent: a DQN steering by the Deep MaxEnt IRL reward."""
THESIS_AGENTS = ("irl-dqn", "irl-dqn-thesis")
"""The agents whose reading :func:`write_results` writes, those present in the results."""
COLREGS_AGENT = "penttinen"
"""The earlier agent built to follow COLREGs strictly, that the thesis's efficiency claim is
made against (§5.4: Penttinen's DQN)."""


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


def _families(results: list[dict], agent: str, group: str, min_vessels: int = 0) -> list[str]:
    """The families of ``group`` (``"thesis"``, ``"added"``) that ``agent`` sailed, with at least
    ``min_vessels`` other ships, in table order."""
    mine = [r for r in results if r["agent"] == agent and r["vessels"] >= min_vessels]
    return situations(mine).get(group, [])


def _beside(results: list[dict], agent: str, names: list[str], seed: int) -> str:
    """A sentence on the study's additions ``names``, reported beside a claim but not read."""
    if not names:
        return ""
    agg = pooled(results, agent, names, seed)
    return (f" Beside the verdict, on the study's additions ({', '.join(names)}; "
            f"{agg['episodes']} episodes), {agent} succeeded in {_pct(agg['success'])} and collided "
            f"in {_pct(agg['collided'])}; they do not enter it.")


def _claim_control(results: list[dict], agent: str, seed: int) -> str:
    head = "**1. Full AI control.** "
    thesis = _families(results, agent, "thesis")
    beside = _beside(results, agent, _families(results, agent, "added"), seed)
    if not thesis:
        return head + f"{agent} sailed none of the thesis's situations: **not tested**." + beside
    agg = pooled(results, agent, thesis, seed)
    mine = [r for r in results if r["agent"] == agent and r["family"] in thesis]
    worst = min(mine, key=lambda r: r["aggregates"]["success"]["rate"])
    return (f"{head}On the thesis's situations ({', '.join(thesis)}), {agent} steered alone, by "
            f"rudder only, in {agg['episodes']} episodes. It reached its destination without "
            f"collision or leaving the channel in {_pct(agg['success'])}; it collided in "
            f"{_pct(agg['collided'])} and left the channel in {_pct(agg['left_channel'])}. Its "
            f"weakest family was {worst['family']} ({format_rate(worst['aggregates']['success'])}). "
            f"Read against a bar of {100 * CLAIM_BAR:.0f} % success at the lower 95 % bound, the "
            f"claim is **{_verdict(agg['success'])}** in these runs." + beside)


def _claim_multi(results: list[dict], agent: str, seed: int) -> str:
    head = "**2. Multi-ship situations.** "
    multi = _families(results, agent, "thesis", min_vessels=2)
    beside = _beside(results, agent, _families(results, agent, "added", min_vessels=2), seed)
    if not multi:
        return (head + "None of the thesis's situations with two or more other ships (the "
                "Rotterdam run, fig. 5.6) is in these results: **not tested**." + beside)
    agg = pooled(results, agent, multi, seed)
    text = (f"{head}On the thesis's multi-vessel situation ({', '.join(multi)}; {agg['episodes']} "
            f"episodes), {agent} succeeded in {_pct(agg['success'])} and collided in "
            f"{_pct(agg['collided'])}; its mean smallest distance to another ship was "
            f"{format_mean(agg['min_distance_m'], 0)} m.")
    others = [a for a in agent_names(results) if a != agent and _families(results, a, "thesis", 2)]
    if others:
        text += " For comparison: " + "; ".join(
            f"{a} {format_rate(pooled(results, a, multi, seed)['success'])}" for a in others) + "."
    return text + f" Against the same bar, the claim is **{_verdict(agg['success'])}** here." + beside


def _claim_efficiency(results: list[dict], agent: str, seed: int, rival: str) -> str:
    head = "**3. More efficient than strict COLREGs.** "
    traffic = _families(results, agent, "thesis", min_vessels=1)
    aggs = {a: pooled(results, a, traffic, seed) for a in (agent, rival)}
    if rival == agent or not traffic or not aggs[rival]["colregs"]["all"]["compliant"]["n"]:
        return head + (f"It needs the encounters of the earlier COLREGs agent, {rival}, on the "
                       f"thesis's situations with traffic, to compare {agent} with: **not tested**.")
    me, them = aggs[agent]["colregs"]["all"]["compliant"], aggs[rival]["colregs"]["all"]["compliant"]
    text = (f"{head}On the thesis's situations with traffic ({', '.join(traffic)}), the earlier "
            f"COLREGs agent {rival} complied in {format_rate(them)} of its judged encounters, "
            f"against {format_rate(me)} for {agent}; success {format_rate(aggs[rival]['success'])} "
            f"against {format_rate(aggs[agent]['success'])}. ")
    if not me["n"] or them["rate"] <= me["rate"]:
        return text + (f"{rival} follows the rules no more closely than {agent}, so it is no "
                       "stricter agent to be more efficient than: **not tested** here.")
    diff = paired_difference(results, agent, rival, "path_ratio", traffic, seed)
    text += (f"On the {diff['n']} variants both reached, {agent}'s path ratio minus {rival}'s is "
             f"{format_mean(diff, 3)}. ")
    if aggs[agent]["success"]["hi"] < aggs[rival]["success"]["lo"]:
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


def reading(results: list[dict], agent: str = THESIS_AGENT, seed: int = 0,
            rival: str = COLREGS_AGENT) -> str:
    """A plain reading of the thesis's three claims for ``agent``, on the thesis's situations.

    Every figure quoted is computed here from the episode records; the verdicts follow the
    stated rules (:data:`CLAIM_BAR`, non-overlapping 95 % intervals), nothing else. Each claim is
    read on the thesis's situations only (:data:`~shipstudy.evaluation.families.THESIS_FAMILIES`;
    the multi-ship claim on those with two or more other ships, the Rotterdam run); the study's
    additions are reported beside claims 1 and 2 and do not enter a verdict.

    Args:
        agent: the agent read.
        rival: the stricter COLREGs agent of the efficiency claim (:data:`COLREGS_AGENT`).

    Raises:
        InputError: ``agent`` has no results.
    """
    if agent not in agent_names(results):
        raise InputError(f"no results for agent {agent!r} to read the claims on; the results hold "
                         f"{', '.join(agent_names(results)) or 'no agent'}")
    return "\n\n".join([_claim_control(results, agent, seed), _claim_multi(results, agent, seed),
                         _claim_efficiency(results, agent, seed, rival)])


def readings(results: list[dict], agents=THESIS_AGENTS, seed: int = 0,
             rival: str = COLREGS_AGENT) -> dict[str, str]:
    """``{agent: reading(results, agent, seed, rival)}`` for those of ``agents`` in ``results``,
    in the order given (a single name will do)."""
    present = agent_names(results)
    agents = (agents,) if isinstance(agents, str) else agents
    return {a: reading(results, a, seed, rival) for a in agents if a in present}


def readings_markdown(results: list[dict], agents=THESIS_AGENTS, seed: int = 0,
                      rival: str = COLREGS_AGENT, level: int = 2) -> str:
    """:func:`readings` as markdown, a heading of ``level`` before each agent's; the first agent
    in the results is read when none of ``agents`` is there."""
    texts = readings(results, agents, seed, rival)
    if not texts and results:
        texts = readings(results, agent_names(results)[:1], seed, rival)
    return "\n\n".join(f"{'#' * level} What the numbers say about the thesis's claims, on its "
                       f"situations: {a}\n\n{text}" for a, text in texts.items())


def write_results(results: list[dict], prof: config.Profile | None = None, path=None,
                  agents=THESIS_AGENTS, rival: str = COLREGS_AGENT) -> Path:
    """Write the comparison tables and the readings as markdown (default
    ``figure_path("results.md")``): the thesis's situations first in every table, then a reading
    of the claims for each of ``agents`` in the results (the first agent when none is)."""
    prof = prof or config.profile()
    path = Path(path) if path is not None else config.figure_path("results.md", prof)
    seed = results[0]["seed"] if results else prof.seed
    groups = situations(results)
    pooled_df = pooled_table(results, seed)
    parts = [
        "# Scenario evaluation (thesis §5.3, §5.4)",
        f"Written by `shipstudy.evaluation.report.write_results` (notebook 06), profile `{prof.name}`, seed "
        f"{seed}. Rates are in percent with 95 % Wilson intervals, means with 95 % bootstrap "
        "intervals; success = reached without collision or leaving the channel. The thesis's own "
        "situations (fig. 5.5 a-d, the Rotterdam run of fig. 5.6) come first in every table, the "
        "situations this study adds after; the claims are read on the thesis's situations.",
    ]
    for group, names in groups.items():
        parts += [f"## {families.SITUATIONS[group].capitalize()} pooled, by agent ({', '.join(names)})",
                  markdown(pooled_df.xs(group, level="situations"))]
    parts += [
        "## Success by agent and family (the thesis's situations first)",
        markdown(pivot(results, "success")),
        "## COLREGs compliance by encounter type (rules 13-17)", markdown(colregs_table(results, seed)),
        "## Every agent on every family", markdown(table(results)),
    ]
    parts.append(readings_markdown(results, agents, seed, rival))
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
