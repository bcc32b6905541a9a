"""Command line: ``python -m shipstudy COMMAND ...``.

Commands (each lives in its stage's module, which provides ``add_arguments`` and ``run``):

* ``generate-data``: write the synthetic navigation school's CSV logs (:mod:`shipstudy.school`);
* ``validate``: check a folder of logs and print a summary (:mod:`shipstudy.logs`);
* ``train``: train an agent by name (:mod:`shipstudy.agents`);
* ``evaluate``: run an agent on scenarios and print the metrics table (:mod:`shipstudy.evaluate`).

Bad input (:class:`shipstudy.errors.InputError`) prints one line and exits with status 2.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from shipstudy.errors import InputError

COMMANDS = {
    "generate-data": ("shipstudy.school", "write the synthetic navigation school's CSV logs"),
    "validate": ("shipstudy.logs", "validate a folder of logs and print a summary"),
    "train": ("shipstudy.agents", "train an agent by name"),
    "evaluate": ("shipstudy.evaluate", "evaluate an agent on scenarios"),
}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m shipstudy", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for name, (module, help_text) in COMMANDS.items():
        p = sub.add_parser(name, help=help_text)
        p.set_defaults(_module=module)
        try:
            importlib.import_module(module).add_arguments(p)
        except ModuleNotFoundError as err:
            if err.name != module:
                raise
            p.set_defaults(_missing=True)
    args = parser.parse_args(argv)
    if getattr(args, "_missing", False):
        print(f"error: command {args.command!r} is not available in this version", file=sys.stderr)
        return 2
    try:
        return int(importlib.import_module(args._module).run(args) or 0)
    except InputError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
