"""Stage artifacts that record the parameters that made them, so a stale one is rebuilt.

An artifact is a ``.npz`` file of arrays beside a ``.json`` file holding the parameters (and
anything else worth keeping, such as timings). :func:`load_or_build` reuses an artifact only
when its recorded parameters equal the ones asked for; otherwise it builds it again.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Callable

import numpy as np


def _canonical(params: dict) -> str:
    return json.dumps(params, sort_keys=True, default=str)


def save(path: Path, arrays: dict[str, np.ndarray], params: dict, meta: dict | None = None) -> None:
    """Write ``path`` (.npz) with ``arrays`` and ``path`` .json with ``params`` and ``meta``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(path, **arrays)
    record = {"params": json.loads(_canonical(params)), "meta": meta or {}}
    path.with_suffix(".json").write_text(json.dumps(record, indent=2, sort_keys=True, default=str))


def read_params(path: Path) -> dict | None:
    """The parameters recorded beside an artifact, or None if it has none."""
    side = Path(path).with_suffix(".json")
    if not side.exists() or not Path(path).exists():
        return None
    return json.loads(side.read_text())


def load(path: Path) -> tuple[dict[str, np.ndarray], dict]:
    """Arrays and record (``{"params": ..., "meta": ...}``) of an artifact."""
    with np.load(path, allow_pickle=False) as z:
        arrays = {k: z[k] for k in z.files}
    return arrays, read_params(path)


def is_fresh(path: Path, params: dict) -> bool:
    """True when the artifact exists and was made with exactly these parameters."""
    record = read_params(path)
    return record is not None and _canonical(record["params"]) == _canonical(params)


def load_or_build(
    path: Path,
    params: dict,
    build: Callable[[], tuple[dict[str, np.ndarray], dict]],
    verbose: bool = True,
) -> tuple[dict[str, np.ndarray], dict]:
    """Load the artifact at ``path`` if it was made with ``params``, else build and save it.

    Args:
        path: the ``.npz`` file.
        params: everything that determines the artifact's content (seed included).
        build: called with no arguments; returns ``(arrays, meta)``.

    Returns:
        ``(arrays, record)`` as :func:`load` does.
    """
    path = Path(path)
    if is_fresh(path, params):
        return load(path)
    if verbose:
        why = "missing" if read_params(path) is None else "stale (made with other parameters)"
        print(f"building {path.name}: artifact {why}")
    arrays, meta = build()
    save(path, arrays, params, meta)
    return load(path)
