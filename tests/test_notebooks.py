"""The study's notebook runner: reports slow cells, leaves a failed notebook alone, and writes in
place only for the full profile (a quick run's notebooks go to ``PROFILE/`` beside them, ignored)."""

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
