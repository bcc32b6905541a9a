"""Paths and run profiles: the one place that says where the study's files live and how big a run is.

Data flows one way (HOUSE_STYLE): ``data/raw`` (the school's CSV logs, never edited) ->
``data/interim`` (demonstrations, transition matrix) -> ``data/processed`` (rewards, agents,
evaluation records). Figures go to ``figures/``.

The profile is read from the environment variable ``PROFILE``: ``full`` (default, thesis scale)
or ``quick`` (a small, fast run for CI). ``SHIPSTUDY_DATA`` overrides the data folder and
``SHIPSTUDY_RAW`` points the study at another dataset of the same CSV form.

The real data the study runs on (the Dutch North Sea chart, the Solent AIS recording) is shipped
in the repository under ``data/charts/`` and ``data/ais/``, each with its origin and terms in an
``ORIGIN.md`` beside it; ``SHIPSTUDY_REAL_DATA`` points the study at another folder of the same
layout.
"""

from __future__ import annotations

import os
from dataclasses import asdict, dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
"""The repository root (the folder holding ``shipstudy/``)."""
DATA = Path(os.environ.get("SHIPSTUDY_DATA", ROOT / "data"))
RAW = Path(os.environ.get("SHIPSTUDY_RAW", DATA / "raw"))
INTERIM = DATA / "interim"
PROCESSED = DATA / "processed"
FIGURES = Path(os.environ.get("SHIPSTUDY_FIGURES", ROOT / "figures"))
REAL_DATA = Path(os.environ.get("SHIPSTUDY_REAL_DATA", ROOT / "data"))
"""The real data the study runs on (``charts/``, ``ais/``), shipped in the repository with its
origin and terms; a relative AIS path in a scenario is read under it."""
CHART = REAL_DATA / "charts" / "nl_northsea_shipping_areas_2021.geojson"
"""The Dutch North Sea shipping-areas chart (GeoJSON, lon/lat; ``data/charts/ORIGIN.md``)."""
SOLENT_AIS = REAL_DATA / "ais" / "SolentAIS_20160112_130211.csv"
"""The Solent AIS recording of 2016-01-12 (``data/ais/ORIGIN.md``): AIS data from the Stone Soup
project demos."""
PACKAGE = Path(__file__).resolve().parent
"""The package folder (``shipstudy/``)."""
SCENARIOS = PACKAGE / "scenarios"
"""Scenario YAML files shipped with the package."""
MAPS = PACKAGE / "maps"
"""Map files (channel polygons) shipped with the package."""


@dataclass(frozen=True)
class Profile:
    """Sizes of one run of the study. Each stage reads the fields it needs."""

    name: str
    """Profile name, ``full`` or ``quick``."""
    seed: int = 0
    """Master seed of the study; each stage derives its own from it."""
    n_runs: int = 135
    """Number of runs in the synthetic navigation school."""
    grade_threshold: float = 7.0
    """Runs whose mean teacher grade is at least this are the experts."""
    trajectory_length: int = 100
    """Samples per demonstration trajectory."""
    n_transition_samples: int = 20_000_000
    """Random one-second simulator steps used to estimate P[s, a, s']."""
    irl_epochs: int = 200
    """Deep MaxEnt IRL epochs."""
    irl_horizon: int = 100
    """Horizon of the expected state visitation frequencies [steps]."""
    irl_seeds: int = 3
    """Seeds of the network's initial weights fitted for every configuration of the reward ablation."""
    manoeuvre_stride_s: int = 20
    """Seconds between two decisions of a kept run read as manoeuvres (:mod:`shipstudy.manoeuvres`)."""
    deep_trajectory_epochs: int = 10
    """Passes over the training decisions of a deep trajectory fit (:mod:`shipstudy.irl.manoeuvre_reward`)."""
    mlirl_iterations: int = 40
    """Iterations of ML-IRL (:mod:`shipstudy.agents.mlirl`)."""
    mlirl_episodes: int = 128
    """Situations sailed per ML-IRL iteration."""
    mlirl_updates: int = 1000
    """Soft-Q gradient steps per ML-IRL iteration."""
    visitation_situations: int = 64
    """Held-out situations the D_CPA visitation criterion sails from (:mod:`shipstudy.agents.visitation`)."""
    dqn_steps: int = 600_000
    """Environment steps of DQN training (all parallel environments together)."""
    dqn_validations: int = 6
    """Validations of the greedy policy during a DQN's training; the best network is kept."""
    dqn_validation_episodes: int = 128
    """Episodes per validation of a DQN (drawn like its training episodes, from other seeds)."""
    dqn_eval_episodes: int = 200
    """Held-out encounters per family (open water, one ship) a DQN is scored on after training."""
    dqn_replicates: int = 3
    """Trainings (on different seeds) of each replicated ship DQN (``irl-dqn``, ``irl-dqn-thesis``)."""
    channel_share: float = 0.7
    """Share of a ship DQN's training episodes that are channel situations (when the school exists).
    0.7 was chosen over 0.3 and 0.5 on episode outcomes alone: ``irl-dqn`` trained three times at each
    share, sailed on the held-out runs' channel situations (2-5 km and 15-30 km legs), where 0.7 did best
    and least spread (README row 30); :class:`shipstudy.agents.task.ShipTask`'s own default is unused
    by the study (:func:`shipstudy.agents.task.ship_task` passes this one)."""
    eval_episodes: int = 50
    """Episodes per scenario family in the evaluation."""
    navigation: str = "channel"
    """What every ship's features are measured against, students, demonstrations, agents and
    evaluation alike (:data:`shipstudy.sim.routes.NAVIGATIONS`): ``"channel"`` (routes and the
    channel's edge in the D_CPA trace), ``"routes"``, or ``"thesis"`` (the thesis's features)."""
    reward_selection: str | None = None
    """The profile whose reward selection (:func:`shipstudy.irl.sweep.selected_settings`) the learned
    agents use; None: this profile's own. A navigation variant (:func:`navigation_variant`) takes
    its base profile's, so that the comparison of navigations holds the reward's settings fixed."""

    def to_dict(self) -> dict:
        return asdict(self)


PROFILES = {
    "full": Profile(name="full"),
    "quick": Profile(
        name="quick",
        n_runs=24,
        n_transition_samples=1_000_000,
        irl_epochs=60,
        dqn_steps=10_000,
        dqn_validations=3,
        dqn_validation_episodes=8,
        dqn_eval_episodes=10,
        irl_seeds=1,
        manoeuvre_stride_s=60,
        deep_trajectory_epochs=4,
        mlirl_iterations=6,
        mlirl_episodes=32,
        mlirl_updates=100,
        visitation_situations=8,
        dqn_replicates=2,
        eval_episodes=4,
    ),
}


def profile(name: str | None = None) -> Profile:
    """The run profile named, or the one in ``$PROFILE`` (default ``full``)."""
    name = name or os.environ.get("PROFILE", "full")
    try:
        return PROFILES[name]
    except KeyError:
        raise ValueError(f"unknown PROFILE {name!r}: choose one of {sorted(PROFILES)}") from None


NAVIGATION_TAG = "-nav-"
"""Joins a profile's name and a navigation in the name of its navigation variant (:func:`navigation_variant`)."""


def navigation_variant(prof: Profile, navigation: str) -> Profile:
    """``prof`` under another ``navigation``: its own data folders (``NAME-nav-NAVIGATION``), the
    reward settings selected under ``prof`` (``reward_selection``); ``prof`` itself when it is
    already under ``navigation``."""
    from dataclasses import replace

    if navigation == prof.navigation:
        return prof
    return replace(prof, name=f"{prof.name}{NAVIGATION_TAG}{navigation}", navigation=navigation,
                   reward_selection=prof.reward_selection or prof.name)


def variant_paths(path: Path) -> list[Path]:
    """The same artifact file in the data folders of the other profiles of its navigation family (the
    base profile's ``NAME`` and its variants' ``NAME-nav-*``, beside the folder of ``path``): where an
    artifact whose inputs do not change with the navigation may already have been made
    (:func:`shipstudy.artifacts.load_or_build` reuses one made with the same parameters and code)."""
    path = Path(path)
    folder = path.parent
    base = folder.name.split(NAVIGATION_TAG)[0]
    if not folder.parent.is_dir():
        return []
    return sorted(f / path.name for f in folder.parent.iterdir()
                  if f != folder and f.is_dir() and (f.name == base or f.name.startswith(base + NAVIGATION_TAG)))


def shown_path(path: Path | str) -> str:
    """``path`` as the study prints it: relative to the repository root (:data:`ROOT`) when inside it
    (``data/raw/school-full``), so that a printed line, and a committed notebook's output, names no
    folder of the machine that ran it; any other path as it is."""
    path = Path(path)
    try:
        return path.resolve().relative_to(ROOT).as_posix()
    except ValueError:
        return str(path)


def raw_dir(prof: Profile | None = None) -> Path:
    """Folder of the school's CSV logs: ``$SHIPSTUDY_RAW`` if set, else ``data/raw/school-PROFILE``."""
    prof = prof or profile()
    if "SHIPSTUDY_RAW" in os.environ:
        return Path(os.environ["SHIPSTUDY_RAW"])
    return DATA / "raw" / f"school-{prof.name}"


def interim_path(name: str, prof: Profile | None = None) -> Path:
    """Path of an interim artifact (demonstrations, transitions): ``data/interim/PROFILE/name``."""
    prof = prof or profile()
    return INTERIM / prof.name / name


def processed_path(name: str, prof: Profile | None = None) -> Path:
    """Path of a processed artifact (rewards, agents, evaluations): ``data/processed/PROFILE/name``."""
    prof = prof or profile()
    return PROCESSED / prof.name / name


def figure_path(name: str, prof: Profile | None = None) -> Path:
    """Where a figure is saved: ``figures/name`` for the full profile, ``figures/PROFILE/name`` else.

    The committed figures come from the full run; other profiles never overwrite them.
    """
    prof = prof or profile()
    folder = FIGURES if prof.name == "full" else FIGURES / prof.name
    folder.mkdir(parents=True, exist_ok=True)
    return folder / name
