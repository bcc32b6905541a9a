"""The README's results are the committed run's: copied from figures/results.md, never by hand."""

import json
import re

import pytest

from shipstudy import config
from shipstudy.errors import InputError
from shipstudy.evaluation import readme

RESULTS = """# Scenario evaluation

## The thesis's situations pooled, by agent (open-water)

| agent | success |
|---|---|
| a | 31 % (26-37) |

## The study's additions pooled, by agent (solent-ais)

| agent | success |
|---|---|
| a | 27 % (20-36) |

## What the numbers say about the thesis's claims, on its situations: a

**1. Full AI control.** It reached 88 of 280; the claim is **not supported** in these runs.

**2. Multi-ship situations.** It reached 30 of 30; the claim is **supported** here.

**3. More efficient than strict COLREGs.** Against the same bar, the claim is **not settled by 30 episodes** here.
"""


def test_the_readme_block_is_the_committed_results():
    expected = readme.block((config.FIGURES / "results.md").read_text(encoding="utf-8"))
    assert readme.current(config.ROOT / "README.md") == expected, \
        "README.md's results are not figures/results.md's: run `python -m shipstudy.evaluation.readme`"


def test_the_block_carries_the_tables_and_the_verdicts():
    text = readme.block(RESULTS)
    assert "| a | 31 % (26-37) |" in text and "| a | 27 % (20-36) |" in text
    assert "| agent | Full AI control | Multi-ship situations | More efficient than strict COLREGs |" in text
    assert "| a | not supported | supported | not settled by 30 episodes |" in text
    assert text.startswith(readme.BEGIN) and text.endswith(readme.END)


def test_update_replaces_only_the_block(tmp_path):
    page = tmp_path / "README.md"
    page.write_text(f"before\n{readme.BEGIN}\nold numbers\n{readme.END}\nafter\n")
    (tmp_path / "results.md").write_text(RESULTS)
    assert readme.update(page, tmp_path / "results.md")
    text = page.read_text()
    assert text.startswith("before\n") and text.endswith("\nafter\n") and "old numbers" not in text
    assert not readme.update(page, tmp_path / "results.md")


def test_a_results_file_without_its_tables_is_named():
    with pytest.raises(InputError, match="results.md: no section starting"):
        readme.block("# nothing\n", "results.md")


def test_the_readme_times_are_the_committed_runs():
    times = config.FIGURES / "study-times.json"
    expected = readme.times_block(json.loads(times.read_text()))
    assert readme.current(config.ROOT / "README.md", readme.TIMES_BEGIN, readme.TIMES_END) == expected


def test_the_times_block_reads_the_record():
    record = {"notebooks": {"04-deep-irl": {"seconds": 240.4, "slowest cells": [
        {"cell": 9, "seconds": 151.0, "first line": "ablation = sweep.run(prof)"}]}}, "total seconds": 725.0, "cpus": 2}
    text = readme.times_block(record)
    assert "| 04-deep-irl | 240 | cell 9 151 (`ablation = sweep.run(prof)`) |" in text
    assert "**725 (12 min 5 s)**" in text and "on 2 CPUs" in text


def notebook_text(stem: str) -> str:
    """Every text output of committed notebook ``NN-...`` (streams and plain-text results), joined."""
    path = next((config.ROOT / "notebooks").glob(f"{stem}-*.ipynb"))
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    return "\n".join("".join(o.get("text", "")) + "".join(o.get("data", {}).get("text/plain", ""))
                     for c in cells for o in c.get("outputs", []))


def found(pattern: str, text: str, where: str) -> tuple[str, ...]:
    match = re.search(pattern, text)
    assert match, f"{where}: no {pattern!r}"
    return match.groups()


def per_cent(groups: tuple[str, ...]) -> tuple[str, ...]:
    return (str(round(100 * float(groups[0]))),)


def whole(groups: tuple[str, ...]) -> tuple[str, ...]:
    return (str(int(float(groups[0]))),)


# (what the README's prose says, its number as groups; the committed notebook; what its output says; how the
# output's groups read as the README's)
PROSE = [
    (r"the full school keeps (\d+) of 135 \(notebook 01\)", "01", r"kept at mean grade >= 7: (\d+) of 135 runs", tuple),
    (r"a 41 km run \((\d),(\d+)-(\d),(\d+) s in the full school", "01", r"duration: (\d)(\d+)-(\d)(\d+) s", tuple),
    (r"(\d+) % of the experts' actions are \"keep\" \(notebook 02", "02", r"\nall +\d+ +\d+ +\d+ +[\d.]+ +([\d.]+)",
     per_cent),
    (r"(\d+) real close-quarters situations", "07", r"cases kept: by the land mask (\d+)", tuple),
    (r"(\d+) minutes of AIS reports in the Solent", "07", r"reports of \d+ vessels over ([\d.]+) min", whole),
]


@pytest.mark.parametrize("said, stem, output, read", PROSE, ids=[p[0][:40] for p in PROSE])
def test_a_number_in_the_readmes_prose_is_the_committed_notebooks(said, stem, output, read):
    readme_numbers = found(said, (config.ROOT / "README.md").read_text(encoding="utf-8"), "README.md")
    measured = read(found(output, notebook_text(stem), f"notebook {stem}"))
    assert readme_numbers == measured, f"README.md says {readme_numbers}, notebook {stem} {measured}"
