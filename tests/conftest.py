"""Shared test fixtures: a tiny valid dataset in the school's CSV format, written with pandas.

The runs are simulated with the foundation's world (own ship steered by a fixed rudder schedule,
two other vessels on straight courses), independently of the school generator.

Under pytest-xdist (``make test`` runs the unit tests on every core, each test file in one worker), the
quick profile's school, which tests in several files read from the data folder, is made once before any
test, by whichever worker takes the lock first: a school folder being written by one worker would
otherwise look like somebody's own data to another (:func:`shipstudy.school.load_or_build`).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from filelock import FileLock

from shipstudy import config, geo
from shipstudy.school import generator
from shipstudy.sim import world as sim_world


@pytest.fixture(scope="session", autouse=True)
def _the_quick_school_made_once():
    """Under pytest-xdist, the quick school made (if missing or stale) by one worker while the others wait."""
    if "PYTEST_XDIST_WORKER" not in os.environ:
        yield
        return
    from shipstudy import school

    prof = config.profile("quick")
    lock = config.raw_dir(prof).parent / f".{prof.name}-school.lock"
    lock.parent.mkdir(parents=True, exist_ok=True)
    with FileLock(str(lock)):
        school.ensure_dataset(prof, progress=False)
    yield

KNOT = 1852.0 / 3600.0
GRADES = {"run_001": (8.0, 9.0), "run_002": (6.5, 7.5), "run_003": (5.0, 6.0)}
"""Mean grades 8.5 (kept), exactly 7 (kept: the threshold edge) and 5.5 (rejected)."""


def rudder_schedule(n_samples: int, sign: float = 1.0) -> np.ndarray:
    """A hand-made rudder sequence [deg]: straight, a ramp to starboard, hold, back, to port."""
    t = np.arange(n_samples)
    rudder = np.select([t < 20, t < 40, t < 60, t < 80, t < 100],
                       [0.0, (t - 20) * 0.75, 15.0, 15.0 - (t - 60) * 1.0, -6.0], 0.0)
    return sign * rudder


def simulate_run(n_samples: int, seed: int, mirror: bool = False) -> dict[str, np.ndarray]:
    """Own ship and two vessels for ``n_samples`` seconds; ``mirror`` reflects the scene east-west."""
    rng = np.random.default_rng(seed)
    others = np.array([[2500.0, 3000.0], [-2000.0, 4500.0]]) + rng.uniform(-200, 200, (2, 2))
    w = sim_world.make_world(own_pos=[0.0, 0.0], own_heading=10.0, own_speed=9.26,
                             destination=[0.0, 5000.0], others_pos=others,
                             others_heading=[265.0, 100.0], others_speed=[6.0, 5.0])
    rudder = rudder_schedule(n_samples)
    rec = {k: [] for k in ("own", "heading", "rudder", "others", "others_heading", "others_speed")}
    for t in range(n_samples):
        rec["own"].append(w.own_pos[0].copy())
        rec["heading"].append(w.own_heading[0])
        rec["rudder"].append(w.own_rudder[0])
        rec["others"].append(w.others_pos[0].copy())
        rec["others_heading"].append(w.others_heading[0].copy())
        rec["others_speed"].append(w.others_speed[0].copy())
        w = sim_world.step(w, rudder[t])
    out = {k: np.array(v) for k, v in rec.items()}
    if mirror:
        out["own"][..., 0] *= -1
        out["others"][..., 0] *= -1
        out["heading"] = geo.wrap_heading(-out["heading"])
        out["others_heading"] = geo.wrap_heading(-out["others_heading"])
        out["rudder"] = -out["rudder"]
    return out


def write_run(root: Path, run_id: str, grades=(8.0, 9.0), n_samples: int = 150, seed: int = 0,
              mirror: bool = False) -> Path:
    """Write one run folder in the contract's format; returns the folder."""
    sim = simulate_run(n_samples, seed, mirror)
    folder = Path(root) / run_id
    folder.mkdir(parents=True, exist_ok=True)
    t = np.arange(n_samples)
    lat, lon = geo.to_latlon(sim["own"][:, 0], sim["own"][:, 1])
    pd.DataFrame({
        "time_s": t, "lat_deg": lat.round(7), "lon_deg": lon.round(7),
        "cog_deg": sim["heading"].round(2), "sog_kn": np.full(n_samples, round(9.26 / KNOT, 2)),
        "heading_deg": sim["heading"].round(2), "rudder_deg": sim["rudder"].round(2),
        "engine_order": np.full(n_samples, 0.8),
    }).to_csv(folder / "ShipDynamics.csv", index=False, lineterminator="\n")
    rows = []
    for k in range(sim["others"].shape[1]):
        olat, olon = geo.to_latlon(sim["others"][:, k, 0], sim["others"][:, k, 1])
        rows.append(pd.DataFrame({
            "time_s": t, "vessel_id": f"T{k + 1:02d}", "lat_deg": olat.round(7),
            "lon_deg": olon.round(7), "cog_deg": sim["others_heading"][:, k].round(2),
            "sog_kn": (sim["others_speed"][:, k] / KNOT).round(2)}))
    pd.concat(rows).sort_values(["time_s", "vessel_id"]).to_csv(
        folder / "Traffic.csv", index=False, lineterminator="\n")
    pd.DataFrame([{"run_id": run_id, "student_id": f"S{seed:03d}", "grade_teacher_1": grades[0],
                   "grade_teacher_2": grades[1]}]).to_csv(folder / "Log.csv", index=False,
                                                          lineterminator="\n")
    return folder


def write_dataset(root: Path, grades: dict = GRADES, n_samples: int = 150) -> Path:
    """A dataset folder with one run per entry of ``grades``; returns the folder."""
    root = Path(root)
    for i, (run_id, g) in enumerate(grades.items()):
        write_run(root, run_id, g, n_samples=n_samples, seed=i)
    return root


@pytest.fixture
def dataset_dir(tmp_path) -> Path:
    """Three valid runs of 150 s (grades 8.5, 7 and 5.5) in ``tmp_path/school``."""
    return write_dataset(tmp_path / "school")


def manifest_params(n_runs: int, seed: int, navigation: str) -> dict:
    """What a generated school's manifest records, written out here (whole track, no step cap)."""
    return {"generator": "shipstudy.school", "version": generator.GENERATOR_VERSION,
            "code": generator.code_fingerprint(), "n_runs": n_runs, "seed": seed, "route_length_m": None,
            "max_steps": None, "navigation": navigation}
