"""The committed full outputs were made by the committed code: shipstudy.provenance's record holds."""

import json
import shutil

from shipstudy import config, provenance


def test_the_committed_full_outputs_come_from_the_code_as_it_is():
    differ = provenance.changed(provenance.path_for(config.profile("full")))
    assert not differ, ("the committed notebooks and figures were made by other inputs than these "
                        "(run `make study` and commit its outputs):\n" + "\n".join(differ[:40]))


def test_the_record_sees_an_edit_a_new_file_and_the_arithmetic(tmp_path, monkeypatch):
    for folder in ("shipstudy", "notebooks", "data/charts", "data/ais"):
        shutil.copytree(config.ROOT / folder, tmp_path / folder, ignore=shutil.ignore_patterns("__pycache__", "quick"))
    stored = tmp_path / "provenance.json"
    stored.write_text(json.dumps(provenance.record(tmp_path)))
    assert provenance.changed(stored, tmp_path) == []
    with open(tmp_path / "shipstudy" / "states.py", "a") as f:
        f.write("\n# an edit\n")
    (tmp_path / "shipstudy" / "extra.py").write_text("X = 1\n")
    notebook = next((tmp_path / "notebooks").glob("04-*.ipynb"))
    text = notebook.read_text()
    notebook.write_text(text.replace('"# Parameters\\n', '"# Parameters (edited)\\n', 1))
    monkeypatch.setenv("MKL_CBWR", "AUTO")
    differ = provenance.changed(stored, tmp_path)
    assert "shipstudy/states.py: edited" in differ
    assert "shipstudy/extra.py: new" in differ
    assert f"notebooks/{notebook.name} (code cells): edited" in differ
    assert any(d.startswith("the CPU arithmetic") for d in differ)


def test_a_notebooks_outputs_are_not_inputs(tmp_path):
    shutil.copytree(config.ROOT / "notebooks", tmp_path / "notebooks", ignore=shutil.ignore_patterns("quick"))
    before = provenance.inputs(tmp_path)
    notebook = next((tmp_path / "notebooks").glob("01-*.ipynb"))
    nb = json.loads(notebook.read_text())
    for cell in nb["cells"]:
        if cell["cell_type"] == "code":
            cell["outputs"] = [{"output_type": "stream", "name": "stdout", "text": ["another run\n"]}]
    notebook.write_text(json.dumps(nb))
    assert provenance.inputs(tmp_path) == before
