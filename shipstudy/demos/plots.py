"""Figures of the school, the grades and the state grid (thesis ch. 3 and §5.1), with matplotlib.

Every function draws on a new figure (or on ``ax`` when given) and returns the figure; the
notebooks save it with :func:`shipstudy.config.figure_path`. Maps are drawn in the local frame
(:mod:`shipstudy.geo`) in kilometres, x east and y north.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import matplotlib

if "MPLBACKEND" not in os.environ:  # headless by default; keep an explicit choice (Jupyter's inline)
    matplotlib.use("Agg", force=False)
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import PowerNorm  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from shipstudy import features, geo, states  # noqa: E402
from shipstudy.errors import InputError  # noqa: E402
from shipstudy.sim.render import OTHER_COLOUR, OWN_COLOUR, ship_outline  # noqa: E402

KM = 1000.0
"""Metres per kilometre: maps are drawn in km."""
DPI = 100
"""Resolution of the saved figures [dots per inch]."""
KEPT_COLOUR, REJECTED_COLOUR = "tab:green", "tab:gray"
ROTTERDAM_BOUNDS = (2.6, 4.25, 51.78, 52.2)
"""Default chart window (lon_min, lon_max, lat_min, lat_max) [deg]: the Maas approach and Eurogeul."""
ROTTERDAM_PLACES = {"Rotterdam (Maasmond) →": (52.02, 4.2)}
"""Labels written on the default chart: where the channel leads [lat, lon deg]."""
CHANNEL_NAMES = ("DW route naar Europoort",)
"""Chart areas highlighted as the channel: the Eurogeul, the deep-water route into Rotterdam."""
FEATURE_LABELS = {"rudder": "rudder angle [deg]", "dest_angle": "destination angle [deg]",
                  "dcpa": "D_CPA [m]", "max_dcpa_angle": "max-D_CPA angle [deg]"}
FEATURE_RANGES = {"rudder": (-35.0, 35.0), "dest_angle": (-180.0, 180.0),
                  "dcpa": (0.0, features.DCPA_CAP), "max_dcpa_angle": (-20.0, 20.0)}
"""Range of each feature [deg or m]: the outer windows run to these ends."""


def _axes(ax=None, figsize=(6, 4), **kwargs):
    if ax is None:
        fig, ax = plt.subplots(figsize=figsize, dpi=DPI, subplot_kw=kwargs or None)
    return ax.figure, ax


def save(fig, path: Path) -> Path:
    """Save a figure at :data:`DPI` (tight bounding box); returns the path. The figure stays open,
    so that a notebook shows it."""
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    return Path(path)


# ----------------------------------------------------------------------------------------------
# Grades (thesis §3.2)


def plot_grade_distribution(table, threshold: float, ax=None):
    """Histogram of the mean grades, kept and rejected runs stacked, the threshold marked.

    Args:
        table: :func:`shipstudy.demos.grading.grade_table` (columns ``grade`` and ``kept``).
        threshold: the grade threshold drawn as a line.
    """
    fig, ax = _axes(ax)
    bins = np.arange(0.0, 10.5, 0.5)
    kept = table["kept"].to_numpy(bool)
    grade = table["grade"].to_numpy(float)
    ax.hist([grade[kept], grade[~kept]], bins=bins, stacked=True, ec="k", lw=0.5,
            color=[KEPT_COLOUR, REJECTED_COLOUR],
            label=[f"kept ({kept.sum()})", f"rejected ({(~kept).sum()})"])
    ax.axvline(threshold, color="k", ls="--", lw=1, label=f"threshold {threshold:g}")
    ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel("mean grade of the two teachers")
    ax.set_ylabel("runs")
    ax.set_title(f"{kept.sum()} of {len(kept)} runs kept (mean grade >= {threshold:g})")
    ax.legend(loc="upper left")
    return fig


def plot_grade_vs_reward(metrics, threshold: float, ax=None):
    """Each run's mean grade against its mean ground-truth reward per sample, collisions marked.

    Args:
        metrics: :func:`shipstudy.demos.demonstrations.run_metrics` (``grade, kept, mean_reward, collided``).
        threshold: the grade threshold drawn as a line.
    """
    fig, ax = _axes(ax)
    kept = metrics["kept"].to_numpy(bool)
    for mask, colour, name in ((kept, KEPT_COLOUR, "kept"), (~kept, REJECTED_COLOUR, "rejected")):
        ax.scatter(metrics["grade"][mask], metrics["mean_reward"][mask], c=colour, ec="k", lw=0.4,
                   s=30, label=f"{name} ({mask.sum()})")
    hit = metrics["collided"].to_numpy(bool)
    if hit.any():
        ax.scatter(metrics["grade"][hit], metrics["mean_reward"][hit], marker="x", c="r", s=50,
                   label=f"collision ({hit.sum()})")
    ax.axvline(threshold, color="k", ls="--", lw=1)
    ax.set_xlabel("mean grade of the two teachers")
    ax.set_ylabel("mean ground-truth reward per sample")
    ax.legend(fontsize=8)
    return fig


# ----------------------------------------------------------------------------------------------
# Runs and maps (thesis §3.1, figs. 3.1-3.2)


def plot_run(run, ax=None, channel=None, marks_every_s: float = 300.0, scale: float = 3.0):
    """One run on the map: own track, other vessels' tracks, ship outlines every few minutes.

    Args:
        run: a :class:`shipstudy.demos.logs.Run`.
        channel: optional channel polygon ``(n, 2)`` [m, local frame].
        marks_every_s: draw the ships every this many seconds [s].
        scale: ship outlines drawn this many times their size (150 m x 30 m).
    """
    fig, ax = _axes(ax, figsize=(7, 6))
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


def read_chart(path: Path) -> list[tuple[str, list[np.ndarray]]]:
    """The named areas of a GeoJSON chart (Polygon / MultiPolygon features).

    Returns:
        ``[(name, [ring (n, 2) as (lat, lon) deg, ...]), ...]``: the outer ring of each polygon.
    """
    path = Path(path)
    try:
        data = json.loads(path.read_text())
        out = []
        for f in data["features"]:
            geom, name = f["geometry"], " ".join(str(f["properties"].get("name", "")).split())
            polys = geom["coordinates"] if geom["type"] == "MultiPolygon" else [geom["coordinates"]]
            if geom["type"] not in ("Polygon", "MultiPolygon"):
                continue
            out.append((name, [np.asarray(p[0], float)[:, ::-1] for p in polys]))
    except FileNotFoundError:
        raise InputError(f"{path}: chart file not found; give the path of a GeoJSON chart") from None
    except (ValueError, KeyError, TypeError, IndexError) as err:
        raise InputError(f"{path}: not a GeoJSON FeatureCollection of polygons ({err!r})") from None
    return out


def plot_chart(path: Path, ax=None, bounds=ROTTERDAM_BOUNDS, highlight=CHANNEL_NAMES,
               runs=(), channel=None, places=ROTTERDAM_PLACES):
    """A chart's areas in the local frame, the channel highlighted, optionally runs' tracks on top.

    Args:
        path: GeoJSON chart (e.g. ``config.SHARED_DATA / "charts" / ...``).
        bounds: (lon_min, lon_max, lat_min, lat_max) [deg] of the window drawn.
        highlight: names of the areas drawn as the channel.
        runs: :class:`shipstudy.demos.logs.Run` objects whose own tracks are drawn.
        channel: optional polygon ``(n, 2)`` [m] (e.g. the simplified map of :mod:`shipstudy.sim.maps`).
        places: ``{label: (lat, lon)}`` written on the map.
    """
    fig, ax = _axes(ax, figsize=(9, 6))
    for label, (lat, lon) in places.items():
        ax.annotate(label, np.array(geo.to_local(lat, lon)) / KM, fontsize=9, ha="right",
                    va="bottom", zorder=5)
    lon0, lon1, lat0, lat1 = bounds
    for name, rings in read_chart(path):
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


# ----------------------------------------------------------------------------------------------
# The state grid (thesis §3.3, figs. 3.5-3.8)


def window_edges(feature: str) -> np.ndarray:
    """Edges of a feature's windows, outer ends included: ``(n_windows + 1,)`` [deg or m]."""
    values = states.FEATURE_VALUES[states.FEATURE_NAMES.index(feature)]
    lo, hi = FEATURE_RANGES[feature]
    return np.concatenate([[lo], (values[1:] + values[:-1]) / 2.0, [hi]])


def plot_windows(feature: str, ax=None):
    """The windows of an angle feature as a fan seen from above, bow up, starboard to the right.

    Args:
        feature: ``rudder``, ``dest_angle`` or ``max_dcpa_angle``.
    """
    fig, ax = _axes(ax, figsize=(5, 5), projection="polar")
    ax.set_theta_zero_location("N")
    ax.set_theta_direction(-1)  # clockwise: positive (starboard) angles to the right
    edges = window_edges(feature)
    values = states.FEATURE_VALUES[states.FEATURE_NAMES.index(feature)]
    colours = plt.cm.coolwarm(np.linspace(0.0, 1.0, len(values)))
    for k, v in enumerate(values):
        a0, a1 = np.radians(edges[k]), np.radians(edges[k + 1])
        ax.bar((a0 + a1) / 2, 1.0, width=a1 - a0, color=colours[k], ec="k", lw=0.6, alpha=0.8)
        ax.plot([np.radians(v)] * 2, [0, 1.0], color="k", lw=1.2)
        ax.text(np.radians(v), 0.8, f"{v:g}", ha="center", va="center", fontsize=9,
                fontweight="bold", bbox=dict(fc="w", ec="none", alpha=0.7, pad=1))
    ax.set_thetalim(np.radians(edges[0]), np.radians(edges[-1]))
    ticks = edges[1:] if edges[-1] - edges[0] >= 360.0 else edges  # full circle: -180 is +180
    ax.set_xticks(np.radians(ticks), [f"{e:g}" for e in ticks], fontsize=8)
    ax.set_yticks([])
    ax.grid(False)
    ax.set_title(f"{FEATURE_LABELS[feature]}: {len(values)} windows, + to starboard\n(bold: window "
                 f"values; outer labels: window edges)", fontsize=10)
    return fig


def plot_dcpa_situation(run, index: int):
    """A situation of a run and its D_CPA trace with the chosen max-D_CPA angle (thesis fig. 3.8).

    Left: the ships at sample ``index``, their straight-line tracks up to the closest approach of
    the most dangerous vessel (the smallest DCPA within the 900 s horizon, circled), and the own
    ship's fan of trial headings (-20..+20 deg) with the chosen one. Right: the D_CPA over the fan
    (:func:`shipstudy.features.dcpa_trace`) and the max-D_CPA angle.
    """
    own_pos, heading = run.own_pos[index], float(run.own["heading_deg"].iloc[index])
    speed = float(run.own["speed_ms"].iloc[index])
    others = (run.others_pos[index], run.others_course[index], run.others_speed[index])
    angles, trace = features.dcpa_trace(own_pos, heading, speed, *others, run.valid[index])
    chosen = features.max_dcpa_angle(angles, trace)
    d, tcpa = features.cpa(own_pos, heading, speed, *others)
    d = np.where((tcpa >= 0) & (tcpa <= features.TCPA_HORIZON), d, np.inf)
    danger = int(np.argmin(d)) if np.isfinite(d).any() else None
    horizon = max(300.0, float(tcpa[danger])) if danger is not None else 600.0
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5), dpi=DPI)
    _draw_situation(left, own_pos, heading, speed, others, angles, chosen, horizon, danger)
    left.set_title(f"{run.run_id} at t = {run.time[index]:.0f} s (tracks: next {horizon / 60:.0f} min)")
    right.plot(angles, trace, "o-", ms=3, color=OWN_COLOUR)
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


def plot_state_histogram(state_seq, x: str = "dest_angle", y: str = "rudder", ax=None,
                         normalise: bool = True):
    """2-D histogram of expert states over two features' windows (thesis figs. 5.1-5.3).

    Args:
        state_seq: ``(N,)`` state indices.
        x, y: feature names (see :data:`shipstudy.states.FEATURE_NAMES`).
        normalise: colour each column by its share (the distribution of ``y`` given the ``x``
            window); the numbers printed are counts either way.
    """
    fig, ax = _axes(ax, figsize=(6, 4.5))
    w = states.window_indices(np.asarray(state_seq))
    ix, iy = states.FEATURE_NAMES.index(x), states.FEATURE_NAMES.index(y)
    vx, vy = states.FEATURE_VALUES[ix], states.FEATURE_VALUES[iy]
    counts = np.zeros((len(vy), len(vx)), int)
    np.add.at(counts, (w[..., iy].ravel(), w[..., ix].ravel()), 1)
    shown = counts / np.maximum(counts.sum(axis=0, keepdims=True), 1) if normalise else counts
    im = ax.imshow(shown, origin="lower", cmap="viridis", aspect="auto",
                   norm=PowerNorm(0.5, vmin=0.0, vmax=max(shown.max(), 1e-12)))
    for (r, c), n in np.ndenumerate(counts):
        ax.text(c, r, str(n), ha="center", va="center", fontsize=7,
                color="w" if shown[r, c] < 0.4 * shown.max() else "k")
    ax.set_xticks(range(len(vx)), [f"{v:g}" for v in vx])
    ax.set_yticks(range(len(vy)), [f"{v:g}" for v in vy])
    ax.set_xlabel(f"{FEATURE_LABELS[x]} (window)")
    ax.set_ylabel(f"{FEATURE_LABELS[y]} (window)")
    fig.colorbar(im, ax=ax, label=(f"share of the {x} window" if normalise else "samples")
                 + " (square-root scale)")
    ax.set_title(f"{y} against {x} ({int(counts.sum())} samples)")
    return fig
