"""The study's notebook runner: reports slow cells, leaves a failed notebook alone, and writes in
place only for the full profile (a quick run's notebooks go to ``PROFILE/`` beside them, ignored);
its kernels show no progress bar, and the committed notebooks hold none, nor a machine's folder."""

import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import nbformat
import pytest
from nbclient.exceptions import CellExecutionError

from shipstudy import config, notebooks


def write(path, *sources):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# a notebook")]
    nb.cells += [nbformat.v4.new_code_cell(s) for s in sources]
    nbformat.write(nb, path)
    return path


def test_execute_writes_outputs_and_reports_slow_cells(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("PROFILE", "full")
    path = write(tmp_path / "a.ipynb", "print(6 * 7)", "# waits\nimport time\ntime.sleep(0.3)")
    notebooks.execute([str(path)], report_s=0.2)
    out = capsys.readouterr().out
    assert "cell 2/2:" in out and "import time" in out and "cell 1/2" not in out
    cells = nbformat.read(path, as_version=4).cells
    assert cells[1].outputs[0]["text"] == "42\n"


@pytest.mark.parametrize("profile_name", ["full", "quick"])
def test_a_failing_notebook_is_not_written(tmp_path, monkeypatch, profile_name):
    monkeypatch.setenv("PROFILE", profile_name)
    path = write(tmp_path / "b.ipynb", "x = 1", "raise ValueError('broken cell')")
    before = path.read_bytes()
    with pytest.raises(CellExecutionError, match="broken cell"):
        notebooks.execute([str(path)])
    assert path.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["b.ipynb"]  # no quick/ copy either


def test_a_quick_run_leaves_the_notebook_alone_and_writes_beside_it(tmp_path, monkeypatch):
    monkeypatch.setenv("PROFILE", "quick")
    folder = tmp_path / "notebooks"
    folder.mkdir()
    path = write(folder / "00-tiny.ipynb", "import os\nprint(os.environ['PROFILE'], os.getcwd())")
    before = path.read_bytes()
    notebooks.execute([str(path)])
    assert path.read_bytes() == before
    copy = folder / "quick" / "00-tiny.ipynb"
    assert sorted(p.relative_to(tmp_path).as_posix() for p in tmp_path.rglob("*")) == [
        "notebooks", "notebooks/00-tiny.ipynb", "notebooks/quick", "notebooks/quick/00-tiny.ipynb"]
    # The kernel saw the profile and ran in the notebook's own folder, not in quick/.
    text = nbformat.read(copy, as_version=4).cells[1].outputs[0]["text"]
    assert text == f"quick {folder}\n"


def test_the_cell_timeout_leaves_room_for_the_slowest_recorded_cell():
    """A full study from an empty data/ ran notebook 05's training cell past the runner's limit once (3600 s);
    the limit is kept at least twice the slowest cell the committed run recorded."""
    times = json.loads((config.FIGURES / "study-times.json").read_text())
    slowest = max(c["seconds"] for nb in times["notebooks"].values() for c in nb["slowest cells"])
    assert notebooks.CELL_TIMEOUT_S >= 2 * slowest
    assert notebooks.execute.__defaults__[0] == notebooks.CELL_TIMEOUT_S


def test_executed_path_per_profile():
    nb = Path("notebooks") / "04-deep-irl.ipynb"
    assert notebooks.executed_path(nb, "full") == nb
    assert notebooks.executed_path(nb, "quick") == Path("notebooks/quick/04-deep-irl.ipynb")
    with pytest.raises(ValueError, match="unknown PROFILE 'huge'"):
        notebooks.executed_path(nb, "huge")


def test_an_unknown_profile_fails_before_any_notebook_runs(tmp_path, monkeypatch):
    monkeypatch.setenv("PROFILE", "huge")
    path = write(tmp_path / "c.ipynb", "open('ran', 'w').close()")
    with pytest.raises(ValueError, match="unknown PROFILE"):
        notebooks.execute([str(path)])
    assert not (tmp_path / "ran").exists()


@pytest.mark.skipif(shutil.which("git") is None or not (config.ROOT / ".git").exists(),
                    reason="needs git and the repository")
def test_every_non_full_profile_writes_where_git_ignores():
    committed = sorted((config.ROOT / "notebooks").glob("[0-9][0-9]-*.ipynb"))
    assert committed
    for name in sorted(set(config.PROFILES) - {"full"}):
        for nb in committed:
            target = notebooks.executed_path(nb.relative_to(config.ROOT), name)
            ignored = subprocess.run(["git", "check-ignore", "-q", str(target)], cwd=config.ROOT)
            assert ignored.returncode == 0, f"{target} is not ignored by .gitignore"
        # and the committed notebook itself is not
        assert subprocess.run(["git", "check-ignore", "-q", str(nb)], cwd=config.ROOT).returncode == 1


# --- what the committed notebooks show --------------------------------------------------------------

MACHINE_PATH = re.compile(r"(?<![\w.~-])/(?:tmp|root|home|work)/")
"""A folder of the machine that ran a notebook (the repository's own files are named relative to it)."""
PROGRESS_LINE = re.compile(r"\d+%\|[^|\n]*\|\s*[\d.]+[kMG]?/[\d.]+[kMG]?|\[\d+:\d+<[^\]]*\]|\?it/s\]|it/s\]")
"""What tqdm writes: ``42%|####   | 3/7 [00:01<00:02, 1.5it/s]``."""
WIDGET = "application/vnd.jupyter.widget-view+json"
"""A Jupyter widget view (tqdm's bar in a notebook)."""


def output_texts(nb) -> list[tuple[int, str]]:
    """``(code cell number from 1, text)`` of every output of a notebook: streams, results, displays, errors."""
    found, number = [], 0
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        number += 1
        for out in cell.get("outputs", []):
            if "text" in out:
                found.append((number, out["text"]))
            for kind, value in out.get("data", {}).items():
                if kind == WIDGET:
                    found.append((number, "[a widget: a progress bar]"))
                elif kind.startswith("text/") or kind == "application/json":
                    found.append((number, value if isinstance(value, str) else json.dumps(value)))
            if "traceback" in out:
                found.append((number, "\n".join(out["traceback"])))
    return found


def noise(nb) -> list[str]:
    """The lines of a notebook's outputs that name a machine's folder or are a progress bar, and the
    widgets' state nbclient saves in the notebook's metadata (an earlier run's progress bars)."""
    bad = ["notebook metadata: saved widget state"] if "widgets" in nb.metadata else []
    for number, text in output_texts(nb):
        for line in text.splitlines():
            if MACHINE_PATH.search(line) or PROGRESS_LINE.search(line) or line == "[a widget: a progress bar]":
                bad.append(f"code cell {number}: {line[:100]}")
    return bad


def test_the_scan_finds_progress_bars_widgets_and_machine_paths():
    nb = nbformat.v4.new_notebook()
    clean = nbformat.v4.new_code_cell("x")
    out = nbformat.v4.new_output
    clean.outputs = [out("stream", name="stdout", text="dataset data/raw/school-full: 135 valid runs\n"),
                     out("execute_result", {"text/plain": "42%  of 7 runs, 3.5 m/s"}, execution_count=1)]
    nb.cells = [nbformat.v4.new_markdown_cell("/tmp/ in markdown is text, not an output"), clean]
    assert noise(nb) == []
    for output in (
            out("stream", name="stderr", text="sailing:  12%|#2        | 61/7149 [00:00<00:11, 603.49s/s]\n"),
            out("display_data", {"text/plain": "validating runs:   0%|          | 0/135 [00:00<?, ?it/s]"}),
            out("display_data", {WIDGET: {"model_id": "abc"}, "text/plain": "HBox"}),
            out("stream", name="stdout", text="wrote /tmp/f2/main/figures/results.md\n"),
            out("stream", name="stdout", text="135 runs by 121 students in /home/me/data\n"),
            out("error", ename="E", evalue="x", traceback=["File /work/main/shipstudy/a.py"])):
        cell = nbformat.v4.new_code_cell("y")
        cell.outputs = [output]
        nb.cells = [clean, cell]
        assert len(noise(nb)) == 1 and noise(nb)[0].startswith("code cell 2: ")
    nb.cells = [clean]
    nb.metadata["widgets"] = {"application/vnd.jupyter.widget-state+json": {"state": {}}}
    assert noise(nb) == ["notebook metadata: saved widget state"]


def test_shown_paths_are_relative_to_the_repository():
    assert config.shown_path(config.ROOT / "data" / "raw" / "school-full") == "data/raw/school-full"
    assert config.shown_path("/somewhere/else/runs") == "/somewhere/else/runs"


def test_the_runner_executes_with_progress_bars_off(tmp_path, monkeypatch):
    monkeypatch.setenv("PROFILE", "full")
    monkeypatch.delenv("SHIPSTUDY_QUIET", raising=False)
    path = write(tmp_path / "d.ipynb", "import sys\nfrom shipstudy.progress import progress_bar\n"
                 "for _ in progress_bar(range(3), desc='steps', file=sys.stdout, progress=True):\n    pass\n"
                 "print('done')")
    nb = nbformat.read(path, as_version=4)
    nb.metadata["widgets"] = {"application/vnd.jupyter.widget-state+json": {"state": {"m": {}}}}
    nbformat.write(nb, path)
    notebooks.execute([str(path)])
    nb = nbformat.read(path, as_version=4)
    assert [o.get("text") for o in nb.cells[1].outputs] == ["done\n"]
    assert "widgets" not in nb.metadata and noise(nb) == []
    assert "SHIPSTUDY_QUIET" not in os.environ  # put back for this process


@pytest.mark.parametrize("nb", sorted((config.ROOT / "notebooks").glob("[0-9][0-9]-*.ipynb")), ids=lambda p: p.stem)
def test_committed_notebooks_show_no_progress_bar_and_no_machine_path(nb):
    """The committed outputs are for readers (HOUSE_STYLE): no tqdm line, no folder of the machine that ran them."""
    bad = noise(nbformat.read(nb, as_version=4))
    assert not bad, f"{nb.name}: {len(bad)} lines of progress bars or machine paths, first: {bad[:3]}"
