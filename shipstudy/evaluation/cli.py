"""Command line of the evaluation: ``python -m shipstudy evaluate --agent NAME --scenario FAMILY`` (thesis §5.3).

Sails one agent (by name, :mod:`shipstudy.agents.registry`) on one family, a scenario file or
``all`` shipped families (:func:`shipstudy.evaluation.runner.evaluate`), prints the metrics table
(:func:`shipstudy.evaluation.report.table`) and, with ``--json OUT``, keeps every episode's record.
"""

from __future__ import annotations

import json
from pathlib import Path

from shipstudy import config
from shipstudy.errors import InputError
from shipstudy.evaluation import families, report, runner


def resolve_families(spec: str) -> list:
    """The families a ``--scenario`` argument names: ``all``, a shipped name or a YAML file."""
    return [families.load(n) for n in families.names()] if spec == "all" else [families.load(spec)]


def add_arguments(parser) -> None:
    """Arguments of ``python -m shipstudy evaluate``."""
    parser.add_argument("--agent", required=True,
                        help="agent name, as shipstudy.agents.registry knows it (e.g. irl-dqn, expert)")
    parser.add_argument("--scenario", required=True, metavar="FILE_OR_FAMILY",
                        help="a scenario or family YAML file, a shipped family name "
                             f"({', '.join(families.names())}), or 'all'")
    parser.add_argument("--episodes", type=int, default=None,
                        help="episodes per family (default: the profile's eval_episodes, times "
                             "the family's episode_fraction)")
    parser.add_argument("--seed", type=int, default=None, help="default: the profile's seed")
    parser.add_argument("--json", default=None, metavar="OUT",
                        help="write every episode's record and the aggregates to this JSON file")


def run(args) -> int:
    """Evaluate one agent, print the table, optionally write the JSON. Bad input: InputError."""
    prof = config.profile()
    family_list = resolve_families(args.scenario)  # a bad file fails before any agent is trained
    if args.episodes is not None and args.episodes < 1:
        raise InputError(f"--episodes must be at least 1, got {args.episodes}")
    agent = runner.load_agent(args.agent, prof)
    results = [runner.evaluate(agent, f, args.episodes, args.seed, prof) for f in family_list]
    with_index = report.table(results).droplevel("agent")
    print(f"agent {agent.name}, profile {prof.name}, seed {results[0]['seed']}")
    print(with_index.to_string())
    if args.json:
        out = Path(args.json)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(report.json_safe({"agent": agent.name, "profile": prof.name,
                                                    "results": results}), indent=1) + "\n")
        print(f"wrote {out}")
    return 0
