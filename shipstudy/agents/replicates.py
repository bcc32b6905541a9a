"""How a further training of an agent is named: ``NAME.rR`` is agent ``NAME`` trained again as replicate ``R``.

Replicate 0 is the agent itself (``irl-dqn``); replicate ``R > 0`` is the same agent trained with
another seed (:mod:`shipstudy.agents.registry`, ``agent-NAME-rR.npz``), and is sailed and reported
under the name ``NAME.rR`` (``irl-dqn.r1``), so that an evaluation of it is an artifact of its own and
the tables can show the spread over trainings beside the episodes' intervals
(:mod:`shipstudy.evaluation.report`). The convention lives here, with no dependency, so that the
report reads it without loading the learners.
"""

from __future__ import annotations

import re

MARK = ".r"
"""Between an agent's name and its replicate number."""

_NAMED = re.compile(r"^(?P<name>.+)\.r(?P<replicate>[1-9]\d*)$")


def replicate_name(name: str, replicate: int) -> str:
    """``NAME`` for replicate 0, ``NAME.rR`` for replicate ``R > 0``.

    Raises:
        ValueError: a negative replicate.
    """
    replicate = int(replicate)
    if replicate < 0:
        raise ValueError(f"a replicate is 0 or more, got {replicate}")
    return name if replicate == 0 else f"{name}{MARK}{replicate}"


def split_name(name: str) -> tuple[str, int]:
    """``(agent, replicate)`` of a name: ``"irl-dqn.r2" -> ("irl-dqn", 2)``, ``"irl-dqn" -> ("irl-dqn", 0)``."""
    m = _NAMED.match(name)
    return (m["name"], int(m["replicate"])) if m else (name, 0)


def base_name(name: str) -> str:
    """The agent a name is a training of (``"irl-dqn.r1" -> "irl-dqn"``)."""
    return split_name(name)[0]
