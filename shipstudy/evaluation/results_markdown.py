"""The evaluation's results page, ``figures/results.md`` (notebook 06): every table and the readings of the claims.

:func:`write_results` writes the tables of :mod:`shipstudy.evaluation.report` (the pooled tables, the
success by family and its spread over trainings, COLREGs, every agent on every family) and the
readings of :mod:`shipstudy.evaluation.claims`, the thesis's situations first in every table. The
README's results are copied from this page (:mod:`shipstudy.evaluation.readme`).
"""

from __future__ import annotations

from pathlib import Path

from shipstudy import config
from shipstudy.evaluation import claims, families
from shipstudy.evaluation.report import colregs_table, markdown, pivot, pivot_spread, pooled_table, situations, table


def write_results(results: list[dict], prof: config.Profile | None = None, path=None,
                  agents=None, rival: str | None = None) -> Path:
    """Write the comparison tables and the readings as markdown (default
    ``figure_path("results.md")``): the thesis's situations first in every table, then a reading
    of the claims (:func:`shipstudy.evaluation.claims.readings_markdown`) for each of ``agents``
    (default :data:`~shipstudy.evaluation.claims.THESIS_AGENTS`) in the results (the first agent when
    none is), the efficiency claim against ``rival`` (default :data:`~shipstudy.evaluation.claims.COLREGS_AGENT`)."""
    agents = claims.THESIS_AGENTS if agents is None else agents
    rival = claims.COLREGS_AGENT if rival is None else rival
    prof = prof or config.profile()
    path = Path(path) if path is not None else config.figure_path("results.md", prof)
    seed = results[0]["seed"] if results else prof.seed
    groups = situations(results)
    pooled_df = pooled_table(results, seed)
    parts = [
        "# Scenario evaluation (thesis §5.3, §5.4)",
        f"Written by `shipstudy.evaluation.results_markdown.write_results` (notebook 06), profile `{prof.name}`, seed "
        f"{seed}. Rates are in percent with 95 % Wilson intervals, means with 95 % bootstrap "
        "intervals; success = reached without collision or leaving the channel. The thesis's own "
        "situations (fig. 5.5 a-d, the Rotterdam run of fig. 5.6) come first in every table, the "
        "situations this study adds after; the claims are read on the thesis's situations. A trained "
        "agent's rates are those of its first training; beside them, the mean and [range] over its "
        "trainings (seeds), where it has more than one.",
    ]
    for group, names in groups.items():
        parts += [f"## {families.SITUATIONS[group].capitalize()} pooled, by agent ({', '.join(names)})",
                  markdown(pooled_df.xs(group, level="situations"))]
    parts += [
        "## Success by agent and family (the thesis's situations first)",
        markdown(pivot(results, "success")),
    ]
    spread_df = pivot_spread(results, "success")
    if len(spread_df):
        parts += ["## Success by agent and family over the trainings (mean [range] over each agent's trainings)",
                  markdown(spread_df)]
    parts += [
        "## COLREGs compliance by encounter type (rules 13-17)", markdown(colregs_table(results, seed)),
        "## Every agent on every family", markdown(table(results)),
    ]
    parts.append(claims.readings_markdown(results, agents, seed, rival))
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n\n".join(parts) + "\n")
    return path
