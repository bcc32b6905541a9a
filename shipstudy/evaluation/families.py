"""Scenario families: a base scenario and seeded random variants of it (thesis §5.3, §5.4).

The thesis judges its agent on a handful of situations (fig. 5.5: reaching a destination,
overtaking and being overtaken, head-on, crossing from starboard) and on one long run along the
Rotterdam channel (fig. 5.6): :data:`THESIS_FAMILIES`. This study adds two (crossing from port,
and three encounters in turn): :data:`ADDED_FAMILIES`; :func:`split` sorts family names into
these groups, the thesis's first, for the tables and the reading of the claims. To
measure rates with confidence intervals, each situation here is a *family*: one YAML file in
``shipstudy/scenarios/`` holding a base scenario in the documented scenario format
(:mod:`shipstudy.sim.scenario`) and a ``variants`` list of seeded random changes to it::

    family: crossing-starboard              # the family's name (default: the file name)
    description: A ship crosses from starboard; own ship must give way (rules 15, 16).
    thesis: fig. 5.5 (d)                    # optional: the thesis figure it mirrors, or
                                            #   'added by this study: ...'
    expect: [crossing-give-way]             # optional: COLREGs type of each vessel at the start
    stages: {crossing ship: [0]}            # optional: named groups of vessels (figure moments)
    episode_fraction: 1.0                   # optional: share of the profile's episode count
    base:                                   # a scenario exactly as shipstudy.sim.scenario reads it
      agent: {position: [0, 0], heading: 0, speed: 9.26, destination: [0, 5000]}
      vessels: [{position: [1944, 3000], heading: 270, speed: 6.0}]
      max_steps: 1400
    variants:                               # applied in order, in the local frame [m, deg, m/s]
      - {ships: [0], turn: [-30, 30], pivot_s: 324}
      - {ships: [0], advance: [-250, 250]}
      - {rotate: [0, 360]}
    require: {dcpa_below: 500}              # optional: redraw until some ship is this close at CPA

Each variant entry draws **one** number uniformly from its ``[low, high]`` range and applies it
to every ship listed in ``ships`` (vessel indices, or ``agent``), so a group moves together:

==============  ==============================================================================
``turn``        add the number to the heading [deg, positive clockwise]
``speed``       set the speed to the number [m/s]
``advance``     move the ship the number of metres along her heading (negative: back)
``lateral``     move the ship the number of metres to her starboard (negative: to port)
``rotate``      turn the whole scene (every position, heading and destination) by the number of
                degrees about the own ship's start; no ``ships``; not with a ``channel``
==============  ==============================================================================

``turn`` and ``speed`` take an optional ``pivot_s``: the ship is then also moved so that she
still passes, at the same time, the point she would have reached ``pivot_s`` seconds after the
start, which keeps a designed meeting point while the crossing angle or speed varies. (A vessel
given a ``destination`` steers for it whatever ``turn`` did to her initial heading.)
``require: {dcpa_below: D}`` redraws a variant (from the same stream) until the smallest
straight-line closest approach between own ship and any vessel, at the start, is below ``D``
metres, so that every variant holds a risk of collision.

A family may instead be a list of fixed **cases** (real encounters,
:mod:`shipstudy.evaluation.real_encounters`)::

    family: solent-ais
    description: ...
    cases: [<scenario>, <scenario>, ...]    # each a scenario exactly as shipstudy.sim.scenario reads it

variant ``i`` is case ``i`` (the seed draws nothing), and a profile's ``n`` episodes sail the
first ``min(n, cases)`` of them.

Variant ``i`` of a family under seed ``s`` is drawn from its own stream
``numpy.random.default_rng([s, i, crc32(name)])``: the same for every run, whatever the number of
episodes asked for. A plain scenario file (no ``base``) is a family of one fixed scenario, so
every function here also takes single scenario files, and :func:`shipstudy.sim.scenario.load`
keeps reading those unchanged.
"""

from __future__ import annotations

import copy
import zlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from shipstudy import config, features, geo
from shipstudy.evaluation.colregs import ENCOUNTER_TYPES
from shipstudy.sim import scenario as sc
from shipstudy.sim.scenario import Scenario, ScenarioError, Vessel

OPS = ("turn", "speed", "advance", "lateral", "rotate")
"""The variant operations (see the module docstring)."""
_FAMILY_KEYS = {"family", "description", "thesis", "expect", "stages", "episode_fraction", "base",
                "variants", "require", "cases"}
MAX_DRAWS = 500
"""Most redraws of one variant before ``require`` is declared impossible."""


@dataclass
class Family:
    """A base scenario with its seeded variants (see the module docstring for the file format)."""

    name: str
    base: Scenario
    """The nominal scenario, in the local frame."""
    variants: list[dict] = field(default_factory=list)
    """Validated variant entries: ``{"op", "low", "high", "ships", "pivot_s"}``."""
    require_dcpa: float | None = None
    """Every variant has some ship closer than this at the straight-line CPA [m], or None."""
    description: str = ""
    thesis: str = ""
    expect: list[str] | None = None
    """COLREGs type of each vessel at the start (checked by the tests), or None."""
    stages: dict[str, list[int]] = field(default_factory=dict)
    """Named groups of vessel indices (the moments of the thesis's fig. 5.6)."""
    episode_fraction: float = 1.0
    """Share of a profile's episode count this family is evaluated on (long runs take fewer)."""
    source: str = "<dict>"
    cases: list[Scenario] = field(default_factory=list)
    """Fixed scenarios, variant ``i`` being case ``i`` (no base, no variants); empty for a drawn family."""

    def nominal(self) -> Scenario:
        """A copy of the base scenario, named ``NAME#nominal``."""
        out = _copy(self.base)
        out.name = f"{self.name}#nominal"
        return out

    def variant(self, index: int, seed: int = 0) -> Scenario:
        """Variant ``index`` under ``seed`` (the base itself when the family has no variants; case
        ``index`` of a family of cases)."""
        if self.cases:
            out = _copy(self.cases[index % len(self.cases)])
            out.extra = {**out.extra, "family": self.name, "variant": int(index), "case": out.name}
            out.name = f"{self.name}#{index}"
            return out
        if not self.variants:
            out = _copy(self.base)
            out.name = f"{self.name}#{index}"
            return out
        rng = np.random.default_rng([int(seed), int(index), zlib.crc32(self.name.encode())])
        for _ in range(MAX_DRAWS):
            out = _copy(self.base)
            for entry in self.variants:
                _apply(out, entry, float(rng.uniform(entry["low"], entry["high"])))
            if self.require_dcpa is None or initial_dcpa(out) < self.require_dcpa:
                out.name = f"{self.name}#{index}"
                out.extra = {**out.extra, "family": self.name, "variant": int(index), "seed": int(seed)}
                return out
        raise ScenarioError(f"{self.source}: no variant in {MAX_DRAWS} draws meets 'require': "
                            f"dcpa_below {self.require_dcpa:g}; widen it or narrow the variants")

    def sample(self, n: int, seed: int = 0) -> list[Scenario]:
        """Variants ``0 .. n-1`` under ``seed``."""
        return [self.variant(i, seed) for i in range(n)]

    def n_episodes(self, n: int) -> int:
        """Episodes this family gets out of a profile's ``n`` (at least one; a family of cases: each
        case once, at most ``n``)."""
        if self.cases:
            return max(1, min(len(self.cases), int(n)))
        return max(1, int(round(n * self.episode_fraction)))


def _copy(s: Scenario) -> Scenario:
    return copy.deepcopy(s)


def initial_dcpa(s: Scenario) -> float:
    """Smallest straight-line closest approach [m] between own ship and any vessel, from the start.

    The time of closest approach is limited to ``[0, inf)``; ``inf`` with no vessels.
    """
    best = np.inf
    for v in s.vessels:
        dcpa, tcpa = features.cpa(s.agent.position, s.agent.heading, s.agent.speed,
                                  v.position, v.heading, v.speed)
        if tcpa < 0:
            dcpa = np.hypot(*(v.position - s.agent.position))
        best = min(best, float(dcpa))
    return best


def _ships(s: Scenario, names: list) -> list[Vessel]:
    return [s.agent if k == "agent" else s.vessels[k] for k in names]


def _apply(s: Scenario, entry: dict, x: float) -> None:
    """Apply one variant entry with the drawn number ``x`` to the scenario, in place."""
    op = entry["op"]
    if op == "rotate":
        _rotate(s, x)
        return
    for ship in _ships(s, entry["ships"]):
        step = geo.heading_vector(ship.heading)
        if op == "advance":
            ship.position = ship.position + x * step
        elif op == "lateral":
            ship.position = ship.position + x * geo.heading_vector(ship.heading + 90.0)
        else:
            pivot_s = entry.get("pivot_s")
            pivot = None if pivot_s is None else ship.position + step * ship.speed * pivot_s
            if op == "turn":
                ship.heading = float(geo.wrap_heading(ship.heading + x))
            else:
                ship.speed = x
            if pivot is not None:
                ship.position = pivot - geo.heading_vector(ship.heading, ship.speed) * pivot_s


def _rotate(s: Scenario, angle_deg: float) -> None:
    """Turn the whole scene clockwise by ``angle_deg`` about the own ship's start, in place."""
    centre = s.agent.position.copy()
    a = np.radians(angle_deg)
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])  # clockwise in (x east, y north)

    def turn(p):
        return None if p is None else centre + rot.T @ (p - centre)

    for ship in [s.agent, *s.vessels]:
        ship.position = turn(ship.position)
        ship.destination = turn(ship.destination)
        ship.heading = float(geo.wrap_heading(ship.heading + angle_deg))


# --- reading family files -------------------------------------------------------------------

def _range(value, where: str, source: str) -> tuple[float, float]:
    ok = (isinstance(value, list) and len(value) == 2
          and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value))
    if not ok or value[0] > value[1]:
        raise ScenarioError(f"{source}: {where} must be a range [low, high] of numbers with "
                            f"low <= high, got {value!r}")
    return float(value[0]), float(value[1])


def _variant_entry(entry, i: int, base: Scenario, source: str) -> dict:
    """Validate one ``variants`` entry against the base scenario."""
    where = f"variants[{i}]"
    if not isinstance(entry, dict):
        raise ScenarioError(f"{source}: {where} must be a mapping, got {entry!r}")
    ops = [k for k in entry if k in OPS]
    unknown = set(entry) - set(OPS) - {"ships", "pivot_s"}
    if unknown or len(ops) != 1:
        raise ScenarioError(f"{source}: {where} needs exactly one of {', '.join(OPS)} plus 'ships' "
                            f"(and 'pivot_s' with turn or speed), got keys {sorted(entry)}")
    op = ops[0]
    low, high = _range(entry[op], f"{where}.{op}", source)
    out = {"op": op, "low": low, "high": high, "ships": []}
    if op == "rotate":
        if "ships" in entry or "pivot_s" in entry:
            raise ScenarioError(f"{source}: {where}: 'rotate' turns the whole scene; drop 'ships'")
        if base.channel is not None:
            raise ScenarioError(f"{source}: {where}: 'rotate' cannot be used with a 'channel'")
        return out
    ships = entry.get("ships")
    n = len(base.vessels)
    if (not isinstance(ships, list) or not ships
            or not all(s == "agent" or (isinstance(s, int) and not isinstance(s, bool) and 0 <= s < n)
                       for s in ships)):
        raise ScenarioError(f"{source}: {where}.ships must list 'agent' or vessel indices 0..{n - 1}, "
                            f"got {ships!r}")
    out["ships"] = list(ships)
    if "pivot_s" in entry:
        p = entry["pivot_s"]
        if op not in ("turn", "speed") or not isinstance(p, (int, float)) or isinstance(p, bool) or p < 0:
            raise ScenarioError(f"{source}: {where}.pivot_s must be a number >= 0 [s], with turn or "
                                f"speed only, got {p!r}")
        out["pivot_s"] = float(p)
    return out


def _optional_fields(obj: dict, base: Scenario, source: str) -> dict:
    """Validate the family's optional keys (expect, stages, episode_fraction, require)."""
    n = len(base.vessels)
    expect = obj.get("expect")
    if expect is not None and (not isinstance(expect, list) or len(expect) != n
                               or not all(e in ENCOUNTER_TYPES for e in expect)):
        raise ScenarioError(f"{source}: 'expect' must list one of {', '.join(ENCOUNTER_TYPES)} "
                            f"per vessel ({n}), got {expect!r}")
    stages = obj.get("stages", {})
    if not isinstance(stages, dict) or not all(
            isinstance(v, list) and v and all(isinstance(k, int) and 0 <= k < n for k in v)
            for v in stages.values()):
        raise ScenarioError(f"{source}: 'stages' must map names to lists of vessel indices 0..{n - 1}")
    fraction = obj.get("episode_fraction", 1.0)
    if not isinstance(fraction, (int, float)) or isinstance(fraction, bool) or not 0 < fraction <= 1:
        raise ScenarioError(f"{source}: 'episode_fraction' must be a number in (0, 1], got {fraction!r}")
    require = obj.get("require", {})
    if not isinstance(require, dict) or set(require) - {"dcpa_below"} or not all(
            isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0 for v in require.values()):
        raise ScenarioError(f"{source}: 'require' may only hold dcpa_below: METRES (> 0), got {require!r}")
    return {"expect": expect, "stages": {str(k): list(v) for k, v in stages.items()},
            "episode_fraction": float(fraction), "require_dcpa": require.get("dcpa_below")}


def parse(obj, source: str = "<dict>") -> Family:
    """A :class:`Family` from a family mapping, or from a plain scenario mapping (no ``base``).

    Raises:
        ScenarioError: naming ``source`` and the offending key.
    """
    if not isinstance(obj, dict):
        raise ScenarioError(f"{source}: a scenario or family file must be a mapping of keys, "
                            f"got {type(obj).__name__}")
    stem = Path(source).stem if source != "<dict>" else "scenario"
    if "cases" in obj:
        return _cases(obj, source, stem)
    if "base" not in obj:
        single = sc.parse(obj, source)
        return Family(single.name, single, description=single.extra.get("description", ""),
                      source=source)
    unknown = set(obj) - _FAMILY_KEYS
    if unknown:
        raise ScenarioError(f"{source}: unknown key {sorted(unknown)[0]!r} in a family file; allowed "
                            f"keys are {', '.join(sorted(_FAMILY_KEYS))}")
    base = sc.parse(obj["base"], f"{source} (base)")
    variants = obj.get("variants", [])
    if not isinstance(variants, list):
        raise ScenarioError(f"{source}: 'variants' must be a list, got {variants!r}")
    name = obj.get("family", stem)
    for key in ("family", "description", "thesis"):
        if key in obj and not isinstance(obj[key], str):
            raise ScenarioError(f"{source}: {key!r} must be a string, got {obj[key]!r}")
    base.name = name
    return Family(name, base, [_variant_entry(e, i, base, source) for i, e in enumerate(variants)],
                  description=obj.get("description", ""), thesis=obj.get("thesis", ""),
                  source=source, **_optional_fields(obj, base, source))


def _cases(obj: dict, source: str, stem: str) -> Family:
    """A family of fixed cases (see the module docstring)."""
    unknown = set(obj) - {"family", "description", "thesis", "cases"}
    if unknown:
        raise ScenarioError(f"{source}: a family of cases takes family, description, thesis and cases; "
                            f"drop {sorted(unknown)}")
    cases = obj["cases"]
    if not isinstance(cases, list) or not cases:
        raise ScenarioError(f"{source}: 'cases' must be a non-empty list of scenarios")
    for key in ("family", "description", "thesis"):
        if key in obj and not isinstance(obj[key], str):
            raise ScenarioError(f"{source}: {key!r} must be a string, got {obj[key]!r}")
    parsed = [sc.parse(c, f"{source} (cases[{i}])") for i, c in enumerate(cases)]
    name = obj.get("family", stem)
    return Family(name, parsed[0], description=obj.get("description", ""), thesis=obj.get("thesis", ""),
                  source=source, cases=parsed)


THESIS_FAMILIES = ("open-water", "overtaking", "overtaken", "head-on", "crossing-starboard",
                   "rotterdam")
"""The thesis's own situations, in its order: reaching the destination, overtaking, being
overtaken, head-on and crossing from starboard (§5.3.1, fig. 5.5 a-d; overtaking and being
overtaken share panel b), then the Rotterdam channel run (§5.3.2, fig. 5.6). Their ``thesis:``
field cites the figure."""
ADDED_FAMILIES = ("crossing-port", "multi-ship", "solent-ais")
"""Situations this study adds (their ``thesis:`` field starts with :data:`ADDED_MARK`): crossing
from port, own ship stand-on, three encounters in turn away from the channel, and real close-quarters
situations of the Solent's AIS recording, every other vessel replayed
(:mod:`shipstudy.evaluation.real_encounters`)."""
ADDED_MARK = "added by this study"
"""How the ``thesis:`` field of an added family begins."""
ORDER = THESIS_FAMILIES + ADDED_FAMILIES
"""Table order of the shipped families: the thesis's situations first, then the additions."""
SITUATIONS = {"thesis": "the thesis's situations", "added": "the study's additions",
              "other": "other scenario files"}
"""The groups :func:`split` sorts families into, in table order, with their names in prose."""


def names() -> list[str]:
    """Names of the families shipped in ``shipstudy/scenarios/``, in the order of :data:`ORDER`."""
    found = sorted(p.stem for p in config.SCENARIOS.glob("*.yaml"))
    return [n for n in ORDER if n in found] + [n for n in found if n not in ORDER]


def situation(name: str) -> str:
    """``"thesis"``, ``"added"`` or ``"other"`` (a family that is not shipped): a family's group."""
    return "thesis" if name in THESIS_FAMILIES else "added" if name in ADDED_FAMILIES else "other"


def split(family_names) -> dict[str, list[str]]:
    """The given family names by group (keys of :data:`SITUATIONS`, empty groups left out).

    Within a group the names follow :data:`ORDER` (other families keep the order given), and
    each name appears once.
    """
    given = list(dict.fromkeys(family_names))
    rank = {n: i for i, n in enumerate(ORDER)}
    given.sort(key=lambda n: rank.get(n, len(ORDER)))  # stable: others keep their order
    out = {g: [n for n in given if situation(n) == g] for g in SITUATIONS}
    return {g: v for g, v in out.items() if v}


def path_of(name_or_path) -> Path:
    """The YAML file of a family given by shipped name (``head-on``) or by path.

    Raises:
        ScenarioError: no such file or family.
    """
    path = Path(name_or_path)
    if not path.exists() and path.suffix == "" and (config.SCENARIOS / f"{path}.yaml").exists():
        path = config.SCENARIOS / f"{path}.yaml"
    if not path.exists():
        raise ScenarioError(f"{name_or_path}: no such scenario file or family (shipped families: "
                            f"{', '.join(names())})")
    return path


def _read(path: Path):
    try:
        return yaml.load(path.read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))  # libyaml when built
    except (yaml.YAMLError, UnicodeDecodeError) as err:
        reason = str(err).replace("\n", " ")
        raise ScenarioError(f"{path}: not valid YAML: {reason}") from None


def load(name_or_path) -> Family:
    """A family by shipped name (``head-on``), or from a family or scenario YAML file.

    Raises:
        ScenarioError: no such file or family, not YAML, or not in the documented format.
    """
    if isinstance(name_or_path, Family):
        return name_or_path
    if isinstance(name_or_path, dict):
        return parse(name_or_path)
    path = path_of(name_or_path)
    return parse(_read(path), str(path))


def files(name_or_path) -> list[Path]:
    """Every file the family given by name or path is made from: its YAML file first, then the maps and
    AIS recordings it names (:func:`shipstudy.sim.scenario.named_files`), so that an evaluation can
    record what it sailed (:mod:`shipstudy.evaluation.runner`)."""
    path = path_of(name_or_path)
    return [path] + sc.named_files(_read(path), str(path))


def names_land(name_or_path) -> bool:
    """Whether the family's scenarios put the OpenStreetMap coastline around them (``land: coastline``)."""
    def walk(x) -> bool:
        if isinstance(x, dict):
            return x.get("land") == "coastline" or any(walk(v) for v in x.values())
        return isinstance(x, list) and any(walk(v) for v in x)

    return walk(_read(path_of(name_or_path)))


def summary(family_names: list[str] | None = None):
    """A table (pandas DataFrame) of families: group (:func:`situation`), description, thesis figure,
    ships, episodes share."""
    import pandas as pd

    rows = []
    for n in family_names or names():
        f = load(n)
        rows.append({"family": f.name, "situations": situation(f.name),
                     "description": f.description, "thesis": f.thesis,
                     "vessels": len(f.base.vessels), "channel": f.base.channel is not None,
                     "variant ops": len(f.variants), "episode share": f.episode_fraction})
    return pd.DataFrame(rows).set_index("family")
