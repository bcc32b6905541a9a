"""The navigation modes compared: the thesis's features, routes, routes and the channel-aware trace.

The thesis's four features cannot see a channel's edges, and its destination angle is measured
to a destination tens of kilometres ahead (§4.2.1, eq. 4.1). :mod:`shipstudy.sim.routes` adds a
route (the destination angle to the active waypoint) and the channel's edge in the D_CPA trace
(:mod:`shipstudy.features`). Which of them helps is measured here: the whole study is run again
under each mode of :data:`MODES` (:func:`shipstudy.config.navigation_variant`: the school's
students perceive the same as the agents, so the demonstrations, the learned reward and the
DQN change with the mode), holding the reward's fit settings at those selected under the base
profile, and the agents are sailed on the same variants of the same families.

Nothing is computed twice: what does not change with the mode is made once, the fingerprints
deciding (an artifact made for another mode with the same parameters and code is copied, not built
again: :func:`shipstudy.artifacts.load_or_build`, :func:`shipstudy.config.variant_paths`; so the
transition counts ``P``, sampled in open water, serve every mode), the reward selection is the base
profile's, made once, and the base mode's evaluations are the ones the table of all agents reads
(each an artifact of :func:`shipstudy.evaluation.runner.load_or_build`).

One DQN training per mode (replicate 0; the base profile's replicates are in notebook 05). The
results are those of :func:`shipstudy.evaluation.runner.evaluate_all`, each agent renamed
``AGENT · MODE`` (:func:`label`), so that every table of :mod:`shipstudy.evaluation.report` reads
them.
"""

from __future__ import annotations

from shipstudy import config
from shipstudy.evaluation import runner

MODES = ("thesis", "routes", "channel")
"""The modes compared, the thesis's first (:data:`shipstudy.sim.routes.NAVIGATIONS`)."""
AGENTS = ("irl-dqn", "expert")
"""The agents compared under every mode: the learned agent and the school's best student."""


def label(agent: str, mode: str) -> str:
    """The name of ``agent`` under navigation ``mode`` in the comparison's results."""
    return f"{agent} · {mode}"


def profiles(prof: config.Profile) -> dict[str, config.Profile]:
    """The profile of each mode: ``prof`` itself for its own mode, a variant of it for the others."""
    return {mode: config.navigation_variant(prof, mode) for mode in MODES}


def compare(prof: config.Profile | None = None, agents=AGENTS, family_names=None, episodes: int | None = None,
            seed: int | None = None, workers: int = 1, progress: bool = True) -> list[dict]:
    """Every agent of ``agents`` under every mode of :data:`MODES` on every family.

    Missing artifacts of a mode (its school, demonstrations, ``P``, reward, DQN) are built first
    (``workers`` trainings at a time).

    Returns:
        The results of :func:`shipstudy.evaluation.runner.evaluate_all`, mode after mode, each with
        its ``agent`` renamed by :func:`label` and its ``navigation`` recorded.
    """
    from shipstudy import parallel

    prof = prof or config.profile()
    variants = profiles(prof)
    learned = [a for a in agents if a != "expert"]
    if learned:  # the reward selection every mode uses, made once here (its fits on the workers)
        from shipstudy.irl import sweep

        sweep.selected_settings(prof, workers=workers, progress=progress)
    parallel.map_tasks(lambda job: _build(*job), [(v, learned) for v in variants.values()], workers,
                       desc="navigation modes", progress=progress, label=lambda job: job[0].name)
    out = []
    for mode, variant in variants.items():
        for res in runner.evaluate_all(list(agents), family_names, episodes, seed, variant, progress, workers):
            out.append({**res, "agent": label(res["agent"], mode), "navigation": mode, "profile": variant.name})
    return out


def completion(results: list[dict], family: str = "rotterdam"):
    """The channel run by agent and mode: completed (reached, no collision, never left the channel),
    collided, left the channel, grounded, timed out, each as a rate with its 95 % interval (DataFrame)."""
    import pandas as pd

    from shipstudy.evaluation import report, stats

    rows = {}
    for res in results:
        if res["family"] != family:
            continue
        recs = res["episodes"]
        rows[res["agent"]] = {
            "episodes": len(recs),
            "completed": report.format_rate(res["aggregates"]["success"]),
            "collided": report.format_rate(res["aggregates"]["collided"]),
            "left channel": report.format_rate(res["aggregates"]["left_channel"]),
            "grounded": report.format_rate(res["aggregates"]["grounded"]),
            "timed out": report.format_rate(stats.rate(r["truncated"] for r in recs)),
        }
    return pd.DataFrame.from_dict(rows, orient="index").rename_axis("agent · navigation")


def _build(prof: config.Profile, agents) -> None:
    """The agents of one mode, trained (with everything they stand on) if missing or stale."""
    from shipstudy.agents import registry

    for name in agents:
        registry.load_or_build(prof, name=name, progress=False)
