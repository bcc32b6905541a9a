"""Command line: ``python -m shipstudy COMMAND ...``.

Commands (each lives in its stage's command-line module, which provides ``add_arguments`` and ``run``):

* ``generate-data``: write the synthetic navigation school's CSV logs (:mod:`shipstudy.school`);
* ``validate``: check a folder of logs and print a summary (:mod:`shipstudy.demos.validate`);
* ``train``: train an agent by name (:mod:`shipstudy.agents.cli`);
* ``evaluate``: run an agent on scenarios and print the metrics table (:mod:`shipstudy.evaluation.cli`);
* ``ais-encounters``: write the real close-quarters situations of an AIS file as a scenario family
  (:mod:`shipstudy.evaluation.ais_cli`).

Bad input (:class:`shipstudy.errors.InputError`) prints one line and exits with status 2.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from shipstudy.errors import InputError

COMMANDS = {
    "generate-data": ("shipstudy.school", "write the synthetic navigation school's CSV logs"),
    "validate": ("shipstudy.demos.validate", "validate a folder of logs and print a summary"),
    "train": ("shipstudy.agents.cli", "train an agent by name"),
    "evaluate": ("shipstudy.evaluation.cli", "evaluate an agent on scenarios"),
    "ais-encounters": ("shipstudy.evaluation.ais_cli", "write an AIS file's encounters as a scenario family"),
}


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = argparse.ArgumentParser(prog="python -m shipstudy", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    chosen = next((a for a in argv if not a.startswith("-")), None)
    for name, (module, help_text) in COMMANDS.items():
        p = sub.add_parser(name, help=help_text)
        if name == chosen:  # import only the chosen command's stage: one broken stage breaks no other
            importlib.import_module(module).add_arguments(p)
    args = parser.parse_args(argv)
    try:
        return int(importlib.import_module(COMMANDS[args.command][0]).run(args) or 0)
    except InputError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
