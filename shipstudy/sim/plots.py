"""Figures of the world the ships sail in (thesis §3.1.1, §3.2.2 and §3.3.3: figs. 3.1, 3.2 and 3.8).

* :func:`plot_chart`: the areas of a GeoJSON chart around Rotterdam, the channel highlighted, the
  school's tracks on top (fig. 3.2);
* :func:`plot_run`: one run on the map, own and other vessels' tracks, the ships drawn every few
  minutes (fig. 3.1);
* :func:`plot_dcpa_situation`: the ships at one moment of a run, the own ship's fan of trial
  headings, and the D_CPA over the fan that gives the max-D_CPA angle feature (fig. 3.8).

Maps are drawn in the local frame (:mod:`shipstudy.geo`) in kilometres, x east and y north; the
ships in the colours and outlines of :mod:`shipstudy.sim.render`. Each function returns its figure
(:func:`shipstudy.plotting.save_figure` saves it).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Polygon

from shipstudy import features, geo
from shipstudy.plotting import DPI, KM, new_axes
from shipstudy.sim import charts
from shipstudy.sim.render import OTHER_COLOUR, OWN_COLOUR, ship_outline

ROTTERDAM_BOUNDS = (2.6, 4.25, 51.78, 52.2)
"""Default chart window (lon_min, lon_max, lat_min, lat_max) [deg]: the Maas approach and Eurogeul."""
ROTTERDAM_PLACES = {"Rotterdam (Maasmond) →": (52.02, 4.2)}
"""Labels written on the default chart: where the channel leads [lat, lon deg]."""
CHANNEL_NAMES = ("DW route naar Europoort",)
"""Chart areas highlighted as the channel: the Eurogeul, the deep-water route into Rotterdam."""


def plot_chart(path: Path, ax=None, bounds=ROTTERDAM_BOUNDS, highlight=CHANNEL_NAMES,
               runs=(), channel=None, places=ROTTERDAM_PLACES):
    """A chart's areas in the local frame, the channel highlighted, optionally runs' tracks on top.

    Args:
        path: GeoJSON chart (e.g. ``config.CHART``).
        bounds: (lon_min, lon_max, lat_min, lat_max) [deg] of the window drawn.
        highlight: names of the areas drawn as the channel.
        runs: :class:`shipstudy.demos.logs.Run` objects whose own tracks are drawn.
        channel: optional polygon ``(n, 2)`` [m] (e.g. the simplified map of :mod:`shipstudy.sim.maps`).
        places: ``{label: (lat, lon)}`` written on the map.
    """
    fig, ax = new_axes(ax, figsize=(9, 6))
    for label, (lat, lon) in places.items():
        ax.annotate(label, np.array(geo.to_local(lat, lon)) / KM, fontsize=9, ha="right",
                    va="bottom", zorder=5)
    lon0, lon1, lat0, lat1 = bounds
    for name, rings in charts.read_areas(path):
        for ring in rings:
            lat, lon = ring[:, 0], ring[:, 1]
            if lon.max() < lon0 or lon.min() > lon1 or lat.max() < lat0 or lat.min() > lat1:
                continue
            x, y = geo.to_local(lat, lon)
            hot = name in highlight
            ax.add_patch(Polygon(np.stack([x, y], -1) / KM, closed=True, zorder=2 if hot else 1,
                                 fc="#9ecae1" if hot else "#f0f0f0", ec="#3182bd" if hot else "#999",
                                 lw=1.0 if hot else 0.5, alpha=0.9))
    if channel is not None:
        ax.add_patch(Polygon(np.asarray(channel) / KM, closed=True, fill=False, ec="navy", lw=1.5,
                             ls="--", zorder=3, label="study channel (simplified)"))
    for k, run in enumerate(runs):
        ax.plot(*(run.own_pos / KM).T, color=OWN_COLOUR, lw=0.6, alpha=0.6, zorder=4,
                label="school runs (own ship)" if k == 0 else None)
    (x0, y0), (x1, y1) = [np.array(geo.to_local(la, lo)) / KM for la, lo in ((lat0, lon0), (lat1, lon1))]
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x east [km]")
    ax.set_ylabel("y north [km]")
    ax.set_title(f"{Path(path).name}: {', '.join(highlight)} highlighted")
    if channel is not None or runs:
        ax.legend(loc="lower right", fontsize=8)
    return fig


def plot_run(run, ax=None, channel=None, marks_every_s: float = 300.0, scale: float = 3.0):
    """One run on the map: own track, other vessels' tracks, ship outlines every few minutes.

    Args:
        run: a run of the school as its logs give it (:class:`shipstudy.demos.logs.Run`: ``run_id``,
            ``time`` ``(T,)``, ``own_pos`` ``(T, 2)``, ``own["heading_deg"]``, ``vessel_ids``,
            ``others_pos`` ``(T, n, 2)``, ``others_course`` ``(T, n)``, ``destination``, ``grade``,
            ``duration_s``).
        channel: optional channel polygon ``(n, 2)`` [m, local frame].
        marks_every_s: draw the ships every this many seconds [s].
        scale: ship outlines drawn this many times their size (150 m x 30 m).
    """
    fig, ax = new_axes(ax, figsize=(7, 6))
    if channel is not None:
        ax.add_patch(Polygon(np.asarray(channel) / KM, closed=True, fc="#dfeef7", ec="#6f9fc0",
                             lw=1, zorder=0, label="channel"))
    t = run.time - run.time[0]
    marks = np.flatnonzero(np.isclose(np.mod(t, marks_every_s), 0.0))
    own = run.own_pos
    ax.plot(*(own / KM).T, color=OWN_COLOUR, lw=1.5, label=f"own ship ({run.run_id})")
    for k, vid in enumerate(run.vessel_ids):
        ax.plot(*(run.others_pos[:, k] / KM).T, color=OTHER_COLOUR, lw=0.8, alpha=0.8,
                label="other vessels" if k == 0 else None)
        ax.annotate(vid, run.others_pos[0, k] / KM, fontsize=7, color=OTHER_COLOUR)
    heading = run.own["heading_deg"].to_numpy()
    for i in marks:
        ax.add_patch(Polygon(ship_outline(own[i], heading[i], 150 * scale, 30 * scale) / KM,
                             fc=OWN_COLOUR, ec="k", lw=0.4, zorder=3))
        for k in range(len(run.vessel_ids)):
            ax.add_patch(Polygon(ship_outline(run.others_pos[i, k], run.others_course[i, k],
                                              150 * scale, 30 * scale) / KM,
                                 fc=OTHER_COLOUR, ec="k", lw=0.4, zorder=3))
    ax.plot(*(run.destination / KM), marker="*", color="gold", mec="k", ms=14, zorder=4,
            label="destination (last position)")
    ax.set_aspect("equal")
    ax.set_xlabel("x east [km]")
    ax.set_ylabel("y north [km]")
    ax.set_title(f"{run.run_id}: {run.duration_s / 60:.0f} min, grade {run.grade:g}, "
                 f"ships every {marks_every_s / 60:g} min")
    ax.legend(loc="best", fontsize=8)
    return fig


def plot_dcpa_situation(run, index: int, channel=None):
    """A situation of a run and its D_CPA trace with the chosen max-D_CPA angle (thesis fig. 3.8).

    Left: the ships at sample ``index``, their straight-line tracks up to the closest approach of
    the most dangerous vessel (the smallest DCPA within the 900 s horizon, circled), and the own
    ship's fan of trial headings (-20..+20 deg) with the chosen one. Right: the D_CPA over the fan
    (:func:`shipstudy.features.dcpa_trace`) and the max-D_CPA angle.

    Args:
        run: a run of the school as its logs give it (:class:`shipstudy.demos.logs.Run`: ``own_pos``,
            ``own["heading_deg"]``, ``own["speed_ms"]``, ``others_pos``, ``others_course``,
            ``others_speed``, ``valid``, ``run_id``, ``time``).
        index: the sample drawn, a row of ``run.own``.
        channel: a channel polygon ``(m, 2)`` [m] whose edge enters the trace (the study's
            navigation, :mod:`shipstudy.features`), drawn on the left; the ships-only trace is then
            drawn beside it, dashed. None: the thesis's trace.
    """
    own_pos, heading = run.own_pos[index], float(run.own["heading_deg"].iloc[index])
    speed = float(run.own["speed_ms"].iloc[index])
    others = (run.others_pos[index], run.others_course[index], run.others_speed[index])
    angles, trace = features.dcpa_trace(own_pos, heading, speed, *others, run.valid[index], channel=channel)
    chosen = features.max_dcpa_angle(angles, trace)
    d, tcpa = features.cpa(own_pos, heading, speed, *others)
    d = np.where((tcpa >= 0) & (tcpa <= features.TCPA_HORIZON), d, np.inf)
    danger = int(np.argmin(d)) if np.isfinite(d).any() else None
    horizon = max(300.0, float(tcpa[danger])) if danger is not None else 600.0
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5), dpi=DPI)
    _draw_situation(left, own_pos, heading, speed, others, angles, chosen, horizon, danger)
    if channel is not None:
        ring = np.vstack([channel, channel[:1]])
        view = left.axis()
        left.plot(*ring.T / KM, color="0.35", lw=1.2, label="channel edge")
        left.axis(view)
        left.legend(fontsize=8, loc="best")
        _, ships_only = features.dcpa_trace(own_pos, heading, speed, *others, run.valid[index])
        right.plot(angles, ships_only, "--", color="0.5", lw=1, label="ships alone")
    left.set_title(f"{run.run_id} at t = {run.time[index]:.0f} s (tracks: next {horizon / 60:.0f} min)")
    name = "D_CPA trace" + (" (ships and edge)" if channel is not None else "")
    right.plot(angles, trace, "o-", ms=3, color=OWN_COLOUR, label=name)
    right.axvline(chosen, color="green", lw=2, label=f"max-D_CPA angle {chosen:+g} deg")
    right.axhline(features.MAX_DCPA_SHARE * trace.max(), color="gray", ls=":", lw=1,
                  label=f"{features.MAX_DCPA_SHARE:g} x highest D_CPA")
    right.set_xlabel("relative heading tried [deg, + starboard]")
    right.set_ylabel("D_CPA [m]")
    right.set_title(f"D_CPA trace (D_CPA now: {trace[angles == 0][0]:.0f} m)")
    right.legend(fontsize=8)
    return fig


def _draw_situation(ax, own_pos, heading, speed, others, angles, chosen, horizon, danger):
    """Left panel of :func:`plot_dcpa_situation`, in km; the view holds both ships' tracks."""
    pos, course, o_speed = others
    reach = speed * horizon
    points = [own_pos]
    for a in angles[::5]:
        end = own_pos + geo.heading_vector(heading + a, reach)
        ax.plot(*np.stack([own_pos, end]).T / KM, color=OWN_COLOUR, lw=0.4, alpha=0.5)
        points.append(end)
    end = own_pos + geo.heading_vector(heading + chosen, reach)
    ax.plot(*np.stack([own_pos, end]).T / KM, color="green", lw=2,
            label=f"max-D_CPA heading ({chosen:+g} deg)")
    ax.add_patch(Polygon(ship_outline(own_pos, heading, 450, 90) / KM, fc=OWN_COLOUR, ec="k"))
    for k in range(len(pos)):
        future = pos[k] + geo.heading_vector(course[k], o_speed[k] * horizon)
        ax.plot(*np.stack([pos[k], future]).T / KM, color=OTHER_COLOUR, lw=1, ls="--")
        ax.add_patch(Polygon(ship_outline(pos[k], course[k], 450, 90) / KM, fc=OTHER_COLOUR, ec="k"))
        if k == danger:
            ax.plot(*pos[k] / KM, "o", mfc="none", mec="k", ms=14, label="most dangerous vessel")
            points += [pos[k], future]
    lo, hi = np.min(points, axis=0) - 1000.0, np.max(points, axis=0) + 1000.0
    centre, half = (lo + hi) / 2, (hi - lo).max() / 2
    ax.set_xlim((centre[0] - half) / KM, (centre[0] + half) / KM)
    ax.set_ylim((centre[1] - half) / KM, (centre[1] + half) / KM)
    ax.set_aspect("equal")
    ax.set_xlabel("x east [km]")
    ax.set_ylabel("y north [km]")
    ax.legend(fontsize=8, loc="best")
