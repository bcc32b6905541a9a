"""The thesis's evaluation figures (§5.3.1-§5.3.2): fig. 5.5 (four simple situations) and fig. 5.6 (the Rotterdam run).

:func:`draw_moment` draws a recorded track (:class:`shipstudy.sim.episode.Track`) up to a
moment, zoomed on own ship or not; :func:`situations_figure` sails an agent through the nominal
scenarios of the four simple families and draws them (fig. 5.5); :func:`rotterdam_figure` draws
a channel run whole and each of its stages at two moments, :func:`stage_moments` before and after
own ship is nearest the stage's ships (fig. 5.6). For notebook 07, :func:`ais_picture` draws a
recording's tracks and :func:`traffic_figure` the synthetic traffic against the real one. No
stage module imports this one.
"""

from __future__ import annotations

import numpy as np

from shipstudy.evaluation import families
from shipstudy.evaluation.metrics import distances, min_distance
from shipstudy.evaluation.runner import env_seed
from shipstudy.sim import dynamics
from shipstudy.sim.episode import Episode, Track, outcome, run_episode

SITUATIONS = ("open-water", "overtaking", "head-on", "crossing-starboard")
"""The families drawn in the thesis's fig. 5.5: destination, overtaking, head-on, crossing."""


def draw_moment(ax, track: Track, step: int | None = None, title: str | None = None,
                half_width_m: float | None = None, scale: float = 3.0):
    """Draw a track up to moment ``step`` (default: the end), optionally zoomed on own ship.

    Args:
        half_width_m: show a square of this half width [m] around own ship; None: everything.
        scale: ship outlines drawn this many times their real size.
    """
    from shipstudy.sim import render

    step = len(track.own_pos) - 1 if step is None else int(np.clip(step, 0, len(track.own_pos) - 1))
    part = track.until(step)
    if track.land is not None:
        draw_land(ax, track.land)
    render.draw(ax, part.own_pos, part.own_heading[-1], part.others_pos, part.others_heading[-1],
                track.destination, track.channel, scale, title)
    if half_width_m is not None:
        centre, half = part.own_pos[-1], half_width_m
    else:  # a square around everything drawn, so that panels side by side share a shape
        pts = np.concatenate([part.own_pos, part.others_pos.reshape(-1, 2), track.destination[None]])
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        centre, half = (lo + hi) / 2, 0.55 * float(np.max(hi - lo)) + 300.0
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.locator_params(nbins=5)
    return ax


def draw_land(ax, land, km: float = 1.0) -> None:
    """Shade the land cells of a :class:`shipstudy.sim.land.LandMask` (axes in metres / ``km``)."""
    from matplotlib.colors import ListedColormap

    west, east, south, north = land.extent
    ax.imshow(np.ma.masked_equal(land.grid, 0), origin="lower", extent=(west / km, east / km, south / km, north / km),
              cmap=ListedColormap(["#d9c9a3"]), interpolation="nearest", zorder=0)


def situations_figure(agent, seed: int = 0, names=SITUATIONS, variant: int | None = None):
    """The thesis's fig. 5.5: the agent in the four simple situations, drawn at the episode's end.

    Args:
        agent: the agent to sail them.
        names: four family names.
        variant: which variant of each family (None: the nominal scenario).

    Returns:
        ``(figure, episodes)``.
    """
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(9, 9), dpi=100)
    episodes = []
    for i, (ax, name) in enumerate(zip(axes.flat, names)):
        family = families.load(name)
        scenario = family.nominal() if variant is None else family.variant(variant, seed)
        episode = run_episode(agent, scenario, env_seed(seed, i, name))
        episodes.append(episode)
        d = min_distance(episode.track)
        extra = f", closest {d:.0f} m" if np.isfinite(d) else ""
        draw_moment(ax, episode.track, title=f"{name}: {outcome(episode)}, "
                    f"{episode.track.duration_s:.0f} s{extra}")
        ax.title.set_fontsize(9)
    fig.suptitle(f"{agent.name} in the four simple situations (thesis fig. 5.5)")
    fig.tight_layout()
    return fig, episodes


def stage_moments(track: Track, stages: dict[str, list[int]], lead_s: float = 180.0) -> dict:
    """Two moments per stage: ``lead_s`` before and after own ship is nearest the stage's ships.

    Returns:
        ``{stage: (step_before, step_after)}`` clipped to the episode, or ``{stage: None}`` for a
        stage the run never got to (still nearing its ships, not collided with one, at the end).
    """
    d = distances(track)
    last = len(track.own_pos) - 1
    lead = int(round(lead_s / track.dt))
    out = {}
    for name, ships in stages.items():
        near = d[:, ships].min(axis=1)
        nearest = int(np.argmin(near))
        unreached = nearest == last and near[last] >= dynamics.COLLISION_DISTANCE
        out[name] = None if unreached else (max(0, nearest - lead), min(last, nearest + lead))
    return out


def rotterdam_figure(episode: Episode, family, lead_s: float = 180.0, half_width_m: float = 2500.0):
    """The thesis's fig. 5.6: the whole channel run on top, then each stage at a pair of moments.

    Args:
        episode: a run of the family (e.g. :func:`shipstudy.evaluation.runner.sail_variant`).
        family: the family (name or :class:`families.Family`), for its ``stages``.
        lead_s: the moments are this long before and after own ship is nearest the stage's ships.
        half_width_m: half width of the square shown around own ship at each moment [m].
    """
    import matplotlib.pyplot as plt

    family = families.load(family)
    moments = stage_moments(episode.track, family.stages, lead_s)
    fig = plt.figure(figsize=(10, 3 + 4 * len(moments)), dpi=100)
    grid = fig.add_gridspec(1 + len(moments), 2, height_ratios=[0.7] + [1.0] * len(moments))
    overview = fig.add_subplot(grid[0, :])
    end = f"{outcome(episode)} after {episode.track.duration_s:.0f} s"
    draw_moment(overview, episode.track, scale=1.0, title=f"{episode.scenario}: {end}")
    overview.set_aspect("auto")
    if episode.track.channel is not None:  # the channel and a margin, not the traffic far off it
        lo, hi = episode.track.channel.min(axis=0), episode.track.channel.max(axis=0)
        overview.set_xlim(lo[0] - 1000.0, hi[0] + 1000.0)
        overview.set_ylim(lo[1] - 2500.0, hi[1] + 2500.0)
    for row, (stage, steps) in enumerate(moments.items(), start=1):
        if steps is None:
            ax = fig.add_subplot(grid[row, :])
            ax.text(0.5, 0.5, f"{stage}: not reached (the run ended: {end})", ha="center",
                    va="center", transform=ax.transAxes)
            ax.set_axis_off()
            continue
        for col, t in enumerate(steps):
            ax = fig.add_subplot(grid[row, col])
            draw_moment(ax, episode.track, t, f"{stage}: t = {t * episode.track.dt:.0f} s",
                        half_width_m, scale=2.0)
            ax.title.set_fontsize(9)
    fig.tight_layout()
    return fig


# --- real traffic (notebook 07) --------------------------------------------------------------------

def ais_picture(tracks: dict, found=None, title: str = "", km: float = 1000.0, land=None):
    """Every vessel's recorded track, coloured by speed, moored ones grey; the encounters' first
    detections (``found``: a list of :class:`shipstudy.evaluation.real_encounters.Encounter`) marked;
    ``land`` (a :class:`shipstudy.sim.land.LandMask` in the tracks' frame) shaded."""
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    from shipstudy.sim import ais

    fig, ax = plt.subplots(figsize=(9, 7), dpi=100)
    segments, speeds = [], []
    for tr in tracks.values():
        p = tr.pos[::10] / km
        if len(p) < 2:
            continue
        segments += list(np.stack([p[:-1], p[1:]], axis=1))
        speeds += list(tr.speed[::10][:-1] / ais.KNOT)
    lines = LineCollection(segments, array=np.asarray(speeds), cmap="viridis", linewidths=1.2)
    lines.set_clim(0.0, 25.0)
    ax.add_collection(lines)
    fig.colorbar(lines, ax=ax, label="speed over ground [kn]")
    for e in found or []:
        p = tracks[e.own].at(np.array([e.t0]))[0][0] / km
        ax.plot(*p, "o", mfc="none", mec="crimson", ms=7)
    if found:
        ax.plot([], [], "o", mfc="none", mec="crimson", label="an encounter found (first detection)")
        ax.legend(loc="upper right", fontsize=8)
    ax.autoscale()
    if land is not None:
        x0, x1, y0, y1 = ax.get_xlim() + ax.get_ylim()
        draw_land(ax, land, km)
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x east [km]")
    ax.set_ylabel("y north [km]")
    ax.set_title(title)
    return fig


def traffic_figure(motions, found):
    """Speed, turn rate, encounter types, CPA and TCPA at first detection, one colour per source
    (:mod:`shipstudy.evaluation.traffic`)."""
    import matplotlib.pyplot as plt

    from shipstudy.evaluation.traffic import GROUPS

    fig, axes = plt.subplots(1, 5, figsize=(17, 3.6), dpi=100)
    sources = list(dict.fromkeys(motions["source"]))
    for k, source in enumerate(sources):
        m, e = motions[motions["source"] == source], found[found["source"] == source]
        style = dict(histtype="step", density=True, lw=1.6, label=source)
        axes[0].hist(m["speed_kn"], bins=np.arange(0, 31, 1.0), **style)
        axes[1].hist(np.log10(m["turn_deg_s"] + 1e-3), bins=np.linspace(-3, 1, 41), **style)
        shares = e["type"].map(GROUPS).value_counts(normalize=True)
        kinds = ["head-on", "crossing", "overtaking"]
        axes[2].bar(np.arange(3) + 0.4 * k, [shares.get(x, 0.0) for x in kinds], width=0.4, label=source)
        axes[2].set_xticks(np.arange(3) + 0.2, kinds)
        axes[3].hist(e["dcpa_m"], bins=np.linspace(0, 1000, 21), **style)
        axes[4].hist(e["tcpa_s"], bins=np.linspace(0, 600, 21), **style)
    for ax, label in zip(axes, ["speed [kn]", "log10 turn rate [deg/s]", "encounter type (share)",
                                "CPA at first detection [m]", "TCPA at first detection [s]"]):
        ax.set_xlabel(label)
    axes[0].set_ylabel("density")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    return fig
