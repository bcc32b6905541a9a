"""The README's results, written from the full run's ``figures/results.md`` (never by hand).

``make study`` ends with ``python -m shipstudy.evaluation.readme``: the block between
:data:`BEGIN` and :data:`END` in ``README.md`` is replaced by :func:`block` of the results file
notebook 06 wrote (the two pooled tables and the verdict on each of the thesis's claims for each
agent read). ``tests/test_readme.py`` fails when the README's block is not that of the committed
results, so a number in the README is always the run's.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

from shipstudy import config
from shipstudy.errors import InputError

BEGIN = "<!-- results: written by shipstudy.evaluation.readme from figures/results.md -->"
END = "<!-- end of results -->"
POOLED = ("## The thesis's situations pooled", "## The study's additions pooled")
CLAIMS = "## What the numbers say about the thesis's claims, on its situations: "
VERDICT = re.compile(r"^\*\*(\d)\. ([^*]+)\.\*\*.*\*\*(not supported|supported|not tested)\*\*", re.S)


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


def update(readme: Path, results: Path) -> bool:
    """Replace the README's block by that of ``results``; True when the README changed."""
    text = readme.read_text(encoding="utf-8")
    if BEGIN not in text or END not in text:
        raise InputError(f"{readme}: no results block (a line {BEGIN!r} and a line {END!r})")
    head, rest = text.split(BEGIN, 1)
    tail = rest.split(END, 1)[1]
    new = head + block(results.read_text(encoding="utf-8")) + tail
    if new != text:
        readme.write_text(new, encoding="utf-8")
    return new != text


def current(readme: Path) -> str:
    """The README's block as it stands (markers included)."""
    text = readme.read_text(encoding="utf-8")
    start, end = text.index(BEGIN), text.index(END) + len(END)
    return text[start:end]


if __name__ == "__main__":
    readme, results = config.ROOT / "README.md", config.figure_path("results.md", config.profile("full"))
    changed = update(readme, results)
    print(f"README results {'rewritten' if changed else 'unchanged'} from {config.shown_path(results)}")
    sys.exit(0)
