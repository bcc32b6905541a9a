"""Running the study's notebooks: ``python -m shipstudy.notebooks NB ...`` executes them in order, in place.

Also small helpers the notebooks share (the versions cell).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path


def versions() -> dict[str, str]:
    """Versions of Python and the study's main packages, for the last cell of each notebook."""
    import platform

    import gymnasium, matplotlib, numpy, pandas, pyproj, torch  # noqa: E401

    import shipstudy

    out = {"python": platform.python_version()}
    for mod in (shipstudy, numpy, pandas, torch, gymnasium, pyproj, matplotlib):
        out[mod.__name__] = mod.__version__
    return out


def execute(paths: list[str], timeout: int = 3600) -> None:
    """Execute each notebook top to bottom in place, printing the time each took."""
    import nbformat
    from nbclient import NotebookClient

    start = time.perf_counter()
    for path in paths:
        t0 = time.perf_counter()
        print(f"executing {path} ...", flush=True)
        nb = nbformat.read(path, as_version=4)
        NotebookClient(nb, timeout=timeout, kernel_name="python3",
                       resources={"metadata": {"path": str(Path(path).parent)}}).execute()
        nbformat.write(nb, path)
        print(f"  done in {time.perf_counter() - t0:.0f} s", flush=True)
    print(f"all {len(paths)} notebooks in {time.perf_counter() - start:.0f} s")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: python -m shipstudy.notebooks NOTEBOOK.ipynb ...")
    execute(sys.argv[1:])
