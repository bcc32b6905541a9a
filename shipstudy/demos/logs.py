"""Reading and validating the navigation school's CSV logs (thesis §3.1.1, §4.2.5).

The school (real students in the thesis, :mod:`shipstudy.school` here) leaves one folder per
run, ``DIR/<run_id>/``, with three files (the contract in ``data/README.md``):

* ``ShipDynamics.csv``: the own ship once per second: ``time_s, lat_deg, lon_deg, cog_deg,
  sog_kn, heading_deg, rudder_deg, engine_order``;
* ``Traffic.csv``: every other vessel once per ShipDynamics second: ``time_s, vessel_id, lat_deg,
  lon_deg, cog_deg, sog_kn``;
* ``Log.csv``: one row ``run_id, student_id, grade_teacher_1, grade_teacher_2`` (grades 0-10).

Every subfolder of ``DIR`` is a run (hidden ones, starting with ``.``, excepted); files at the top
of ``DIR`` are ignored. A run is checked completely before anything is computed from it; the first
problem found is raised as :class:`shipstudy.errors.InputError` naming the file, the row (as
"data row k", counted from 1 below the header, with its "line k+1" of the file) and the column.
With ``skip_bad=True`` a bad run is left out and reported, never dropped silently.

A valid run is then projected to the local frame (:func:`shipstudy.geo.to_local`) and, as the
thesis did, its course and speed over ground are recomputed from successive positions (central
differences, one-sided at the two ends); the logged COG/SOG are kept beside them. The features of
the later stages use the logged heading of the own ship (as the simulator's observation does) and
the recomputed speeds and courses (the other vessels log no heading).

The counts of a dataset and the ``python -m shipstudy validate`` command are in
:mod:`shipstudy.demos.validate`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from shipstudy import geo
from shipstudy.errors import InputError
from shipstudy.progress import progress_bar
from shipstudy.sim.dynamics import RUDDER_LIMIT

DYNAMICS_FILE = "ShipDynamics.csv"
TRAFFIC_FILE = "Traffic.csv"
LOG_FILE = "Log.csv"
DYNAMICS_COLUMNS = ("time_s", "lat_deg", "lon_deg", "cog_deg", "sog_kn", "heading_deg",
                    "rudder_deg", "engine_order")
"""Columns of ShipDynamics.csv, all numeric."""
TRAFFIC_COLUMNS = ("time_s", "vessel_id", "lat_deg", "lon_deg", "cog_deg", "sog_kn")
"""Columns of Traffic.csv; all numeric but ``vessel_id`` (a string)."""
LOG_COLUMNS = ("run_id", "student_id", "grade_teacher_1", "grade_teacher_2")
"""Columns of Log.csv; the two grades numeric."""
GRADE_COLUMNS = ("grade_teacher_1", "grade_teacher_2")
_STRING_COLUMNS = ("vessel_id", "run_id", "student_id")
GRADE_RANGE = (0.0, 10.0)
"""Grades lie in this range, both ends included (non-integer grades such as 7.5 allowed)."""
KNOT = 1852.0 / 3600.0
"""One knot [m/s]."""
DEFAULT_TRAJECTORY_LENGTH = 100
"""Samples per demonstration trajectory; a run needs one more sample than this (thesis §4.2.5)."""

# Allowed range per numeric column [unit]: (low, high, unit text). Angles of 360 (a value
# rounded up to 360.00) are accepted as 0.
_RANGES = {
    "lat_deg": (-90.0, 90.0, "deg"),
    "lon_deg": (-180.0, 180.0, "deg"),
    "cog_deg": (0.0, 360.0, "deg"),
    "heading_deg": (0.0, 360.0, "deg"),
    "sog_kn": (0.0, np.inf, "kn"),
    "rudder_deg": (-RUDDER_LIMIT, RUDDER_LIMIT, "deg"),
    "engine_order": (-1.0, 1.0, "(telegraph fraction)"),
    "grade_teacher_1": (*GRADE_RANGE, "(grade)"),
    "grade_teacher_2": (*GRADE_RANGE, "(grade)"),
}


# ----------------------------------------------------------------------------------------------
# Data structures


@dataclass
class Run:
    """One validated run: the own ship, the other vessels aligned on its times, and its grades.

    ``own`` has one row per second with the logged columns plus ``x_m, y_m`` (local frame),
    ``cog_calc_deg, sog_calc_kn`` (recomputed from positions) and ``speed_ms`` (the recomputed
    speed in m/s). ``traffic`` is the long table of Traffic.csv with the same added columns.
    """

    run_id: str
    own: pd.DataFrame
    """Own ship, ``T`` rows sorted by time."""
    traffic: pd.DataFrame
    """Other vessels, one row per vessel per second, sorted by (vessel_id, time_s)."""
    log: dict
    """The Log.csv entry: ``run_id, student_id, grade_teacher_1, grade_teacher_2``."""
    vessel_ids: tuple[str, ...]
    """The other vessels, in the order of the arrays' vessel axis."""
    others_pos: np.ndarray
    """Other vessels' positions ``(T, n, 2)`` [m, local frame]."""
    others_course: np.ndarray
    """Other vessels' recomputed courses ``(T, n)`` [deg clockwise from north]."""
    others_speed: np.ndarray
    """Other vessels' recomputed speeds ``(T, n)`` [m/s]."""

    @property
    def n_samples(self) -> int:
        return len(self.own)

    @property
    def time(self) -> np.ndarray:
        """Times ``(T,)`` [s]."""
        return self.own["time_s"].to_numpy()

    @property
    def own_pos(self) -> np.ndarray:
        """Own positions ``(T, 2)`` [m]."""
        return self.own[["x_m", "y_m"]].to_numpy()

    @property
    def destination(self) -> np.ndarray:
        """The run's last position ``(2,)`` [m], taken as its destination (thesis §4.2.5)."""
        return self.own_pos[-1].copy()

    @property
    def grade(self) -> float:
        """Mean of the two teachers' grades."""
        return (self.log["grade_teacher_1"] + self.log["grade_teacher_2"]) / 2.0

    @property
    def duration_s(self) -> float:
        return float(self.time[-1] - self.time[0])

    @property
    def valid(self) -> np.ndarray:
        """Which vessel slots hold a vessel ``(T, n)``: all True (every vessel logs every second)."""
        return np.ones(self.others_speed.shape, bool)


@dataclass
class SkippedRun:
    """A run left out by ``skip_bad``, with the reason (the error it raised)."""

    run_id: str
    reason: str


@dataclass
class Dataset:
    """The validated runs of one dataset folder, and the runs that were skipped."""

    path: Path
    runs: list[Run]
    skipped: list[SkippedRun] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.runs)

    def __iter__(self):
        return iter(self.runs)

    def __getitem__(self, run_id: str) -> Run:
        for r in self.runs:
            if r.run_id == run_id:
                return r
        raise KeyError(run_id)

    @property
    def run_ids(self) -> list[str]:
        return [r.run_id for r in self.runs]


# ----------------------------------------------------------------------------------------------
# Validation helpers: each raises InputError naming the file, row and column


def _where(label: str, row: int | None = None, column: str | None = None) -> str:
    """``"FILE, data row k (line k+1), column 'c'"`` for a 0-based data row index."""
    text = label
    if row is not None:
        text += f", data row {row + 1} (line {row + 2})"
    if column is not None:
        text += f", column {column!r}"
    return text


def _read_csv(path: Path, columns: tuple[str, ...], as_text: bool = False) -> pd.DataFrame:
    """The file with every expected column present (extra ones dropped).

    Numbers are parsed by pandas (a column holding anything else stays text, which
    :func:`_typed` then examines); with ``as_text`` every cell is kept as its text.
    """
    if not path.is_file():
        raise InputError(f"{path}: file missing; a run folder needs {DYNAMICS_FILE}, "
                         f"{TRAFFIC_FILE} and {LOG_FILE} (or leave the run out: --skip-bad)")
    try:
        dtype = str if as_text else {c: str for c in _STRING_COLUMNS}
        df = pd.read_csv(path, dtype=dtype, keep_default_na=False)
    except pd.errors.EmptyDataError:
        raise InputError(f"{path}: file is empty (no header line); expected the columns "
                         f"{', '.join(columns)}") from None
    except (pd.errors.ParserError, UnicodeDecodeError) as err:
        raise InputError(f"{path}: not a readable CSV file ({' '.join(str(err).split())}); "
                         f"rewrite it with the columns {', '.join(columns)}") from None
    df.columns = [str(c).strip() for c in df.columns]
    missing = [c for c in columns if c not in df.columns]
    if missing:
        extra = [c for c in df.columns if c not in columns]
        hint = f"; unexpected {', '.join(map(repr, extra))} (renamed?)" if extra else ""
        raise InputError(f"{path}: missing column {', '.join(map(repr, missing))}; expected "
                         f"columns: {', '.join(columns)}; found: {', '.join(df.columns) or 'none'}"
                         f"{hint}")
    return df[list(columns)]


def _numeric(df: pd.DataFrame, column: str, path: Path) -> np.ndarray:
    """A column as finite floats; the first empty, NaN or non-numeric cell raises."""
    if pd.api.types.is_numeric_dtype(df[column]):
        values = df[column].to_numpy(dtype=float)
        if np.isfinite(values).all():  # the usual case: every cell a finite number
            return values
    # Something else in the column: read the file's text again to say which cell and what.
    label = str(path)
    raw = _read_csv(path, tuple(df.columns), as_text=True)[column]
    raw = raw.fillna("").astype(str).str.strip()  # a missing trailing field is NaN
    values = pd.to_numeric(raw, errors="coerce").to_numpy(dtype=float)
    bad = ~np.isfinite(values)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        text = raw.iloc[i]
        if text == "":
            what = "is empty"
        elif text.lower() in ("nan", "na", "n/a", "null", "none"):
            what = f"is {text!r} (not a value)"
        elif np.isinf(values[i]):
            what = f"is {text!r} (not finite)"
        else:
            what = f"{text!r} is not a number"
        raise InputError(f"{_where(label, i, column)}: {what}; every cell of {column!r} must "
                         f"hold a number")
    return values


def _check_range(values: np.ndarray, column: str, label: str) -> None:
    lo, hi, unit = _RANGES[column]
    bad = (values < lo) | (values > hi)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        span = f">= {lo:g}" if np.isinf(hi) else f"within [{lo:g}, {hi:g}]"
        raise InputError(f"{_where(label, i, column)}: value {values[i]:g} is out of range; "
                         f"{column!r} must be {span} {unit}")


def _check_strings(df: pd.DataFrame, column: str, label: str) -> np.ndarray:
    codes, uniques = pd.factorize(df[column].fillna("").astype(str))  # few distinct ids: fast
    values = np.array([u.strip() for u in uniques] + [""], dtype=object)[codes]
    empty = values == ""
    if empty.any():
        i = int(np.flatnonzero(empty)[0])
        raise InputError(f"{_where(label, i, column)}: is empty; every row needs a {column}")
    return values


def _check_time(time: np.ndarray, label: str) -> None:
    """Times must increase strictly from row to row."""
    step = np.diff(time)
    bad = step <= 0
    if bad.any():
        i = int(np.flatnonzero(bad)[0]) + 1
        if step[i - 1] == 0:
            what = f"time_s {time[i]:g} repeats the previous row's (duplicated time)"
        else:
            what = f"time_s goes back from {time[i - 1]:g} to {time[i]:g}"
        raise InputError(f"{_where(label, i, 'time_s')}: {what}; times must increase strictly, "
                         f"one row per second")


def _typed(df: pd.DataFrame, columns: tuple[str, ...], path: Path) -> pd.DataFrame:
    """Numeric columns converted and range-checked; string columns checked non-empty."""
    out, label = {}, str(path)
    for c in columns:
        if c in _STRING_COLUMNS:
            out[c] = _check_strings(df, c, label)
            continue
        out[c] = _numeric(df, c, path)
        if c in _RANGES:
            _check_range(out[c], c, label)
    return pd.DataFrame(out)


# ----------------------------------------------------------------------------------------------
# The three files of a run


def read_dynamics(path: Path, trajectory_length: int = DEFAULT_TRAJECTORY_LENGTH) -> pd.DataFrame:
    """ShipDynamics.csv as a typed, validated table (see the module docstring for the checks)."""
    dyn = _typed(_read_csv(path, DYNAMICS_COLUMNS), DYNAMICS_COLUMNS, path)
    need = trajectory_length + 1
    if len(dyn) < need:
        raise InputError(f"{path}: the run is too short, {len(dyn)} data rows; a run needs at "
                         f"least {need} (one trajectory of {trajectory_length} steps and the "
                         f"sample after it); "
                         f"leave it out (--skip-bad) or log a longer run")
    _check_time(dyn["time_s"].to_numpy(), str(path))
    for c in ("cog_deg", "heading_deg"):
        dyn[c] = geo.wrap_heading(dyn[c].to_numpy())
    return dyn


def read_traffic(path: Path, times: np.ndarray) -> pd.DataFrame:
    """Traffic.csv typed and validated against the own ship's ``times`` ``(T,)`` [s].

    Every vessel must have exactly one row for each ShipDynamics time and no other. The result
    is sorted by (vessel_id, time_s) with added columns ``t_index`` (the row in ShipDynamics)
    and ``v_index`` (the vessel's place in the sorted vessel ids).
    """
    label = str(path)
    tra = _typed(_read_csv(path, TRAFFIC_COLUMNS), TRAFFIC_COLUMNS, path)
    t, T = tra["time_s"].to_numpy(), len(times)
    idx = np.clip(np.searchsorted(times, t), 0, T - 1)
    unknown = times[idx] != t
    if unknown.any():
        i = int(np.flatnonzero(unknown)[0])
        raise InputError(f"{_where(label, i, 'time_s')}: time {t[i]:g} of vessel "
                         f"{tra['vessel_id'].iloc[i]!r} is not a time of {DYNAMICS_FILE}; "
                         f"Traffic times must match ShipDynamics times")
    vessel_ids, vessel = np.unique(tra["vessel_id"].to_numpy(dtype=str), return_inverse=True)
    key = vessel * T + idx
    order = np.argsort(key, kind="stable")
    repeat = order[1:][key[order][1:] == key[order][:-1]]  # later rows of a (vessel, time) pair
    if len(repeat):
        i = int(repeat.min())
        raise InputError(f"{_where(label, i, 'time_s')}: vessel {tra['vessel_id'].iloc[i]!r} has "
                         f"a second row for time {t[i]:g}; one row per vessel per second")
    have = np.zeros((len(vessel_ids), T), bool)
    have[vessel, idx] = True
    for k in np.flatnonzero(~have.all(axis=1)):
        gap = times[~have[k]]
        raise InputError(f"{label}: vessel {str(vessel_ids[k])!r} has no row for time {gap[0]:g} "
                         f"({len(gap)} of the {T} {DYNAMICS_FILE} times missing); "
                         f"Traffic times must match ShipDynamics times")
    return tra.assign(t_index=idx, v_index=vessel).iloc[order].reset_index(drop=True)


def read_log(path: Path, run_id: str) -> dict:
    """Log.csv: exactly one entry, for this run, with two grades in 0-10."""
    if not path.is_file():
        raise InputError(f"{path}: file missing: run {run_id!r} has no Log entry (its grades); "
                         f"add {LOG_FILE} with {', '.join(LOG_COLUMNS)} or leave the run out "
                         f"(--skip-bad)")
    try:
        df = _read_csv(path, LOG_COLUMNS)
    except InputError as err:
        if "file is empty" in str(err):
            raise InputError(f"{path}: file is empty: run {run_id!r} has no Log entry; expected "
                             f"one row with {', '.join(LOG_COLUMNS)}") from None
        raise
    if len(df) != 1:
        what = "no Log entry (header only)" if len(df) == 0 else f"{len(df)} Log entries"
        raise InputError(f"{path}: run {run_id!r} has {what}; a run needs exactly one row "
                         f"{', '.join(LOG_COLUMNS)}")
    log = _typed(df, LOG_COLUMNS, path).iloc[0].to_dict()
    if log["run_id"] != run_id:
        raise InputError(f"{_where(str(path), 0, 'run_id')}: says {log['run_id']!r} but the "
                         f"folder is {run_id!r}; the Log entry must belong to its run folder")
    return {k: (float(v) if k in GRADE_COLUMNS else str(v)) for k, v in log.items()}


# ----------------------------------------------------------------------------------------------
# From validated tables to a Run


def course_and_speed(x: np.ndarray, y: np.ndarray, time: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Course over ground [deg, [0, 360)] and speed [m/s] from successive positions.

    Central differences inside, one-sided at the two ends (:func:`numpy.gradient`).

    Args:
        x, y: positions ``(T, ...)`` [m] (time on the first axis).
        time: ``(T,)`` [s], strictly increasing, ``T >= 2``.

    Returns:
        ``(course_deg, speed_ms)``, each of the shape of ``x``.
    """
    vx = np.gradient(x, time, axis=0)
    vy = np.gradient(y, time, axis=0)
    return geo.bearing(vx, vy), np.hypot(vx, vy)


def _build_run(run_id: str, dyn: pd.DataFrame, tra: pd.DataFrame, log: dict) -> Run:
    """Project to the local frame, recompute COG/SOG, align the other vessels on time."""
    t = dyn["time_s"].to_numpy()
    x, y = geo.to_local(dyn["lat_deg"].to_numpy(), dyn["lon_deg"].to_numpy())
    cog, speed = course_and_speed(x, y, t)
    own = dyn.assign(x_m=x, y_m=y, cog_calc_deg=cog, sog_calc_kn=speed / KNOT, speed_ms=speed)

    vessel_ids = tuple(str(v) for v in np.unique(tra["vessel_id"].to_numpy(dtype=str)))
    n, T = len(vessel_ids), len(t)
    col = tra["v_index"].to_numpy()
    ox, oy = geo.to_local(tra["lat_deg"].to_numpy(), tra["lon_deg"].to_numpy())
    pos = np.zeros((T, n, 2))
    pos[tra["t_index"].to_numpy(), col] = np.stack([ox, oy], axis=-1)
    o_course, o_speed = course_and_speed(pos[..., 0], pos[..., 1], t)
    tra = tra.assign(
        x_m=ox, y_m=oy,
        cog_calc_deg=o_course[tra["t_index"].to_numpy(), col],
        sog_calc_kn=o_speed[tra["t_index"].to_numpy(), col] / KNOT,
    ).drop(columns=["t_index", "v_index"])
    return Run(run_id=run_id, own=own, traffic=tra, log=log, vessel_ids=vessel_ids,
               others_pos=pos, others_course=o_course, others_speed=o_speed)


def _validate_run(run_dir: Path, trajectory_length: int) -> tuple:
    """All checks of one run folder; the validated tables, nothing computed yet."""
    run_id = run_dir.name
    log = read_log(run_dir / LOG_FILE, run_id)
    dyn = read_dynamics(run_dir / DYNAMICS_FILE, trajectory_length)
    tra = read_traffic(run_dir / TRAFFIC_FILE, dyn["time_s"].to_numpy())
    return run_id, dyn, tra, log


def read_run(run_dir: Path, trajectory_length: int = DEFAULT_TRAJECTORY_LENGTH) -> Run:
    """One run folder, validated and projected (raises :class:`InputError` on bad input)."""
    return _build_run(*_validate_run(Path(run_dir), trajectory_length))


def run_folders(path: Path) -> list[Path]:
    """The run folders of a dataset folder, sorted by name (raises if there are none)."""
    path = Path(path)
    if not path.is_dir():
        raise InputError(f"{path}: dataset folder does not exist; make one with "
                         f"`python -m shipstudy generate-data` or give the folder of your logs")
    folders = sorted(p for p in path.iterdir() if p.is_dir() and not p.name.startswith("."))
    if not folders:
        raise InputError(f"{path}: no run folders in it; a dataset holds one folder per run "
                         f"with {DYNAMICS_FILE}, {TRAFFIC_FILE} and {LOG_FILE}")
    return folders


def load_dataset(path: Path, skip_bad: bool = False,
                 trajectory_length: int = DEFAULT_TRAJECTORY_LENGTH,
                 progress: bool = True) -> Dataset:
    """Read and validate every run of a dataset folder.

    All runs are validated before any is projected. The first bad run raises
    :class:`InputError`, unless ``skip_bad``: then it is left out and listed in
    ``Dataset.skipped`` with the reason.

    Args:
        path: the dataset folder (one subfolder per run).
        skip_bad: leave bad runs out (reported) instead of raising.
        trajectory_length: a run needs at least ``trajectory_length + 1`` samples.
        progress: show a progress bar.

    Returns:
        The :class:`Dataset`, runs sorted by run id.
    """
    folders = run_folders(path)
    checked, skipped = [], []
    for folder in progress_bar(folders, desc="validating runs", progress=progress, leave=False):
        try:
            checked.append(_validate_run(folder, trajectory_length))
        except InputError as err:
            if not skip_bad:
                raise
            skipped.append(SkippedRun(folder.name, str(err)))
    if not checked:
        raise InputError(f"{path}: no valid runs ({len(skipped)} skipped: first reason: "
                         f"{skipped[0].reason})")
    runs = [_build_run(*c) for c in checked]
    return Dataset(path=Path(path), runs=runs, skipped=skipped)
