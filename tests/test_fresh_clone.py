"""A clone made anywhere runs: the real data the study reads is in the repository, not beside it.

The test copies what a clone of the working tree holds (the files git tracks, and new files git
does not ignore) into a temporary folder with no ``../shared`` beside it, and loads from there, in
a fresh interpreter that imports the copy's package, everything the study reads from real data:
the chart, the channel map, the Solent recording and the ``solent-ais`` family with its replayed
vessels.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from shipstudy import config

PROBE = """
import json
import shipstudy
from shipstudy import config
from shipstudy.evaluation import families
from shipstudy.sim import ais, charts, maps

chart = charts.read_feature(config.CHART)
channel = maps.load_map("eurogeul")
rec = ais.read(config.SOLENT_AIS)
fam = families.load("solent-ais")
case = fam.variant(0, seed=0)
print(json.dumps({
    "package": shipstudy.__file__, "chart_file": str(config.CHART), "ais_file": str(config.SOLENT_AIS),
    "chart_polygons": len(chart), "map_vertices": len(channel["polygon"]),
    "reports": len(rec.reports), "cases": len(fam.cases),
    "replayed": sum(v.track is not None for v in case.vessels),
}))
"""


def _clone_files(root: Path) -> list[str]:
    """What a clone of the working tree holds: tracked files and new ones git does not ignore."""
    out = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard", "-z"],
                         cwd=root, capture_output=True, check=True)
    return [f for f in out.stdout.decode().split("\0") if f and (root / f).is_file()]


def _probe(clone: Path, env_extra: dict) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith("SHIPSTUDY_")}
    env.update(PYTHONPATH=str(clone), **env_extra)
    out = subprocess.run([sys.executable, "-c", PROBE], cwd=clone, env=env,
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-3000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def clone(tmp_path_factory) -> Path:
    if not (config.ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    dest = tmp_path_factory.mktemp("elsewhere") / "shipstudy-clone"
    for f in _clone_files(config.ROOT):
        (dest / f).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(config.ROOT / f, dest / f)
    assert not (dest.parent / "shared").exists()
    return dest


def test_a_clone_elsewhere_reads_the_real_data_from_its_own_data_folder(clone):
    got = _probe(clone, {})
    assert Path(got["package"]).resolve().is_relative_to(clone.resolve())
    for key in ("chart_file", "ais_file"):
        assert Path(got[key]).resolve().is_relative_to((clone / "data").resolve()), got[key]
    assert got["chart_polygons"] == 2  # the Eurogeul: two polygons (data/charts/ORIGIN.md)
    assert got["map_vertices"] == 22
    assert got["reports"] > 18_000 and got["cases"] >= 20 and got["replayed"] > 0


def test_an_environment_variable_points_the_study_at_other_real_data(clone, tmp_path):
    other = tmp_path / "real"
    shutil.copytree(clone / "data" / "ais", other / "ais")
    shutil.copytree(clone / "data" / "charts", other / "charts")
    got = _probe(clone, {"SHIPSTUDY_REAL_DATA": str(other)})
    assert Path(got["ais_file"]).parent == other / "ais"
    assert Path(got["chart_file"]).parent == other / "charts"
    assert got["cases"] >= 20 and got["replayed"] > 0


def test_every_real_file_has_its_origin_and_terms_beside_it():
    for folder in ("ais", "charts"):
        origin = (config.ROOT / "data" / folder / "ORIGIN.md").read_text()
        files = [p for p in (config.ROOT / "data" / folder).iterdir() if p.name != "ORIGIN.md"]
        assert files and all(p.name in origin for p in files)
        assert "terms" in origin.lower()
