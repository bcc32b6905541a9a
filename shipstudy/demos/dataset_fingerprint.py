"""A dataset's fingerprint: one hash of its run files, recorded by every artifact made from it (thesis §4.2.5).

The demonstrations (and what is made from them) record :func:`fingerprint` of the dataset they were
read from, so that an edited, added or removed run makes them stale, whatever the folder is called.
The files of a dataset are those :mod:`shipstudy.demos.logs` reads: the three CSV files of every run
folder. (The study's bookkeeping for the logs of thesis §3.1.1.)
"""

from __future__ import annotations

import hashlib
from pathlib import Path

from shipstudy import filecache
from shipstudy.demos.logs import DYNAMICS_FILE, LOG_FILE, TRAFFIC_FILE, run_folders


def fingerprint(path: Path) -> str:
    """SHA-256 of the dataset's run files (names and bytes): changes whenever the data change.

    Hashed once per process while no file's inode, size or times change (the full school is 266 MB,
    a quarter second, checked by every load of the demonstrations; :func:`shipstudy.filecache.cached_on_files`):
    a file changed within :data:`shipstudy.filecache.SETTLE_S` before the hashing is hashed again next
    time (its times may not tell a later edit).
    """
    names = tuple(f"{folder.name}/{name}" for folder in run_folders(path)
                  for name in (DYNAMICS_FILE, TRAFFIC_FILE, LOG_FILE))
    return _hash(Path(path).resolve(), names)


@filecache.cached_on_files(lambda root, names: [root / name for name in names], maxsize=8)
def _hash(root: Path, names: tuple[str, ...]) -> str:
    """SHA-256 over each file's name and bytes (a missing file: its name alone)."""
    h = hashlib.sha256()
    for name in names:
        h.update(f"{name}\n".encode())
        if (root / name).is_file():
            h.update((root / name).read_bytes())
    return h.hexdigest()
