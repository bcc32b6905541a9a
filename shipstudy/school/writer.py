"""Writing one run as the thesis's three CSV files (the contract in ``data/README.md``, thesis §3.1.1).

Positions are converted from the local frame to WGS84 (:func:`shipstudy.geo.to_latlon`); course
and speed over ground are computed from the simulated motion (central differences of the
positions over one second, one-sided at the ends). Headings and courses are relative to the
local frame's grid north, within 0.4 deg of true north over the channel. Numbers are written with
fixed decimals (lat/lon 7, the rest 2), ``\\n`` line ends, so one seed gives identical bytes.

The text is exactly what ``pandas.DataFrame.to_csv(index=False, lineterminator="\\n")`` writes
for the formatted columns (``tests/test_school.py`` checks it); it is joined here directly,
ten times faster than pandas for the 6 million rows of the full school's traffic.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from shipstudy import geo

KNOT_M_S = 1852.0 / 3600.0
"""One knot [m/s]."""
ENGINE_ORDER = 1.0
"""Telegraph order of the own ship throughout [fraction, 1 = full ahead]: the speed is constant."""
STILL_M_S = 0.01
"""Below this speed [m/s] the course over ground is taken from the heading."""


def course_speed(pos: np.ndarray, heading: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Course [deg] and speed [kn] over ground of positions ``(T, ..., 2)`` sampled every second.

    Args:
        pos: positions [m] along axis 0 (time).
        heading: ``(T, ...)`` headings [deg], the course of a ship that does not move.

    Returns:
        ``(cog_deg, sog_kn)`` of shape ``(T, ...)``.
    """
    if len(pos) < 2:
        return geo.wrap_heading(heading), np.zeros(pos.shape[:-1])
    v = np.gradient(pos, axis=0)  # [m/s], dt = 1 s
    speed = np.hypot(v[..., 0], v[..., 1])
    cog = np.where(speed < STILL_M_S, heading, geo.bearing(v[..., 0], v[..., 1]))
    return cog, speed / KNOT_M_S


def _fixed(values: np.ndarray, decimals: int) -> list[str]:
    """Numbers as fixed-decimal strings (no negative zero)."""
    fmt = f"%.{decimals}f"
    return [fmt % v for v in (np.round(values, decimals) + 0.0).tolist()]


def _integers(values: np.ndarray) -> list[str]:
    return [str(v) for v in np.asarray(values).tolist()]


def _angle(values: np.ndarray) -> list[str]:
    """Headings as 2-decimal strings in [0, 360) (359.996 is written 0.00, not 360.00)."""
    return _fixed(np.mod(np.round(values, 2), 360.0), 2)


def csv_text(columns: dict[str, list[str]]) -> str:
    """CSV text of columns of formatted values (none holding a comma, quote or line break)."""
    header = ",".join(columns)
    return header + "\n" + "".join(line + "\n" for line in map(",".join, zip(*columns.values())))


def _write(columns: dict[str, list[str]], path: Path) -> None:
    path.write_text(csv_text(columns), newline="\n")


def write_dynamics(path: Path, pos: np.ndarray, heading: np.ndarray, rudder: np.ndarray) -> None:
    """``ShipDynamics.csv``: own positions ``(T, 2)`` [m], ``heading``, ``rudder`` ``(T,)`` [deg]."""
    lat, lon = geo.to_latlon(pos[:, 0], pos[:, 1])
    cog, sog = course_speed(pos, heading)
    _write({
        "time_s": _integers(np.arange(len(pos))),
        "lat_deg": _fixed(lat, 7), "lon_deg": _fixed(lon, 7),
        "cog_deg": _angle(cog), "sog_kn": _fixed(sog, 2), "heading_deg": _angle(heading),
        "rudder_deg": _fixed(rudder, 2), "engine_order": _fixed(np.full(len(pos), ENGINE_ORDER), 2),
    }, path)


def write_traffic(path: Path, pos: np.ndarray, heading: np.ndarray, ids: list[str]) -> None:
    """``Traffic.csv``: every vessel every second, ordered by time then vessel.

    Args:
        pos: ``(T, n, 2)`` positions [m]; heading: ``(T, n)`` courses steered [deg].
        ids: ``n`` vessel ids.
    """
    T, n = pos.shape[:2]
    lat, lon = geo.to_latlon(pos[..., 0].ravel(), pos[..., 1].ravel())
    cog, sog = course_speed(pos, heading)
    _write({
        "time_s": _integers(np.repeat(np.arange(T), n)), "vessel_id": list(ids) * T,
        "lat_deg": _fixed(lat, 7), "lon_deg": _fixed(lon, 7),
        "cog_deg": _angle(cog.ravel()), "sog_kn": _fixed(sog.ravel(), 2),
    }, path)


def write_log(path: Path, run_id: str, student_id: str, grades: np.ndarray) -> None:
    """``Log.csv``: one row with the run, the student and the two teachers' grades."""
    _write({"run_id": [run_id], "student_id": [student_id],
            "grade_teacher_1": _fixed(grades[:1], 1), "grade_teacher_2": _fixed(grades[1:2], 1)}, path)
