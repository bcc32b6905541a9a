"""Stale artifacts are rebuilt when the code upstream of them changes, and only then.

The code fingerprint of :mod:`shipstudy.artifacts` is read from a copy of the package, edited
here the way a person would edit it: the state windows in ``states.py`` (upstream of every stage),
a plotting function (upstream of none). Its import graph is checked against a small package whose
graph is known by hand, and :func:`~shipstudy.artifacts.load_or_build` against real edits.
"""

from __future__ import annotations

import ast
import importlib.util
import json
import re
import shutil
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from conftest import manifest_params

from shipstudy import artifacts, config
from shipstudy.mdp import transitions

STAGES = {
    "school": "shipstudy.school.generator",
    "transitions (P)": "shipstudy.mdp.transitions",
    "demonstrations": "shipstudy.demos.demonstrations",
    "rewards": "shipstudy.irl.reward",
    "agents": "shipstudy.agents.registry",
}
"""The module whose code makes each stage's artifact (its ``build`` callable's module)."""


@pytest.fixture
def package(tmp_path) -> Path:
    """A copy of the package's source, to edit."""
    root = tmp_path / "copy" / "shipstudy"
    shutil.copytree(artifacts.SOURCE_ROOT, root, ignore=shutil.ignore_patterns("__pycache__"))
    return root


def fingerprints(root: Path | None) -> dict[str, str]:
    return {stage: artifacts.source_fingerprint(module, root=root) for stage, module in STAGES.items()}


def edit(path: Path, pattern: str, replacement: str) -> None:
    """Replace the one match of ``pattern`` in the file (fails if there is not exactly one)."""
    text, n = re.subn(pattern, replacement, path.read_text(), count=1, flags=re.MULTILINE)
    assert n == 1, f"{pattern!r} not found in {path}"
    path.write_text(text)


def test_the_stage_modules_are_the_ones_that_build():
    # each stage's artifact is made by a callable defined in the module named in STAGES
    from shipstudy.demos import demonstrations
    from shipstudy.irl import reward

    for fn, stage in ((transitions.load_or_build, "transitions (P)"),
                      (demonstrations.load_or_build, "demonstrations"), (reward.load_or_build, "rewards")):
        assert fn.__module__ == STAGES[stage]


def test_a_copy_of_the_package_has_the_same_fingerprints(package):
    assert fingerprints(package) == fingerprints(None)


def test_editing_the_state_windows_changes_every_stage(package):
    before = fingerprints(package)
    edit(package / "states.py", r"^(DCPA_VALUES = np\.array\(\[)[0-9.]+", r"\g<1>200.0")
    after = fingerprints(package)
    assert [s for s in STAGES if after[s] == before[s]] == []


def edit_a_plot(path: Path) -> None:
    """Add a line to the body of the file's first ``plot_...`` function, before its last statement."""
    lines = path.read_text().splitlines(keepends=True)
    fn = next(node for node in ast.parse("".join(lines)).body
              if isinstance(node, ast.FunctionDef) and node.name.startswith("plot_"))
    last = fn.body[-1]
    lines.insert(last.lineno - 1, " " * last.col_offset + "_edited = True\n")
    path.write_text("".join(lines))


@pytest.mark.parametrize("plots", ["mdp/plots.py", "demos/plots.py"])
def test_editing_a_plot_changes_no_stage(package, plots):
    module = "shipstudy." + plots[:-3].replace("/", ".")
    before, own = fingerprints(package), artifacts.source_fingerprint(module, root=package)
    edit_a_plot(package / plots)
    ast.parse((package / plots).read_text())  # still Python
    assert artifacts.source_fingerprint(module, root=package) != own  # the edit is seen ...
    assert fingerprints(package) == before  # ... and no stage depends on it


# --- the import graph, against a package known by hand ---------------------------------------


def write_package(root: Path, files: dict[str, str]) -> Path:
    for name, text in files.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)
    return root


HAND_MADE = {
    "__init__.py": "",
    "a.py": "import numpy\nfrom shipstudy import config\n\n\ndef f():\n    from shipstudy.sub import b\n",
    "sub/__init__.py": "from shipstudy.sub.e import THING\n",
    "sub/b.py": "from . import c\nfrom .c import NAME\nimport shipstudy.d as d\n",
    "sub/c.py": "NAME = 1\n",
    "sub/e.py": "THING = 2\n",
    "d.py": "from shipstudy.errors import InputError\n",
    "unused.py": "import shipstudy.a\n",
    "config.py": "from shipstudy import unused\n",
    "errors.py": "",
    "data/table.csv": "x\n1\n",
}
"""``a`` imports ``sub.b`` inside a function; ``b`` imports ``sub.c`` relatively and ``d`` by its
full name; importing ``sub.b`` runs ``sub/__init__``, which imports ``sub.e``. ``config`` and
``errors`` are excluded, so ``unused`` (imported by ``config`` only) is not reached."""


def test_the_import_graph_follows_function_level_relative_and_package_imports(tmp_path):
    root = write_package(tmp_path / "shipstudy", HAND_MADE)
    found = artifacts.module_closure("shipstudy.a", root)
    assert sorted(found) == ["shipstudy", "shipstudy.a", "shipstudy.d", "shipstudy.sub", "shipstudy.sub.b",
                             "shipstudy.sub.c", "shipstudy.sub.e"]
    assert found["shipstudy.sub"] == root / "sub" / "__init__.py"
    files = artifacts.source_files("shipstudy.a", ["data/*.csv"], root)
    assert [f.relative_to(root).as_posix() for f in files] == [
        "__init__.py", "a.py", "d.py", "data/table.csv", "sub/__init__.py", "sub/b.py", "sub/c.py", "sub/e.py"]
    with pytest.raises(ValueError, match="not a module"):
        artifacts.module_closure("shipstudy.nothing", root)


def test_the_fingerprint_reads_paths_and_bytes_and_ignores_line_endings(tmp_path):
    root = write_package(tmp_path / "shipstudy", HAND_MADE)
    first = artifacts.source_fingerprint("shipstudy.a", root=root)
    c = root / "sub" / "c.py"
    c.write_bytes(c.read_bytes().replace(b"\n", b"\r\n"))
    assert artifacts.source_fingerprint("shipstudy.a", root=root) == first
    c.write_text("NAME = 2\n")
    second = artifacts.source_fingerprint("shipstudy.a", root=root)
    assert second != first
    (root / "unused.py").write_text("# not imported by a\n")
    assert artifacts.source_fingerprint("shipstudy.a", root=root) == second
    assert artifacts.source_fingerprint("shipstudy.a", ["data/*.csv"], root) != \
        artifacts.source_fingerprint("shipstudy.a", root=root)


# --- load_or_build: rebuilt when its code changes, reused when not ------------------------------


TINY = """import numpy as np

CALLS = []


def build():
    CALLS.append(1)
    return {"x": np.arange(3)}, {}


def _helpers():
    from shipstudy import helper
"""


def test_load_or_build_rebuilds_a_tiny_artifact_when_its_code_changes(tmp_path, monkeypatch, capsys):
    root = write_package(tmp_path / "shipstudy", {"__init__.py": "", "tiny.py": TINY, "helper.py": "K = 1\n",
                                                  "other.py": "K = 1\n"})
    monkeypatch.setattr(artifacts, "SOURCE_ROOT", root)
    spec = importlib.util.spec_from_file_location("shipstudy.tiny", root / "tiny.py")
    tiny = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tiny)
    path, params = tmp_path / "tiny.npz", {"n": 3}

    arrays, record = artifacts.load_or_build(path, params, tiny.build)
    assert len(tiny.CALLS) == 1 and record["params"]["code"]["module"] == "shipstudy.tiny"
    np.testing.assert_array_equal(arrays["x"], np.arange(3))
    artifacts.load_or_build(path, params, tiny.build)
    assert len(tiny.CALLS) == 1  # unchanged code: reused
    (root / "other.py").write_text("K = 2\n")  # not imported by tiny
    artifacts.load_or_build(path, params, tiny.build)
    assert len(tiny.CALLS) == 1
    assert artifacts.is_fresh(path, params)  # params without the code: the recorded module is checked

    (root / "helper.py").write_text("K = 2\n")  # imported by tiny, inside a function
    assert not artifacts.is_fresh(path, params)
    capsys.readouterr()
    artifacts.load_or_build(path, params, tiny.build)
    assert len(tiny.CALLS) == 2 and "made by other code" in capsys.readouterr().out
    artifacts.load_or_build(path, params, tiny.build)
    assert len(tiny.CALLS) == 2

    (root / "tiny.py").write_text(TINY + "\n# an edit of the module itself\n")
    artifacts.load_or_build(path, params, tiny.build)
    assert len(tiny.CALLS) == 3
    artifacts.load_or_build(path, {"n": 4}, tiny.build)
    assert len(tiny.CALLS) == 4 and "other parameters" in capsys.readouterr().out

    artifacts.save(path, {"x": np.arange(3)}, {"n": 4})  # an artifact of before code fingerprints
    artifacts.load_or_build(path, {"n": 4}, tiny.build)
    assert len(tiny.CALLS) == 5 and "no code fingerprint" in capsys.readouterr().out


def test_the_transition_matrix_is_rebuilt_after_a_state_window_edit_and_not_after_a_plot_edit(
        package, tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(config, "INTERIM", tmp_path / "interim")
    monkeypatch.setattr(artifacts, "SOURCE_ROOT", package)
    prof = replace(config.profile("quick"), name="test", n_transition_samples=2000, seed=5)

    def built() -> bool:
        capsys.readouterr()
        transitions.load_or_build(prof)
        return "building transitions-plain.npz" in capsys.readouterr().out

    assert built()
    assert not built()  # fresh: reused
    edit_a_plot(package / "mdp" / "plots.py")
    assert not built()  # a plot is not upstream of P
    edit(package / "states.py", r"^(DCPA_VALUES = np\.array\(\[)[0-9.]+", r"\g<1>200.0")
    assert built()  # the state windows are
    assert not built()


def test_the_school_stage_follows_the_contract_and_records_its_code(tmp_path, monkeypatch):
    from shipstudy import school
    from shipstudy.school import generator

    prof = config.profile("quick")
    mine = tmp_path / "mine"
    (mine / "run_A").mkdir(parents=True)
    arrays, record = school.load_or_build(prof, mine)  # a user's folder: used as it is
    assert arrays == {} and record == {"params": {}, "meta": {"path": str(mine), "synthetic": False,
                                                              "summary": None}}
    made = tmp_path / "made"
    made.mkdir()
    params = manifest_params(prof.n_runs, prof.seed, prof.navigation)
    (made / school.MANIFEST).write_text(json.dumps({"params": params, "runs": [], "summary": {"n_runs": 0}}))
    monkeypatch.setattr(generator, "generate", lambda *a, **k: pytest.fail("a fresh school was regenerated"))
    arrays, record = school.load_or_build(prof, made)
    assert arrays == {} and record["meta"] == {"path": str(made), "synthetic": True, "summary": {"n_runs": 0}}
    assert record["params"]["code"] == generator.code_fingerprint() == \
        artifacts.source_fingerprint("shipstudy.school.generator")
    assert school.ensure_dataset(prof, made) == made


def test_an_artifact_made_for_another_navigation_with_the_same_inputs_is_copied_not_built(tmp_path, monkeypatch,
                                                                                           capsys):
    from shipstudy.evaluation import navigation

    monkeypatch.setattr(config, "INTERIM", tmp_path / "interim")
    base = config.Profile(name="tiny", n_transition_samples=20_000)
    modes = navigation.profiles(base)
    built = transitions.load_or_build(base, progress=True)
    assert "building" in capsys.readouterr().out
    for mode, prof in modes.items():  # the counts do not depend on the navigation: made once
        if prof is base:
            continue
        arrays, record = transitions.load_or_build(prof, progress=True)
        out = capsys.readouterr().out
        assert "reusing tiny/transitions-plain.npz" in out and "building" not in out, mode
        assert transitions.artifact_path(prof).is_relative_to(tmp_path / "interim" / f"tiny-nav-{mode}")
        assert record["params"] == built[1]["params"]
        np.testing.assert_array_equal(arrays["count_value"], built[0]["count_value"])
        np.testing.assert_array_equal(arrays["count_index"], built[0]["count_index"])
    other = replace(modes["thesis"], n_transition_samples=30_000)  # other inputs: built, never copied
    transitions.load_or_build(other, progress=True)
    assert "building" in capsys.readouterr().out
    stranger = replace(base, name="tinier")  # another profile's folder is not of the family
    transitions.load_or_build(stranger, progress=True)
    assert "building" in capsys.readouterr().out


# --- an evaluation follows the files its family names -----------------------------------------------

def test_an_edited_map_makes_the_next_evaluation_sail_again_with_the_new_polygon(tmp_path, monkeypatch):
    """A family's channel is a map file; edit it mid-process and the next evaluation is sailed again in
    the new channel (not read from the artifact made in the old one, nor from a memo of the old file)."""
    import yaml

    from shipstudy import filecache
    from shipstudy.evaluation import runner
    from shipstudy.sim import maps

    monkeypatch.setattr(config, "PROCESSED", tmp_path / "processed")
    monkeypatch.setattr(maps, "MAPS", tmp_path / "maps")
    monkeypatch.setattr(filecache, "SETTLE_S", -1.0)  # memos are kept at once: the stamps must tell the edit
    (tmp_path / "maps").mkdir()

    def write_map(north: float) -> None:  # a box about the study's origin, from 52.0 - 0.01 to `north` [deg]
        box = [[51.99, 3.49], [51.99, 3.51], [north, 3.51], [north, 3.49]]
        (tmp_path / "maps" / "box.yaml").write_text(yaml.safe_dump({"name": "box", "source": "a test",
                                                                    "polygon": box}))

    family = tmp_path / "north.yaml"
    family.write_text(yaml.safe_dump({"family": "north", "base": {
        "agent": {"position": [0, 0], "heading": 0, "speed": 9.26, "destination": [0, 3000]},
        "vessels": [], "max_steps": 60, "channel": {"map": "box"}}}))
    sailed = []
    real = runner.evaluate
    monkeypatch.setattr(runner, "evaluate", lambda *a, **k: sailed.append(a[1]) or real(*a, **k))
    quick = config.profile("quick")

    def evaluate():
        return runner.evaluate_all(["expert"], [str(family)], 1, 0, quick, progress=False)[0]["episodes"][0]

    write_map(52.05)  # 5.5 km of channel ahead: a minute's sailing stays in it
    assert not evaluate()["left_channel"] and len(sailed) == 1
    assert not evaluate()["left_channel"] and len(sailed) == 1  # read from the artifact, not sailed again
    write_map(52.0015)  # 167 m ahead: the ship leaves it within the minute
    assert evaluate()["left_channel"] and len(sailed) == 2
    assert maps.load_map("box")["polygon"][2][0] == 52.0015
