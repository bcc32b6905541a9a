"""What the evaluation's numbers say about the thesis's three claims (§5.4), read by fixed rules.

:func:`reading` writes, for one agent, a plain reading of the claims, each read on the thesis's own
situations only (:data:`shipstudy.evaluation.families.THESIS_FAMILIES`; the multi-ship claim on those
with two or more other ships, the Rotterdam run), the study's additions reported beside claims 1 and
2 without entering a verdict: (1) full AI control and (2) multi-ship situations against
:data:`CLAIM_BAR` on the success rate's 95 % interval, (3) efficiency against the stricter COLREGs
agent (:data:`COLREGS_AGENT`) on the paired path ratio of the variants both reached. Where an agent
was trained more than once (:func:`shipstudy.evaluation.report.trainings`), each verdict is read on
every training too, the range over trainings is quoted, and two agents count as different only where
their intervals and their ranges over trainings do not overlap. :func:`readings` does it for several
agents, :func:`readings_markdown` with a heading each (what :func:`shipstudy.evaluation.results_markdown.write_results`
writes). Every figure quoted is computed here from the episode records.
"""

from __future__ import annotations

from shipstudy.errors import InputError
from shipstudy.evaluation.report import (
    agent_names,
    format_mean,
    format_rate,
    format_spread,
    situations,
    spread,
    trainings,
)
from shipstudy.evaluation.stats import paired_difference, pooled

CLAIM_BAR = 0.8
"""A claim on success is read as supported when the lower 95 % bound of the success rate is at
least this, and as not supported when the upper bound is below it."""
THESIS_AGENT = "irl-dqn"
"""The thesis's agent: a DQN steering by the Deep MaxEnt IRL reward."""
THESIS_AGENTS = ("irl-dqn", "irl-dqn-thesis")
"""The agents whose reading :func:`~shipstudy.evaluation.results_markdown.write_results` writes, those present."""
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


def _over_trainings(results: list[dict], agent: str, names: list[str], seed: int) -> str:
    """A sentence on the success of ``agent``'s trainings over ``names`` and the verdict read on each;
    empty for an agent trained once."""
    runs = trainings(results, agent)
    if len(runs) < 2:
        return ""
    d = spread(results, agent, names, "success", seed)
    verdicts = [_verdict(pooled(results, name, names, seed)["success"]) for name in runs]
    counted = ", ".join(f"{v} in {verdicts.count(v)}" for v in dict.fromkeys(verdicts))
    same = (f"the same in each ({verdicts[0]})" if len(set(verdicts)) == 1 else f"{counted} of them")
    return (f" Over its {len(runs)} trainings (seeds) its success there was {format_spread(d)} (mean [range]);"
            f" read on each training in turn, the verdict is {same}.")


def _apart(results: list[dict], lower: str, higher: str, names: list[str], seed: int, key: str = "success") -> bool:
    """Whether ``lower``'s rate is below ``higher``'s on ``names``: their 95 % intervals do not overlap and,
    where both were trained more than once, neither do their ranges over trainings."""
    a, b = pooled(results, lower, names, seed)[key], pooled(results, higher, names, seed)[key]
    if not a["n"] or not b["n"] or a["hi"] >= b["lo"]:
        return False
    sa, sb = spread(results, lower, names, key, seed), spread(results, higher, names, key, seed)
    return sa["n"] < 2 or sb["n"] < 2 or sa["hi"] < sb["lo"]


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
            f"claim is **{_verdict(agg['success'])}** in these runs."
            + _over_trainings(results, agent, thesis, seed) + beside)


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
        def compared(a):
            d = spread(results, a, multi, "success", seed)
            over = f" [{100 * d['lo']:.0f}-{100 * d['hi']:.0f} over {d['n']} trainings]" if d["n"] > 1 else ""
            return f"{a} {format_rate(pooled(results, a, multi, seed)['success'])}{over}"

        text += " For comparison: " + "; ".join(compared(a) for a in others) + "."
    return (text + f" Against the same bar, the claim is **{_verdict(agg['success'])}** here."
            + _over_trainings(results, agent, multi, seed) + beside)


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
    if _apart(results, agent, rival, traffic, seed):
        return text + ("Its success rate is measurably lower than the stricter agent's, and shorter "
                       "paths on the few variants it does reach are not more efficient navigation: "
                       "the claim is **not supported**.")
    if diff["n"] < 2:
        return text + "Too few episodes reached by both to compare path lengths: **not tested**."
    mine, theirs = (spread(results, a, traffic, "path_ratio", seed)["rates"] for a in (agent, rival))
    if len(mine) > 1 and len(theirs) > 1:
        text += (f"The mean path ratio of each training's reached episodes ranges {min(mine):.3f}-{max(mine):.3f} "
                 f"over {agent}'s {len(mine)} trainings and {min(theirs):.3f}-{max(theirs):.3f} over "
                 f"{rival}'s {len(theirs)}. ")
        if diff["hi"] < 0 and max(mine) >= min(theirs):
            return text + ("Shorter on the variants both reached, but the ranges over trainings overlap: "
                           "**no difference in efficiency is shown** over the trainings.")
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
