"""The one helper that saves every figure: its naming scheme, where it writes, at what resolution."""

from __future__ import annotations

import json
import re
from collections import Counter
from pathlib import Path

import matplotlib.image as mpimg
import matplotlib.pyplot as plt
import pytest
from matplotlib.patches import Rectangle

from shipstudy import config, plotting

GOOD = ["fig00-nomoto-step-response.png", "fig01-run-on-map-thesis-fig-3.1.png",
        "fig04-reward-matrix-ground-truth-thesis-fig-5.4.png", "fig06-rotterdam-run-thesis-fig-5.6.png",
        "fig03-state-coverage-map.png", "fig12-a2-b.png"]
BAD = ["fig5.4-reward-matrix-alger.png",  # the notebook's number comes first, two digits
       "fig4-grades.png", "fig004-grades.png", "figure04-grades.png",
       "fig04-Reward-Matrix.png", "fig04_reward_matrix.png", "fig04-reward matrix.png",
       "fig04-.png", "fig04-reward-.png", "fig04--reward.png",
       "fig04-reward.jpg", "fig04-reward.png.png", "fig04-reward", "figures/fig04-reward.png",
       "fig04-reward-thesis-fig-5.png", "fig04-reward-thesis-fig-5.4-alger.png",
       "fig04-thesis-fig-5.4.png", "fig04-reward-thesis-fig.png"]


@pytest.mark.parametrize("name", GOOD)
def test_names_that_follow_the_scheme(name):
    assert plotting.check_figure_name(name) == name


@pytest.mark.parametrize("name", BAD)
def test_names_that_break_the_scheme_are_refused(name):
    with pytest.raises(ValueError, match="figNN-what-it-shows"):
        plotting.check_figure_name(name)


def test_no_two_figures_of_the_notebooks_share_a_file():
    saved = Counter()
    for notebook in sorted((config.ROOT / "notebooks").glob("[0-9][0-9]-*.ipynb")):
        for cell in json.loads(notebook.read_text(encoding="utf-8"))["cells"]:
            if cell["cell_type"] == "code":
                saved.update(re.findall(r"save_figure\([^,]+,\s*f?\"([^\"]+)\"", "".join(cell["source"])))
    assert len(saved) > 10, "the scan found too few figures to be reading the notebooks"
    assert [name for name, n in saved.items() if n > 1] == [], "one file written by two figures: the first is lost"


def test_the_committed_figures_follow_the_scheme():
    names = sorted(p.name for p in (config.ROOT / "figures").glob("*.png"))
    assert names, "no committed figures found"
    assert [n for n in names if not plotting.FIGURE_NAME.fullmatch(n)] == []


def _filled_figure():
    """A 2 x 1 inch figure whose one patch covers it edge to edge, so its tight box is the figure."""
    fig = plt.figure(figsize=(2, 1), dpi=50)  # drawn at 50 dpi: the saved file must not care
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_axis_off()
    ax.add_patch(Rectangle((0, 0), 1, 1, transform=ax.transAxes, color="tab:blue"))
    return fig


@pytest.mark.parametrize("profile, folder", [("quick", "quick"), ("full", "")])
def test_save_figure_writes_where_the_profile_says(tmp_path, monkeypatch, profile, folder):
    monkeypatch.setattr(config, "FIGURES", tmp_path / "figures")
    fig = _filled_figure()
    path = plotting.save_figure(fig, "fig99-test-figure-thesis-fig-1.2.png", config.profile(profile))
    assert path == tmp_path / "figures" / folder / "fig99-test-figure-thesis-fig-1.2.png"
    assert path.is_file() and plt.fignum_exists(fig.number)  # written, and left open for the notebook
    # Tight box = the figure plus matplotlib's 0.1 inch pad on each side: 2.2 x 1.2 inch at 100 dpi.
    height, width = mpimg.imread(path).shape[:2]
    assert plotting.DPI == 100 and (width, height) == (220, 120)
    plt.close(fig)


def test_a_bad_name_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.setattr(config, "FIGURES", tmp_path / "figures")
    fig = _filled_figure()
    with pytest.raises(ValueError, match="fig5.4-reward-matrix-alger.png"):
        plotting.save_figure(fig, "fig5.4-reward-matrix-alger.png", config.profile("quick"))
    assert not any(Path(tmp_path).rglob("*.png"))
    plt.close(fig)


def test_new_axes_draws_at_the_study_resolution():
    fig, ax = plotting.new_axes(figsize=(3, 2))
    assert fig.dpi == plotting.DPI and tuple(fig.get_size_inches()) == (3, 2)
    assert plotting.new_axes(ax) == (fig, ax)
    plt.close(fig)
