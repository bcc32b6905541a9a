"""Running the study's notebooks: ``python -m shipstudy.notebooks NB ...`` executes them in order.

The committed notebooks hold the outputs of the full run (``PROFILE=full``), which rewrites them in
place; any other profile writes its executed copies to ``PROFILE/`` beside them
(``notebooks/quick/``, ignored by git), as figures go to ``figures/PROFILE/``. The kernels run with
progress bars off (:data:`shipstudy.progress.QUIET_VARIABLE`): a committed output is for readers,
not a log. A run of every notebook records what made its outputs (:mod:`shipstudy.provenance`).
Also small helpers the notebooks share (the versions cell).
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
from contextlib import contextmanager
from pathlib import Path

from shipstudy import config, progress

TIMES_FILE = "study-times.json"
"""Where a run of every notebook records how long each took (under ``figures/``, ``figures/PROFILE/``)."""


def versions() -> dict[str, str]:
    """Versions of Python and the study's main packages, for the last cell of each notebook."""
    import importlib
    import platform

    import shipstudy

    out = {"python": platform.python_version(), "shipstudy": shipstudy.__version__}
    for name in ("numpy", "pandas", "torch", "gymnasium", "pyproj", "matplotlib"):
        out[name] = importlib.import_module(name).__version__
    return out


def _kernel_config(sockets: str):
    """Kernel settings: on POSIX, talk to the kernel over Unix sockets in the folder ``sockets``.

    With the default TCP transport, kernel ports are chosen free and bound a moment later, and a
    kernel started right after another can find one taken (ipykernel's heartbeat then fails to
    bind); Unix sockets in a fresh folder cannot collide, and stay on this machine.
    """
    from traitlets.config import Config

    settings = Config()
    if os.name == "posix":
        settings.KernelManager.transport = "ipc"
        settings.KernelManager.ip = str(Path(sockets) / "kernel")
    return settings


@contextmanager
def _quiet_kernels():
    """Set :data:`shipstudy.progress.QUIET_VARIABLE` while kernels start (they inherit it), then put it back."""
    before = os.environ.get(progress.QUIET_VARIABLE)
    os.environ[progress.QUIET_VARIABLE] = "1"
    try:
        yield
    finally:
        if before is None:
            del os.environ[progress.QUIET_VARIABLE]
        else:
            os.environ[progress.QUIET_VARIABLE] = before


def executed_path(path: str | Path, profile_name: str | None = None) -> Path:
    """Where the executed copy of the notebook at ``path`` is written.

    Args:
        path: the notebook, e.g. ``notebooks/04-deep-irl.ipynb``.
        profile_name: the run profile; ``None`` reads ``$PROFILE`` (see :func:`shipstudy.config.profile`).

    Returns:
        ``path`` itself for the full profile (the committed notebooks are the full run's), else
        ``PROFILE/`` beside it: ``notebooks/quick/04-deep-irl.ipynb``.
    """
    name = config.profile(profile_name).name
    path = Path(path)
    return path if name == "full" else path.parent / name / path.name


CELL_TIMEOUT_S = 6 * 3600
"""The longest a code cell may run before the runner gives up [s]: notebook 05's trainings take over an
hour of a full study from an empty ``data/`` on two cores (``figures/study-times.json`` records each run's
slowest cells; ``tests/test_notebooks.py`` keeps this at least twice the slowest recorded)."""


def execute(paths: list[str], timeout: int = CELL_TIMEOUT_S, report_s: float = 5.0) -> None:
    """Execute each notebook top to bottom under ``$PROFILE``, printing the time each took.

    The kernel runs in the notebook's own folder and inherits ``$PROFILE``, with every progress bar
    off (:data:`shipstudy.progress.QUIET_VARIABLE` set for it and the workers it starts); the
    executed notebook is written to :func:`executed_path` (in place only for the full profile). Each code cell that
    takes at least ``report_s`` seconds is reported as it finishes (its number, time and first
    line), so a long run shows where it is and where the time goes. A notebook whose cell fails
    is not written.
    """
    import nbformat
    from nbclient import NotebookClient

    from shipstudy import provenance

    targets = [executed_path(path) for path in paths]  # an unknown $PROFILE fails here, before any run
    start = time.perf_counter()
    before = provenance.record()
    times = {}
    for path, target in zip(paths, targets):
        t0 = time.perf_counter()
        print(f"executing {path} ...", flush=True)
        nb = nbformat.read(path, as_version=4)
        n_code = sum(c.cell_type == "code" for c in nb.cells)
        clock, slow = {}, []

        def started(cell, cell_index, **_):
            clock["cell"] = time.perf_counter()

        def executed(cell, cell_index, **_):
            seconds = time.perf_counter() - clock.get("cell", t0)
            if seconds >= report_s:
                number = sum(c.cell_type == "code" for c in nb.cells[:cell_index + 1])
                first = next((line for line in cell.source.splitlines()
                              if line.strip() and not line.startswith("#")), "")
                print(f"  cell {number}/{n_code}: {seconds:5.0f} s  {first[:70]}", flush=True)
                slow.append({"cell": number, "seconds": round(seconds, 1), "first line": first[:70]})

        with tempfile.TemporaryDirectory() as sockets, _quiet_kernels():
            NotebookClient(nb, timeout=timeout, kernel_name="python3", config=_kernel_config(sockets),
                           resources={"metadata": {"path": str(Path(path).parent)}},
                           on_cell_start=started, on_cell_executed=executed).execute()
        nb.metadata.pop("widgets", None)  # ipywidgets' saved state: an earlier run's progress bars
        target.parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(nb, target)
        print(f"  done in {time.perf_counter() - t0:.0f} s, written to {target}", flush=True)
        times[Path(path).stem] = {"seconds": round(time.perf_counter() - t0, 1),
                                  "slowest cells": sorted(slow, key=lambda c: -c["seconds"])[:3]}
    total = time.perf_counter() - start
    print(f"all {len(paths)} notebooks in {total:.0f} s")
    if _record_provenance(paths, before):
        _record_times(times, total)


def _record_times(times: dict, total: float) -> None:
    """``figures/[PROFILE/]study-times.json``: each notebook's seconds and its slowest cells, the total,
    the machine's CPU count (the README's time table is written from it, :mod:`shipstudy.evaluation.readme`)."""
    import json

    path = config.figure_path(TIMES_FILE)
    path.write_text(json.dumps({"notebooks": times, "total seconds": round(total, 1), "cpus": os.cpu_count()},
                               indent=1) + "\n")


def _record_provenance(paths: list[str], before: dict) -> bool:
    """Write :mod:`shipstudy.provenance`'s record when every notebook ran and no input changed meanwhile."""
    from shipstudy import provenance

    everything = {p.resolve() for p in (config.ROOT / "notebooks").glob("[0-9][0-9]-*.ipynb")}
    if {Path(p).resolve() for p in paths} != everything:
        print("provenance not written: not every notebook ran")
        return False
    if provenance.record() != before:
        print("provenance not written: the study's inputs changed during the run (run it again)")
        return False
    print(f"provenance written to {config.shown_path(provenance.write(config.profile(), before))}")
    return True


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: [PROFILE=quick] python -m shipstudy.notebooks NOTEBOOK.ipynb ...")
    execute(sys.argv[1:])
