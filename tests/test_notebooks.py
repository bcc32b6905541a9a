"""The study's notebook runner: executes in place, reports slow cells, leaves a failed notebook alone."""

import nbformat
import pytest
from nbclient.exceptions import CellExecutionError

from shipstudy import notebooks


def write(path, *sources):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# a notebook")]
    nb.cells += [nbformat.v4.new_code_cell(s) for s in sources]
    nbformat.write(nb, path)
    return path


def test_execute_writes_outputs_and_reports_slow_cells(tmp_path, capsys):
    path = write(tmp_path / "a.ipynb", "print(6 * 7)", "# waits\nimport time\ntime.sleep(0.3)")
    notebooks.execute([str(path)], report_s=0.2)
    out = capsys.readouterr().out
    assert "cell 2/2:" in out and "import time" in out and "cell 1/2" not in out
    cells = nbformat.read(path, as_version=4).cells
    assert cells[1].outputs[0]["text"] == "42\n"


def test_a_failing_notebook_is_not_written(tmp_path):
    path = write(tmp_path / "b.ipynb", "x = 1", "raise ValueError('broken cell')")
    before = path.read_bytes()
    with pytest.raises(CellExecutionError, match="broken cell"):
        notebooks.execute([str(path)])
    assert path.read_bytes() == before
