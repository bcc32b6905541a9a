"""Command line: ``python -m shipstudy ais-encounters FILE --out DIR``, an AIS file's real encounters as a family.

Reads the file (:func:`shipstudy.sim.ais.read`: any of the archives' layouts, with ``--bbox``,
``--start`` and ``--hours`` applied while reading and ``--dayfirst`` / ``--monthfirst`` for dates
whose order the file does not settle), finds its close-quarters situations and writes them as
the family ``NAME.yaml`` (:func:`shipstudy.evaluation.real_encounters.family`), with a header that
names the file, the command and the data's provenance as ``--source`` gives it. It prints what was
read, dropped and kept, and how many cases the land mask keeps against the sailed-water rule.
The shipped ``solent-ais`` family is::

    python -m shipstudy ais-encounters data/ais/SolentAIS_20160112_130211.csv --out shipstudy/scenarios \\
        --name solent-ais --source "AIS data from the Stone Soup project demos (dstl/Stone-Soup, MIT licence)"
"""

from __future__ import annotations

import shlex
from pathlib import Path

import pandas as pd

from shipstudy import config
from shipstudy.errors import InputError
from shipstudy.evaluation import real_encounters as R
from shipstudy.sim import ais_csv


def add_arguments(parser) -> None:
    """Arguments of ``python -m shipstudy ais-encounters``."""
    parser.add_argument("file", help="an AIS CSV file (the DMA's, MarineCadastre's, Kystverket's or columns "
                                     "mmsi,time,lat,lon,sog,cog: shipstudy.sim.ais_formats), or raw NMEA (.nmea)")
    parser.add_argument("--out", required=True, help="folder the family file NAME.yaml is written to")
    parser.add_argument("--name", default=None, help="the family's name (default: FILE's name, -encounters)")
    parser.add_argument("--source", default=None, help="where the data comes from and its terms, for the header")
    parser.add_argument("--bbox", default=None, metavar="W,S,E,N",
                        help="read only reports in this box: west, south, east, north [deg]; write --bbox=W,S,E,N "
                             "when west is negative")
    parser.add_argument("--start", default=None, metavar="TIME", help="read only reports from this time (UTC)")
    parser.add_argument("--hours", type=float, default=None, help="... over this many hours (default: to the end)")
    parser.add_argument("--ordered", action="store_true",
                        help="the file is in time order (the archives' daily files are): stop reading past the window")
    order = parser.add_mutually_exclusive_group()
    order.add_argument("--dayfirst", dest="order", action="store_const", const="dayfirst",
                       help="dates written as numbers give the day first (01/06/2018: 1 June)")
    order.add_argument("--monthfirst", dest="order", action="store_const", const="monthfirst",
                       help="dates written as numbers give the month first (06/01/2018: 1 June)")
    parser.add_argument("--land", choices=("coastline", "none"), default="coastline",
                        help="coastline: keep the cases whose straight line is at sea on the OpenStreetMap "
                             "coastline, and sail them with it; none: the sailed-water rule, no land")


def window(args) -> ais_csv.Window:
    """The bounding box and time window of the arguments (bad values: InputError)."""
    bbox = None
    if args.bbox is not None:
        try:
            bbox = tuple(float(v) for v in args.bbox.split(","))
        except ValueError:
            bbox = ()
        if len(bbox) != 4 or not (bbox[0] < bbox[2] and bbox[1] < bbox[3]):
            raise InputError(f"--bbox must be WEST,SOUTH,EAST,NORTH in degrees, west < east and south < north; "
                             f"got {args.bbox!r}")
    start = None
    if args.start is not None:
        try:
            start = pd.Timestamp(args.start)
        except ValueError:
            raise InputError(f"--start must be a time such as 2018-06-01T06:00, got {args.start!r}") from None
        start = start.tz_localize("UTC") if start.tzinfo is None else start.tz_convert("UTC")
    if args.hours is not None and args.hours <= 0:
        raise InputError(f"--hours must be positive, got {args.hours}")
    return ais_csv.Window(bbox, start, args.hours, args.ordered)


def ais_reference(path: Path) -> str:
    """How a scenario names an AIS file: relative to the real-data folder (:data:`config.REAL_DATA`)
    when under it, so that the family reads the repository's copy wherever it is cloned; else absolute."""
    path = Path(path).resolve()
    real = Path(config.REAL_DATA).resolve()
    return str(path.relative_to(real)) if path.is_relative_to(real) else str(path)


def _shown(path: Path) -> str:
    """``path`` as the family's header names it: relative to the repository when inside it."""
    path = path.resolve()
    return path.relative_to(config.ROOT).as_posix() if path.is_relative_to(config.ROOT) else path.name


def command(args, name: str) -> str:
    """The command line that writes the family again (the file as :func:`_shown` names it)."""
    words = ["python -m shipstudy ais-encounters", shlex.quote(_shown(Path(args.file))), "--name", name]
    for flag in ("bbox", "start", "hours"):
        if getattr(args, flag) is not None:
            words += [f"--{flag}={shlex.quote(str(getattr(args, flag)))}"]  # "=": a west longitude is negative
    words += [f"--{args.order}"] if args.order else []
    words += ["--ordered"] if args.ordered else []
    words += ["--land", "none"] if args.land == "none" else []
    return " ".join(words)


def header(args, name: str) -> str:
    """The family file's header: the file, the command, the provenance (``--source``)."""
    source = args.source or "not given (--source names it)"
    return (f"# Scenario family of cases (format: shipstudy/evaluation/families.py): the real encounters of\n"
            f"# {_shown(Path(args.file))}, written by shipstudy/evaluation/real_encounters.py as\n"
            f"# `{command(args, name)}`.\n"
            f"# Data: {source}\n"
            f"# Do not edit by hand: run the command again.\n")


def run(args) -> int:
    """Find the encounters of ``args.file`` and write them as the family ``args.name``."""
    import yaml

    name = args.name or f"{Path(args.file).stem.lower()}-encounters"
    land = None if args.land == "none" else "coastline"
    doc, counts = R.family(args.file, name, ais_reference(Path(args.file)), land, args.order, window(args))
    out = Path(args.out) / f"{name}.yaml"
    out.parent.mkdir(parents=True, exist_ok=True)
    dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)  # libyaml when built: a day's cases in seconds
    out.write_text(header(args, name) + yaml.dump(doc, Dumper=dumper, sort_keys=False, width=110))
    skipped = ", ".join(f"{n} {why}" for why, n in counts["skipped"].items()) or "none"
    rules = counts["rules"]
    print(counts["describe"])
    print(f"{counts['encounters']} encounters (both roles) found, {counts['kept']} written to {out}; skipped: "
          f"{skipped}. The land mask keeps {rules['land']} cases, the sailed-water rule {rules['water']} "
          f"({counts['both']} kept by both)")
    return 0
