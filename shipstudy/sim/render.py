"""Drawing a situation with matplotlib: ships, their tracks, the destination and the channel."""

from __future__ import annotations

import os

import matplotlib
import numpy as np

if "MPLBACKEND" not in os.environ:  # headless by default; keep an explicit choice (Jupyter's inline)
    matplotlib.use("Agg", force=False)
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

OWN_COLOUR = "tab:blue"
OTHER_COLOUR = "tab:red"


def ship_outline(pos, heading_deg, length=150.0, beam=30.0) -> np.ndarray:
    """Vertices ``(5, 2)`` of a pointed ship outline at ``pos`` on ``heading_deg`` [m]."""
    shape = np.array([[0, 0.5], [0.25, 0.2], [0.25, -0.5], [-0.25, -0.5], [-0.25, 0.2]])
    shape = shape * [beam * 2, length]
    h = np.radians(heading_deg)
    rot = np.array([[np.cos(h), np.sin(h)], [-np.sin(h), np.cos(h)]])
    return shape @ rot + np.asarray(pos)


def draw(ax, own_track, own_heading, others_tracks, others_heading, destination, channel=None,
         scale: float = 1.0, title: str | None = None):
    """Draw one situation on ``ax``.

    Args:
        own_track: ``(t, 2)`` own positions so far [m]; the last is the current one.
        own_heading: current own heading [deg].
        others_tracks: ``(t, n, 2)`` other ships' positions so far [m].
        others_heading: ``(n,)`` current headings [deg].
        destination: ``(2,)`` [m].
        channel: optional polygon ``(m, 2)`` [m].
        scale: ship outlines are drawn this many times their real size, to be visible.
    """
    own_track = np.asarray(own_track)
    if channel is not None:
        ax.add_patch(Polygon(channel, closed=True, fc="#dfeef7", ec="#6f9fc0", lw=1, zorder=0))
    ax.plot(*own_track.T, color=OWN_COLOUR, lw=1.2)
    ax.add_patch(Polygon(ship_outline(own_track[-1], own_heading, 150 * scale, 30 * scale),
                         fc=OWN_COLOUR, ec="k", lw=0.5, zorder=3))
    others_tracks = np.asarray(others_tracks)
    for k in range(others_tracks.shape[1]):
        ax.plot(*others_tracks[:, k].T, color=OTHER_COLOUR, lw=0.8, alpha=0.7)
        ax.add_patch(Polygon(ship_outline(others_tracks[-1, k], others_heading[k], 150 * scale,
                                          30 * scale), fc=OTHER_COLOUR, ec="k", lw=0.5, zorder=3))
    ax.plot(*destination, marker="*", color="gold", mec="k", ms=14, zorder=4)
    ax.set_aspect("equal")
    ax.set_xlabel("x east [m]")
    ax.set_ylabel("y north [m]")
    if title:
        ax.set_title(title)
    return ax


def to_rgb_array(fig) -> np.ndarray:
    """The figure as an ``(height, width, 3)`` uint8 image; closes the figure."""
    fig.canvas.draw()
    image = np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
    plt.close(fig)
    return image


def plot_nomoto_response(ax, rudders=(6.0, 15.0, 27.0), seconds: int = 180):
    """Heading and yaw rate after a rudder step from straight running, for a few rudder angles."""
    from shipstudy.sim import dynamics

    t = np.arange(seconds + 1)
    for delta in rudders:
        heading = dynamics.nomoto_heading_closed_form(t, 0.0, 0.0, delta)
        ax.plot(t, heading, label=f"rudder {delta:g} deg")
    ax.set_xlabel("time after the rudder step [s]")
    ax.set_ylabel("heading change [deg]")
    ax.set_title(f"Nomoto response (K = {dynamics.NOMOTO_K} 1/s, T = {dynamics.NOMOTO_T:g} s)")
    ax.legend()
    return ax


def plot_dcpa_trace(ax, angles, trace, chosen: float | None = None):
    """A D_CPA trace over relative headings, with the chosen max-D_CPA angle marked."""
    ax.plot(angles, trace, marker=".", color="k")
    if chosen is not None:
        ax.axvline(chosen, color="tab:green", ls="--", label=f"max-D_CPA angle {chosen:+g} deg")
        ax.legend()
    ax.set_xlabel("relative heading [deg, + starboard]")
    ax.set_ylabel("D_CPA [m]")
    return ax


def plot_features(ax, observations, dt: float = 1.0):
    """The four features ``(t, 4)`` along an episode (D_CPA shown in hundreds of metres)."""
    observations = np.asarray(observations)
    t = np.arange(len(observations)) * dt
    labels = ["rudder [deg]", "destination angle [deg]", "D_CPA / 100 [m]", "max-D_CPA angle [deg]"]
    scale = [1.0, 1.0, 100.0, 1.0]
    for k, (label, s) in enumerate(zip(labels, scale)):
        ax.plot(t, observations[:, k] / s, label=label)
    ax.set_xlabel("time [s]")
    ax.legend()
    ax.set_title("the four features along the episode")
    return ax
