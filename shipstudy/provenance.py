"""What made the committed outputs: the study's inputs as they were when a full run wrote them.

A full ``make study`` rewrites the committed notebooks and figures. At its end (when every notebook
ran and no input changed during the run) :func:`write` stores ``figures/provenance.json``: the
SHA-256 of every input a result can depend on, namely the package's source and data files, the
notebooks' code cells, the shipped real data (``data/charts/``, ``data/ais/``; ``data/land/`` is a
cache of rasters made from the pinned roaring-landmask, left out), and
the CPU arithmetic in effect (:mod:`shipstudy.determinism`). :func:`changed` lists what differs
from the files as they are now; ``tests/test_provenance.py`` fails on any, so committed outputs
that the committed code would not make are a red test, not a silent difference.

A notebook's outputs are not inputs (only its code cells are hashed), so the run that writes them
does not change its own record.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from shipstudy import config, determinism

FILE = "provenance.json"
SHIPPED_DATA = ("data/charts", "data/ais")
"""Folders of real data under the repository that the study reads (issue 22)."""


def _digest(content: bytes) -> str:
    return hashlib.sha256(content.replace(b"\r\n", b"\n")).hexdigest()


def _notebook_code(path: Path) -> bytes:
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    return "\n\x00\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code").encode()


def inputs(root: Path | None = None) -> dict[str, str]:
    """``{path relative to the repository: sha256}`` of every input (see the module docstring)."""
    root = Path(root or config.ROOT)
    out = {}
    for path in sorted((root / "shipstudy").rglob("*")):
        if path.is_file() and "__pycache__" not in path.parts and path.suffix not in (".pyc", ".nbi", ".nbc"):
            out[path.relative_to(root).as_posix()] = _digest(path.read_bytes())
    for path in sorted((root / "notebooks").glob("[0-9][0-9]-*.ipynb")):
        out[path.relative_to(root).as_posix() + " (code cells)"] = _digest(_notebook_code(path))
    for folder in SHIPPED_DATA:
        for path in sorted((root / folder).rglob("*")):
            if path.is_file():
                out[path.relative_to(root).as_posix()] = _digest(path.read_bytes())
    return out


def record(root: Path | None = None) -> dict:
    """What :func:`write` stores: the inputs and the arithmetic."""
    return {"arithmetic": determinism.in_effect(), "inputs": inputs(root)}


def path_for(prof: config.Profile | None = None) -> Path:
    """``figures/provenance.json`` for the full profile, ``figures/PROFILE/provenance.json`` else."""
    return config.figure_path(FILE, prof)


def write(prof: config.Profile | None = None, made: dict | None = None) -> Path:
    """Store ``made`` (default: :func:`record` now) for the profile's outputs; returns the file."""
    path = path_for(prof)
    made = made or record()
    path.write_text(json.dumps({"profile": (prof or config.profile()).name, **made}, indent=1, sort_keys=True) + "\n")
    return path


def changed(path: Path | None = None, root: Path | None = None) -> list[str]:
    """The inputs that differ between the stored record and the files now (empty when none), each
    as ``"PATH: edited"``, ``"PATH: new"`` or ``"PATH: removed"``, and the arithmetic if it differs;
    ``["no record at PATH"]`` when there is none."""
    path = Path(path or path_for(config.profile("full")))
    if not path.exists():
        return [f"no record at {config.shown_path(path)}"]
    stored = json.loads(path.read_text())
    now = record(root)
    out = [f"{k}: edited" for k in sorted(stored["inputs"].keys() & now["inputs"].keys())
           if stored["inputs"][k] != now["inputs"][k]]
    out += [f"{k}: new" for k in sorted(now["inputs"].keys() - stored["inputs"].keys())]
    out += [f"{k}: removed" for k in sorted(stored["inputs"].keys() - now["inputs"].keys())]
    if stored["arithmetic"] != now["arithmetic"]:
        out.append(f"the CPU arithmetic: made under {stored['arithmetic']}, now {now['arithmetic']}")
    return out
