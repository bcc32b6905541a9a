"""The synthetic navigation school: runs sailed in lockstep, graded, written (thesis §3.1.1-§3.1.2).

:func:`generate` draws the school from one seed:

1. the runs' exercises (:func:`shipstudy.school.traffic.sample_plan`, one random stream per run);
2. the students (about one run in ten is a student's second run) and their skills;
3. all runs sailed together, one second per step, as one batch :class:`~shipstudy.sim.world.World`
   (``B`` = runs), the students deciding as a batch (:class:`~shipstudy.school.students.Helm`);
   a run ends when its own ship crosses the destination's line across the channel;
4. the teachers' grades (:mod:`shipstudy.school.teachers`);
5. per run the folder ``run_NNN/`` with ``ShipDynamics.csv``, ``Traffic.csv`` and ``Log.csv``
   (:mod:`shipstudy.school.writer`), and ``school.json`` at the top: the parameters and version
   that made the folder (the loader ignores files at the top of a dataset folder).

:func:`load_or_build` is the stage (the study's one contract, :mod:`shipstudy.artifacts`): it
generates the profile's dataset when it is missing or was made with other parameters or other
code, and never touches a folder without ``school.json`` (a user's real logs, used as they are).
:func:`ensure_dataset` is its short form for the many callers that need only the folder.
"""

from __future__ import annotations

import json
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from shipstudy import artifacts, config
from shipstudy.errors import InputError
from shipstudy.progress import progress_bar
from shipstudy.school import students, teachers, traffic, writer
from shipstudy.school.route import Route, eurogeul
from shipstudy.sim import dynamics, routes, world as W

GENERATOR_VERSION = "1"
"""Version of the dataset's layout (the files and their columns)."""
MANIFEST = "school.json"
"""File at the top of a generated dataset recording what made it."""
REPEAT_SHARE = 0.1
"""Share of the runs sailed by a student's second attempt."""
QUALITY_BETA = (1.6, 2.4)
"""Beta-distribution parameters of the students' quality in [0, 1]."""
LEARNING = 0.08
"""Quality a student gains for a second run."""
MAX_TIME_FACTOR = 1.6
"""A run is cut after this many times its straight-line sailing time."""


@dataclass
class Recording:
    """The runs sailed in lockstep, one row per second. ``T`` steps, ``B`` runs, ``n`` ship slots."""

    own_pos: np.ndarray
    """``(T, B, 2)`` [m]."""
    own_heading: np.ndarray
    """``(T, B)`` [deg]."""
    own_rudder: np.ndarray
    """``(T, B)`` [deg], the rudder held over the second ending at each row (0 at row 0)."""
    others_pos: np.ndarray
    """``(T, B, n, 2)`` [m]."""
    others_heading: np.ndarray
    """``(T, B, n)`` [deg]."""
    last: np.ndarray
    """``(B,)`` index of each run's last row."""
    finished: np.ndarray
    """``(B,)`` whether the run reached its destination line (else it was cut)."""


def initial_world(plans: list[traffic.RunPlan], route: Route | None = None) -> W.World:
    """One batch world of all runs, the other ships padded to the largest count; with ``route``,
    each own ship sails the channel's centreline route to its destination (:mod:`shipstudy.sim.routes`)."""
    n = max((len(p.kinds) for p in plans), default=0)
    B = len(plans)
    pos, heading, speed = np.zeros((B, n, 2)), np.zeros((B, n)), np.zeros((B, n))
    valid = np.zeros((B, n), bool)
    for b, p in enumerate(plans):
        k = len(p.kinds)
        pos[b, :k], heading[b, :k], speed[b, :k], valid[b, :k] = p.pos, p.heading, p.speed, True
    waypoints = None
    if route is not None:
        legs = [routes.centreline_route(route.west, route.east, p.own_pos, p.destination) for p in plans]
        waypoints = np.full((B, max(len(w) for w in legs), 2), np.nan)
        for b, w in enumerate(legs):
            waypoints[b, : len(w)] = w
    return W.make_world(np.array([p.own_pos for p in plans]), [p.own_heading for p in plans],
                        dynamics.OWN_SPEED, np.array([p.destination for p in plans]),
                        others_pos=pos, others_heading=heading, others_speed=speed, valid=valid,
                        route=waypoints)


def simulate(plans: list[traffic.RunPlan], skills: students.SkillArrays, route: Route,
             rng: np.random.Generator, max_steps: int, progress: bool = True,
             navigation: str = routes.DEFAULT) -> Recording:
    """Sail all runs together until every one has crossed its destination line or ``max_steps``.

    Args:
        plans: the runs' exercises ``(B)``; skills: their students' skills ``(B,)``.
        route: the channel; rng: the decisions' random stream.
        max_steps: longest run [s].
        progress: show a tqdm bar.
        navigation: what the students perceive (:mod:`shipstudy.sim.routes`): the centreline
            route's active waypoint, the channel's edge (the chart's polygon) in their D_CPA traces.
    """
    nav = routes.navigation(navigation)
    world = initial_world(plans, route if nav.routes else None)
    B = world.batch_size
    finish = np.array([p.finish_along for p in plans])
    helm = students.Helm(skills, rng, route.lane(), world.own_rudder, route.polygon if nav.channel_edges else None)
    rows = {k: [] for k in ("own_pos", "own_heading", "own_rudder", "others_pos", "others_heading")}
    last = np.full(B, max_steps)
    done = np.zeros(B, bool)
    bar = progress_bar(total=max_steps, desc="sailing", unit="s", progress=progress, leave=False)
    for t in range(max_steps + 1):
        for k in rows:
            rows[k].append(getattr(world, k))
        ended = ~done & ((route.coordinates(world.own_pos)[0] >= finish) | W.arrived(world))
        last[ended], done = t, done | ended
        if done.all() or t == max_steps:
            break
        world = W.step(world, helm.step(t, world, np.flatnonzero(~done)))
        bar.update(1)
    bar.close()
    return Recording(**{k: np.stack(v) for k, v in rows.items()}, last=last, finished=done)


def plan_students(rng: np.random.Generator, n_runs: int) -> tuple[list[str], list[students.Skill]]:
    """Student id and skill of each run: most students sail once, some twice (a little better)."""
    n_repeat = int(round(REPEAT_SHARE * n_runs)) if n_runs > 2 else 0
    n_students = n_runs - n_repeat
    quality = rng.beta(*QUALITY_BETA, n_students)
    who = np.concatenate([np.arange(n_students), rng.choice(n_students, n_repeat, replace=False)])
    who = who[rng.permutation(n_runs)]
    seen: set[int] = set()
    ids, skills = [], []
    for s in who.tolist():
        q = quality[s] + (LEARNING if s in seen else 0.0)
        seen.add(s)
        ids.append(f"S{s + 1:03d}")
        skills.append(students.sample_skill(rng, q))
    return ids, skills


def code_fingerprint() -> str:
    """Fingerprint of the generator's code: this module and every module it imports, transitively.

    :func:`shipstudy.artifacts.source_fingerprint` of this module (the maps it reads included),
    read from the package this file belongs to. It is part of a dataset's parameters, so a
    school generated by other code (an edited student model, traffic plan or ship model) is
    stale and made again, without anyone having to remember to bump a version; an edit that
    changes no file costs one regeneration and no rebuild of the demonstrations, which key on the
    files' own fingerprint (:func:`shipstudy.demos.dataset_fingerprint.fingerprint`), unless the edited module
    is also part of their code (``states.py``, ``features.py``).
    """
    return artifacts.source_fingerprint(__name__, root=Path(__file__).resolve().parent.parent)


def _params(n_runs: int, seed: int, route_length_m: float | None, max_steps: int | None,
            navigation: str) -> dict:
    return {"generator": "shipstudy.school", "version": GENERATOR_VERSION, "code": code_fingerprint(),
            "n_runs": int(n_runs), "seed": int(seed), "route_length_m": route_length_m,
            "max_steps": max_steps, "navigation": routes.navigation(navigation).name}


def _clear(out_dir: Path) -> None:
    """Remove an earlier generated school from ``out_dir``; refuse to touch anything else."""
    manifest = out_dir / MANIFEST
    if manifest.exists():
        for run_id in json.loads(manifest.read_text()).get("runs", []):
            shutil.rmtree(out_dir / run_id, ignore_errors=True)
        manifest.unlink()
    others = [p.name for p in out_dir.iterdir()] if out_dir.exists() else []
    if others:
        raise InputError(f"{out_dir}: the folder holds files not written by the school generator "
                         f"({', '.join(sorted(others)[:3])}...); give an empty or new folder")


def _write_runs(out_dir: Path, rec: Recording, plans, run_ids, student_ids, grades,
                progress: bool) -> dict:
    """Write every run's three files; the row counts."""
    rows = {"dynamics": 0, "traffic": 0}
    for b, run_id in enumerate(progress_bar(run_ids, desc="writing runs", progress=progress, leave=False)):
        folder = out_dir / run_id
        folder.mkdir(parents=True, exist_ok=True)
        end = int(rec.last[b]) + 1
        k = len(plans[b].kinds)
        writer.write_dynamics(folder / "ShipDynamics.csv", rec.own_pos[:end, b],
                              rec.own_heading[:end, b], rec.own_rudder[:end, b])
        writer.write_traffic(folder / "Traffic.csv", rec.others_pos[:end, b, :k],
                             rec.others_heading[:end, b, :k], plans[b].vessel_ids)
        writer.write_log(folder / "Log.csv", run_id, student_ids[b], grades[b])
        rows["dynamics"] += end
        rows["traffic"] += end * k
    return rows


def generate(out_dir: Path | str, n_runs: int = 135, seed: int = 0, progress: bool = True,
             route_length_m: float | None = None, max_steps: int | None = None,
             navigation: str = routes.DEFAULT) -> dict:
    """Generate the synthetic navigation school into ``out_dir``.

    Args:
        out_dir: dataset folder; created if missing. An earlier generated school there is
            replaced; a folder holding anything else is refused.
        n_runs: number of runs (thesis: 135).
        seed: the school's seed; the same seed gives identical files.
        progress: show tqdm bars.
        route_length_m: own-ship route length [m] (default: the whole channel section, ~41 km);
            a short route makes a small, fast school (tests).
        max_steps: cut runs after this many seconds (default: 1.6 x the straight sailing time).
        navigation: what the students perceive (:func:`simulate`).

    Returns:
        The summary (also recorded in ``school.json``): runs, students, rows, run lengths,
        grades, collisions.

    Raises:
        InputError: ``out_dir`` holds files the generator did not write.
    """
    out_dir = Path(out_dir)
    route = eurogeul()
    longest_route = route.length - traffic.START_ALONG_M[1] - traffic.END_MARGIN_M
    if route_length_m is not None and not 500.0 < route_length_m <= longest_route:
        raise InputError(f"route length {route_length_m:g} m is outside (500, {longest_route:.0f}] m, "
                         "the own ship's route within the channel section")
    if max_steps is not None and max_steps < 1:
        raise InputError(f"max_steps must be at least 1, got {max_steps}")
    _clear(out_dir)
    ss_plans, ss_students, ss_helm, ss_teachers = np.random.SeedSequence(seed).spawn(4)
    plans = [traffic.sample_plan(np.random.default_rng(s), route, route_length_m)
             for s in ss_plans.spawn(n_runs)]
    student_ids, skills = plan_students(np.random.default_rng(ss_students), n_runs)
    longest = max(p.finish_along - route.coordinates(p.own_pos)[0] for p in plans)
    limit = max_steps or int(np.ceil(MAX_TIME_FACTOR * longest / dynamics.OWN_SPEED))
    rec = simulate(plans, students.SkillArrays.of(skills), route, np.random.default_rng(ss_helm), limit,
                   progress, navigation)
    metrics = [teachers.run_metrics(rec.own_pos[: rec.last[b] + 1, b], rec.own_rudder[: rec.last[b] + 1, b],
                             rec.others_pos[: rec.last[b] + 1, b, : len(p.kinds)], route.polygon)
               for b, p in enumerate(plans)]
    rng_t = np.random.default_rng(ss_teachers)
    grades = teachers.grades(np.array([teachers.mark(m) for m in metrics]), teachers.sample_teachers(rng_t), rng_t)
    run_ids = [f"run_{i + 1:03d}" for i in range(n_runs)]
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = _write_runs(out_dir, rec, plans, run_ids, student_ids, grades, progress)
    summary = _summary(rec, rows, student_ids, grades, metrics)
    manifest = {"params": _params(n_runs, seed, route_length_m, max_steps, navigation), "runs": run_ids,
                "summary": summary}
    (out_dir / MANIFEST).write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    return {**summary, "out_dir": str(out_dir)}


def _summary(rec: Recording, rows: dict, student_ids, grades, metrics) -> dict:
    """Counts of a generated school."""
    length = rec.last.astype(float)
    mean_grade = grades.mean(axis=1)
    return {
        "n_runs": len(student_ids), "n_students": len(set(student_ids)),
        "rows_dynamics": rows["dynamics"], "rows_traffic": rows["traffic"],
        "length_s": {"mean": round(float(length.mean()), 1), "min": int(length.min()),
                     "max": int(length.max())},
        "runs_not_finished": int((~rec.finished).sum()),
        "grade_mean": round(float(mean_grade.mean()), 2),
        "share_mean_grade_ge_7": round(float((mean_grade >= 7.0).mean()), 3),
        "runs_with_collision": int(sum(m.collisions > 0 for m in metrics)),
        "min_distance_m_median": round(float(np.median([m.min_distance_m for m in metrics])), 1),
    }


def summary_text(summary: dict) -> str:
    """A few lines describing a generated school."""
    s = summary
    folder = config.shown_path(s["out_dir"]) if s.get("out_dir") else ""
    return (f"{s['n_runs']} runs by {s['n_students']} students in {folder}\n"
            f"rows: {s['rows_dynamics']} ShipDynamics, {s['rows_traffic']} Traffic; run length "
            f"{s['length_s']['mean']:.0f} s (min {s['length_s']['min']}, max {s['length_s']['max']})\n"
            f"mean grade {s['grade_mean']:.2f}; {100 * s['share_mean_grade_ge_7']:.0f} % of runs at "
            f"mean grade >= 7; {s['runs_with_collision']} runs with a collision; median closest "
            f"approach {s['min_distance_m_median']:.0f} m")


def load_or_build(prof: config.Profile | None = None, out_dir: Path | str | None = None,
                  progress: bool = True) -> tuple[dict, dict]:
    """The profile's school, generated if missing or stale; a user's folder is used as it is.

    The stage contract of the study (:mod:`shipstudy.artifacts`): the school's artifact is the
    folder of CSV runs, not arrays, so ``arrays`` is empty and the record says where it is.

    Args:
        prof: run profile (default ``$PROFILE``): ``n_runs`` and ``seed``.
        out_dir: dataset folder (default :func:`shipstudy.config.raw_dir`, which follows
            ``$SHIPSTUDY_RAW``).
        progress: show tqdm bars while generating.

    Returns:
        ``({}, record)``: ``record["params"]`` the parameters in ``school.json`` (the generator's
        version and code fingerprint, :func:`code_fingerprint`, included; ``{}`` for a user's
        folder), ``record["meta"]`` the ``path`` of the folder, whether it is ``synthetic``
        (made by this generator) and the school's ``summary`` (``None`` for a user's folder). A folder with runs but
        no ``school.json`` is somebody's real data and is returned untouched; one whose
        ``school.json`` holds other parameters, layout version or code is regenerated.
    """
    prof = prof or config.profile()
    out_dir = Path(out_dir) if out_dir is not None else config.raw_dir(prof)
    manifest = out_dir / MANIFEST
    if out_dir.is_dir() and any(out_dir.iterdir()) and not manifest.exists():
        return {}, {"params": {}, "meta": {"path": str(out_dir), "synthetic": False, "summary": None}}
    want = _params(prof.n_runs, prof.seed, None, None, prof.navigation)
    if not (manifest.exists() and json.loads(manifest.read_text()).get("params") == want):
        why = "stale (made with other parameters or code)" if manifest.exists() else "missing"
        print(f"generating the navigation school in {config.shown_path(out_dir)}: dataset {why}")
        print(summary_text(generate(out_dir, prof.n_runs, prof.seed, progress, navigation=prof.navigation)))
    written = json.loads(manifest.read_text())
    return {}, {"params": written["params"],
                "meta": {"path": str(out_dir), "synthetic": True, "summary": written.get("summary")}}


def ensure_dataset(prof: config.Profile | None = None, out_dir: Path | str | None = None,
                   progress: bool = True) -> Path:
    """The folder of :func:`load_or_build`'s school (generated first if missing or stale)."""
    return Path(load_or_build(prof, out_dir, progress)[1]["meta"]["path"])
