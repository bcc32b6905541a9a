"""Command line of the agents stage: ``python -m shipstudy train --agent NAME [--steps N] [--seed S]`` (thesis §4.2.3).

Trains (or builds) one agent of :mod:`shipstudy.agents.registry` unless its artifact is up to
date, and prints where it went and how it did.
"""

from __future__ import annotations

import argparse

from shipstudy import config
from shipstudy.agents import registry
from shipstudy.errors import InputError


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``python -m shipstudy train``."""
    names = ", ".join(registry.AGENT_NAMES + registry.EXTRA_AGENTS)
    parser.add_argument("--agent", required=True,
                        help=f"one of {names} (irl-dqn-thesis: on the reward fitted in the thesis's conditions; "
                             "penttinen: the earlier agent as the thesis describes it, penttinen-cpa: its "
                             "stronger CPA-triggered variant)")
    parser.add_argument("--steps", type=int, default=None,
                        help="DQN training budget in simulator steps (default: the profile's dqn_steps)")
    parser.add_argument("--seed", type=int, default=None, help="training seed (default: from the profile's seed)")
    parser.add_argument("--force", action="store_true", help="train again even if an up-to-date artifact exists")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def run(args: argparse.Namespace) -> int:
    """Train the agent and print where it went and how it did. Bad input: InputError."""
    registry.check_name(args.agent)
    if args.steps is not None and args.steps < 1:
        raise InputError(f"--steps must be a positive number of simulator steps, got {args.steps}")
    prof = config.profile()
    _, record = registry.build(args.agent, prof, args.steps, args.seed, args.force, progress=not args.quiet)
    path = registry.artifact_path(args.agent, prof)
    print(f"{args.agent}: {path if args.agent != 'expert' else 'nothing to train (the school model)'}")
    for key, value in (record or {}).get("meta", {}).items():
        print(f"  {key}: {value}")
    return 0
