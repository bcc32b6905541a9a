"""Benchmark: the unit tests' time, and their ten slowest tests (issue 26: each made faster or justified).

Runs ``make test-unit``'s command (``pytest tests -n auto --dist loadfile``) under the test profile
(``quick``, whatever ``$PROFILE`` says: ``make bench`` runs the benchmarks under the full one) with a
JUnit XML report, and records the suite's wall time against the sum of its tests' own times (the
speed-up of the parallel workers), then the ten slowest tests, each with its share of the tests'
time. The README says, test by test, why each of the slowest needs the time it takes
(``tests/test_benchmark_record.py`` fails when one of the recorded ten is not named there). The
quick school is made first, so that its one-off making is not counted, and the tests of the
benchmark records (``tests/test_benchmark_record.py``, which read the record this run is about to
write) are left out. Run:
``.venv/bin/python benchmarks/suite.py``.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path

from record import Record  # benchmarks/record.py, beside this file

SLOWEST = 10
"""How many of the slowest tests are recorded."""
ROOT = Path(__file__).resolve().parent.parent
RECORD_TESTS = "tests/test_benchmark_record.py"
"""Left out of the run: they check the records, this one among them."""


def case_id(case: ET.Element) -> str:
    """``tests/test_file.py::test_name[param]`` of a JUnit ``testcase`` element."""
    module = case.get("classname", "").replace(".", "/")
    return f"{module}.py::{case.get('name')}"


def read_report(path: Path) -> list[tuple[str, float, str]]:
    """``(test id, seconds, outcome)`` of every test case in a JUnit XML report."""
    out = []
    for case in ET.parse(path).getroot().iter("testcase"):
        outcome = next((child.tag for child in case if child.tag in ("failure", "error", "skipped")), "passed")
        out.append((case_id(case), float(case.get("time", 0.0)), outcome))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--profile", default="quick", help="the test profile (default: quick, as make test)")
    profile = parser.parse_args().profile
    env = {**os.environ, "PROFILE": profile}
    subprocess.run([sys.executable, "-c", "from shipstudy import config, school; "
                    f"school.ensure_dataset(config.profile({profile!r}), progress=False)"], env=env, check=True)
    record = Record("suite", f"the unit tests (`make test-unit`, PROFILE={profile})")
    with tempfile.TemporaryDirectory() as tmp:
        report = Path(tmp) / "report.xml"
        start = time.perf_counter()
        command = [sys.executable, "-m", "pytest", "tests", "-q", "-n", "auto", "--dist", "loadfile",
                   "-p", "no:cacheprovider", f"--ignore={RECORD_TESTS}", f"--junitxml={report}"]
        done = subprocess.run(command, cwd=ROOT, env=env)
        seconds = time.perf_counter() - start
        cases = read_report(report)
    if done.returncode != 0:
        sys.exit(f"the unit tests did not pass (exit {done.returncode}): no record written")
    total = sum(s for _, s, _ in cases)
    passed = sum(o == "passed" for _, _, o in cases)
    print(f"{len(cases)} tests ({passed} passed) in {seconds:.0f} s on {os.cpu_count()} CPUs; "
          f"their own times add to {total:.0f} s")
    record.row(f"the whole suite, {len(cases)} tests, one worker per CPU", f"{seconds:.0f} s",
               f"the tests' own times added: {total:.0f} s", f"{total / seconds:.2f} (the workers' speed-up)")
    slowest = sorted(cases, key=lambda c: -c[1])[:SLOWEST]
    for rank, (name, s, _) in enumerate(slowest, 1):
        print(f"{rank:2d}. {s:6.1f} s  {name}")
        record.row(f"slowest {rank}: `{name}`", f"{s:.1f} s", f"{100 * s / total:.1f} % of the tests' time")
    record.write()


if __name__ == "__main__":
    main()
