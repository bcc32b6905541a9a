"""The synthetic navigation school (thesis §3.1.1-§3.1.2): runs of students whose intent is known.

The thesis learned from 135 simulator runs by Aboa Mare navigation students, graded by two
teachers; the data are private. This package generates a school of the same shape, in the same
CSV form (``data/README.md``), whose students steer by a known intent, the ground-truth reward
of :mod:`shipstudy.school.groundtruth`:

* :mod:`~shipstudy.school.route`: the channel, a section of the Eurogeul from a real chart;
* :mod:`~shipstudy.school.traffic`: each run's exercise (start, destination, other ships);
* :mod:`~shipstudy.school.students`: look-ahead helmsmen with individual skills, and
  :class:`StudentController` to put one at the helm of the gymnasium environment;
* :mod:`~shipstudy.school.perception`: the features of predicted situations, compiled;
* :mod:`~shipstudy.school.teachers`: the two teachers' grades;
* :mod:`~shipstudy.school.writer`: the CSV files;
* :mod:`~shipstudy.school.generator`: all of it together, :func:`generate`, and the stage
  :func:`load_or_build` (``ensure_dataset`` for the folder alone).

Command line: ``python -m shipstudy generate-data --out DIR [--runs 135] [--seed 0]``.
"""

from __future__ import annotations

import argparse
import time

from shipstudy import config
from shipstudy.errors import InputError
from shipstudy.school.generator import (
    GENERATOR_VERSION,
    MANIFEST,
    ensure_dataset,
    generate,
    load_or_build,
    summary_text,
)
from shipstudy.school.students import Skill, StudentController, best_student_skill, sample_skill

__all__ = ["GENERATOR_VERSION", "MANIFEST", "Skill", "StudentController", "add_arguments",
           "best_student_skill", "ensure_dataset", "generate", "load_or_build", "run", "sample_skill",
           "summary_text"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``python -m shipstudy generate-data``."""
    prof = config.profile()
    parser.add_argument("--out", default=None,
                        help=f"dataset folder to write (default: the profile's, {config.raw_dir(prof)})")
    parser.add_argument("--runs", type=int, default=prof.n_runs,
                        help="number of runs (default: %(default)s)")
    parser.add_argument("--seed", type=int, default=prof.seed, help="seed (default: %(default)s)")
    parser.add_argument("--route-km", type=float, default=None,
                        help="own-ship route length [km] (default: the whole channel section, ~41 km)")
    parser.add_argument("--max-steps", type=int, default=None, help="cut runs after this many seconds")
    parser.add_argument("--quiet", action="store_true", help="no progress bars")


def run(args: argparse.Namespace) -> int:
    """Generate the school and print its summary."""
    if args.runs < 1:
        raise InputError(f"--runs must be at least 1, got {args.runs}")
    out = args.out or config.raw_dir(config.profile())
    start = time.perf_counter()
    summary = generate(out, args.runs, args.seed, progress=not args.quiet,
                       route_length_m=None if args.route_km is None else 1000.0 * args.route_km,
                       max_steps=args.max_steps)
    print(summary_text(summary))
    print(f"generated in {time.perf_counter() - start:.1f} s")
    return 0

