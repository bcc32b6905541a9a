"""The README's results, written from the full run's ``figures/results.md`` (never by hand).

``make study`` ends with ``python -m shipstudy.evaluation.readme``: the block between
:data:`BEGIN` and :data:`END` in ``README.md`` is replaced by :func:`block` of the results file
notebook 06 wrote (the two pooled tables and the verdict on each of the thesis's claims for each
agent read), and the block between :data:`TIMES_BEGIN` and :data:`TIMES_END` by the times the run
recorded (``figures/study-times.json``, :mod:`shipstudy.notebooks`). ``tests/test_readme.py``
fails when a block is not that of the committed files, so a number in the README is always the run's.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

from shipstudy import config
from shipstudy.errors import InputError

BEGIN = "<!-- results: written by shipstudy.evaluation.readme from figures/results.md -->"
END = "<!-- end of results -->"
TIMES_BEGIN = "<!-- times: written by shipstudy.evaluation.readme from figures/study-times.json -->"
TIMES_END = "<!-- end of times -->"
POOLED = ("## The thesis's situations pooled", "## The study's additions pooled")
CLAIMS = "## What the numbers say about the thesis's claims, on its situations: "
VERDICT = re.compile(r"^\*\*(\d)\. ([^*]+)\.\*\*.*"
                     r"\*\*(not supported|supported|not tested|not settled by \d+ episodes)\*\*", re.S)


def sections(text: str) -> dict[str, str]:
    """``{heading line: body}`` of every ``## `` section of a results file."""
    out, heading = {}, None
    for line in text.splitlines():
        if line.startswith("## "):
            heading = line
            out[heading] = []
        elif heading is not None:
            out[heading].append(line)
    return {h: "\n".join(body).strip() for h, body in out.items()}


def block(text: str, source: str = "figures/results.md") -> str:
    """The README's results block (markers included) from the text of a results file."""
    found = sections(text)
    parts = [BEGIN]
    for prefix in POOLED:
        heading = next((h for h in found if h.startswith(prefix)), None)
        if heading is None:
            raise InputError(f"{source}: no section starting {prefix!r}")
        parts += [f"**{heading[3:]}**", "", found[heading], ""]
    verdicts = []
    for heading, body in found.items():
        if heading.startswith(CLAIMS):
            agent = heading[len(CLAIMS):]
            claims = {}
            for paragraph in body.split("\n\n"):
                m = VERDICT.match(paragraph.strip())
                if m:
                    claims[m.group(2)] = m.group(3)
            verdicts.append((agent, claims))
    if verdicts:
        names = list(verdicts[0][1])
        parts += ["**The thesis's three claims, read on its situations by fixed rules** (the readings"
                  f" themselves are in [`{source}`]({source})):", "",
                  "| agent | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
        parts += [f"| {agent} | " + " | ".join(c.get(n, "-") for n in names) + " |" for agent, c in verdicts]
        parts.append("")
    parts.append(END)
    return "\n".join(parts)


def times_block(record: dict) -> str:
    """The README's table of the committed run's times (markers included) from ``study-times.json``."""
    rows = ["| notebook | seconds | its slowest cells [s] |", "|---|---|---|"]
    for name, t in record["notebooks"].items():
        cells = "; ".join(f"cell {c['cell']} {c['seconds']:.0f} (`{c['first line'].strip()}`)"
                          for c in t["slowest cells"])
        rows.append(f"| {name} | {t['seconds']:.0f} | {cells} |")
    total = record["total seconds"]
    rows.append(f"| **all** | **{total:.0f} ({int(total // 60)} min {total % 60:.0f} s)** | on {record['cpus']} CPUs |")
    return "\n".join([TIMES_BEGIN, *rows, TIMES_END])


def _replace(text: str, begin: str, end: str, new: str, where: Path) -> str:
    if begin not in text or end not in text:
        raise InputError(f"{where}: no block (a line {begin!r} and a line {end!r})")
    head, rest = text.split(begin, 1)
    return head + new + rest.split(end, 1)[1]


def update(readme: Path, results: Path, times: Path | None = None) -> bool:
    """Replace the README's results block by that of ``results`` (and its times block by that of
    ``times``, when given); True when the README changed."""
    text = readme.read_text(encoding="utf-8")
    new = _replace(text, BEGIN, END, block(results.read_text(encoding="utf-8")), readme)
    if times is not None:
        new = _replace(new, TIMES_BEGIN, TIMES_END, times_block(json.loads(times.read_text())), readme)
    if new != text:
        readme.write_text(new, encoding="utf-8")
    return new != text


def current(readme: Path, begin: str = BEGIN, end: str = END) -> str:
    """The README's block between ``begin`` and ``end`` as it stands (markers included)."""
    text = readme.read_text(encoding="utf-8")
    start, stop = text.index(begin), text.index(end) + len(end)
    return text[start:stop]


if __name__ == "__main__":
    full = config.profile("full")
    readme, results = config.ROOT / "README.md", config.figure_path("results.md", full)
    changed = update(readme, results, config.figure_path("study-times.json", full))
    print(f"README results {'rewritten' if changed else 'unchanged'} from {config.shown_path(results)}")
    sys.exit(0)
