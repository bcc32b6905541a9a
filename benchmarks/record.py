"""A benchmark's headline figures, kept where the README reads them: ``benchmarks/results/NAME.json``.

Every benchmark prints all it measures and hands its headline rows (the hot path, the figure now, its
reference measured in the same run, their ratio, the floor an issue holds it to) to a :class:`Record`,
which writes them with the run's circumstances: the commit, whether the package or the benchmarks had
uncommitted changes, the date, the CPUs and the load average at the start and the end (these machines
are shared; the ratios, both sides measured in one run, are the figures to read).

``python benchmarks/record.py`` (the last step of ``make bench``) writes the README's benchmark table
from the files, between :data:`BEGIN` and :data:`END`; ``tests/test_benchmark_record.py`` fails when the
README's table is not that of the committed files, so a figure there is always one a run measured.
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
import time
from datetime import datetime, timezone
from pathlib import Path

from shipstudy.evaluation import readme as readme_blocks

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"
"""Where the records live (committed)."""
README = HERE.parent / "README.md"
BEGIN = "<!-- benchmarks: written by benchmarks/record.py from benchmarks/results/*.json -->"
END = "<!-- end of benchmarks -->"
COLUMNS = ("hot path", "now", "its reference, same run", "ratio", "floor")


def _git(*args: str) -> str:
    try:
        out = subprocess.run(["git", *args], cwd=HERE.parent, capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        return ""
    return out.stdout.strip()


def _cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def num(x: float, digits: int = 0) -> str:
    """``x`` with ``digits`` decimals and a space between thousands (``300 406``)."""
    return f"{x:,.{digits}f}".replace(",", " ")


def verdict(value: float, floor: float, higher_is_better: bool = True, unit: str = "") -> str:
    """``"FLOOR: **met**"`` or ``"FLOOR: **not met**"`` (``unit`` after the floor)."""
    met = value >= floor if higher_is_better else value <= floor
    return f"{num(floor, 0 if floor == int(floor) else 1)}{unit}: **{'met' if met else 'not met'}**"


class Record:
    """The headline rows of one benchmark run, written by :meth:`write` when the run ends.

    Args:
        name: the benchmark's file name without ``.py`` (the record's name).
        title: what the benchmark measures, in a few words (the README's group heading).
        arguments: the command line's arguments (default: this process's, ``sys.argv[1:]``).
    """

    def __init__(self, name: str, title: str, arguments: list[str] | None = None):
        self.name, self.title = name, title
        self.arguments = list(sys.argv[1:] if arguments is None else arguments)
        self.rows: list[dict[str, str]] = []
        self.load_start = os.getloadavg()[0]
        self.started = time.perf_counter()

    def row(self, what: str, now: str, reference: str = "", ratio: str = "", floor: str = "") -> None:
        """One row of the README's table (each cell already written as it should read)."""
        self.rows.append(dict(zip(COLUMNS, (what, now, reference, ratio, floor))))

    def write(self, folder: Path = RESULTS) -> Path:
        """``folder/NAME.json`` with the rows and the run's circumstances; its path."""
        folder.mkdir(parents=True, exist_ok=True)
        dirty = bool(_git("status", "--porcelain", "--", "shipstudy", "benchmarks", ":!benchmarks/results"))
        record = {"benchmark": self.name, "title": self.title, "commit": _git("rev-parse", "--short", "HEAD"),
                  "uncommitted changes": dirty,
                  "date": datetime.now(timezone.utc).strftime("%Y-%m-%d"), "cpus": os.cpu_count(),
                  "cpu": _cpu_model(), "load average at start": round(self.load_start, 2),
                  "load average at end": round(os.getloadavg()[0], 2),
                  "seconds": round(time.perf_counter() - self.started, 1), "arguments": self.arguments,
                  "rows": self.rows}
        path = folder / f"{self.name}.json"
        path.write_text(json.dumps(record, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
        print(f"recorded {len(self.rows)} rows in {path}")
        return path


def records(folder: Path = RESULTS) -> list[dict]:
    """The records in ``folder``, by benchmark name; a record without its fields is named."""
    out = []
    for path in sorted(folder.glob("*.json")):
        record = json.loads(path.read_text(encoding="utf-8"))
        missing = {"benchmark", "title", "commit", "rows", "cpus"} - set(record)
        if missing:
            raise ValueError(f"{path}: no {', '.join(sorted(missing))} in the record")
        for i, row in enumerate(record["rows"]):
            if set(row) != set(COLUMNS):
                raise ValueError(f"{path}: row {i} has fields {sorted(row)}, not {list(COLUMNS)}")
        out.append(record)
    return out


def block(folder: Path = RESULTS) -> str:
    """The README's benchmark block (markers included) from the records in ``folder``."""
    found = records(folder)
    lines = [BEGIN, "| benchmark | " + " | ".join(COLUMNS) + " |", "|---|" + "---|" * len(COLUMNS)]
    for r in found:
        for i, row in enumerate(r["rows"]):
            first = f"`{r['benchmark']}.py`: {r['title']}" if i == 0 else ""
            lines.append(f"| {first} | " + " | ".join(row[c] for c in COLUMNS) + " |")
    lines += ["", "Each benchmark's run:", ""]
    for r in found:
        changes = ", with uncommitted changes" if r.get("uncommitted changes") else ""
        arguments = f" `{' '.join(r['arguments'])}`" if r.get("arguments") else ""
        lines.append(f"- `{r['benchmark']}.py`{arguments}: commit {r['commit']}{changes}, {r.get('date', '?')}, "
                     f"{r['seconds']:.0f} s on {r['cpus']} CPUs ({r.get('cpu', '?')}), load average "
                     f"{r['load average at start']:.1f} at the start and {r['load average at end']:.1f} at the end")
    lines.append(END)
    return "\n".join(lines)


def current(readme: Path = README) -> str:
    """The benchmark block in ``readme``, markers included (:func:`shipstudy.evaluation.readme.current`)."""
    text = readme.read_text(encoding="utf-8")
    if not 0 <= text.find(BEGIN) < text.find(END):
        raise ValueError(f"{readme}: no benchmark block ({BEGIN!r} ... {END!r})")
    return readme_blocks.current(readme, BEGIN, END)


def update(readme: Path = README, folder: Path = RESULTS) -> bool:
    """Replace the benchmark block in ``readme`` by the records'; whether the file changed."""
    text = readme.read_text(encoding="utf-8")
    old, new = current(readme), block(folder)
    if old == new:
        return False
    readme.write_text(text.replace(old, new), encoding="utf-8")
    return True


if __name__ == "__main__":
    changed = update()
    print(f"{README}: benchmark table {'rewritten' if changed else 'already that of the records'} "
          f"({len(records())} benchmarks)")
    sys.exit(0)
