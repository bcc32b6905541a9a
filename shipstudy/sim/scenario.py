"""Scenarios as data: YAML files (or dicts) saying where ships start, where they go and how fast.

Simple Ship Sim, the thesis's simulator, set its scenarios by YAML configuration files too (thesis
§3.2.1); this format is the study's own.

A scenario in the local frame (metres, x east, y north; headings in degrees clockwise from north)::

    name: crossing-from-starboard          # optional
    frame: local                           # or latlon: positions are then [lat, lon]
    centre: [lat, lon]                     # optional: the local frame's centre (see below)
    agent:   {position: [x, y], heading: 0, speed: 9.26, destination: [x, y], rudder: 0}
    vessels: [{position: [x, y], heading: 270, speed: 6.0, destination: [x, y]}]  # destination optional
    channel: [[x, y], ...]                 # optional polygon; or {map: eurogeul}
    land: coastline                        # optional: where own ship runs aground (see below)
    max_steps: 3000

``rudder`` (agent) and ``destination`` (vessels) are optional; a vessel with a destination
steers straight at it (its heading may then be left out).

**Frames.** Positions are turned into a local transverse Mercator frame (:class:`shipstudy.geo.Frame`):
the one centred on ``centre`` when given; else, for ``frame: local``, the study's frame (off
Rotterdam: local coordinates are in it), and for ``frame: latlon`` the frame centred on the
agent's start (rounded to 0.01 deg), so that a scenario in the Solent or the Baltic is drawn where
the grid is true. In ``frame: latlon`` headings and courses are **true** and are turned into the
frame's grid (the meridian convergence, :meth:`shipstudy.geo.Frame.grid_heading`); maps are
projected into the same frame.

**Replayed vessels.** A vessel may follow a recorded AIS track instead of a straight line::

    vessels: [{track: {ais: FILE, mmsi: 235013375, start: 1200}}]

moved along the recording of ``mmsi`` in ``FILE`` (:mod:`shipstudy.sim.ais`; a relative path is
read beside the scenario file, else under the repository's real-data folder ``data/``,
:data:`shipstudy.config.REAL_DATA`), from ``start`` seconds after the recording's first report;
its position, course and speed at every second are the recorded ones (position, heading and speed
are then left out). The recording must cover the scenario's
``max_steps`` seconds from ``start``.

**Land.** ``land: coastline`` puts the OpenStreetMap coastline around the scenario (over the area
own ship can reach in ``max_steps`` seconds at her speed); ``land: [[[x, y], ...], ...]`` gives
land polygons of the scenario's frame instead (positions as the frame reads them, ``[lat, lon]``
in ``frame: latlon``). Own ship on land has run aground: the episode ends, counted apart
(``grounded``), as a collision does (:mod:`shipstudy.sim.land`). Without ``land:`` there is none.

The agent may sail a **route**::

    agent: {position: [x, y], heading: 82, speed: 9.26, route: [[x, y], ..., [x, y]]}
    agent: {position: [x, y], heading: 82, speed: 9.26, destination: [x, y], route: {map: eurogeul}}

a list of waypoints whose last one is the destination (``destination`` may then be left out; if
given it must be the last waypoint), or ``{map: NAME}``: the map's centreline route from ahead of
the start to ``destination`` (:func:`shipstudy.sim.routes.centreline_route`). With a channel,
every waypoint must lie inside it. The switch rule is :mod:`shipstudy.sim.routes`'s. Files
without a route read as before (the destination alone). Loading validates everything before
any use: an unknown key, a missing field or a wrong type raises :class:`ScenarioError` naming
the file and the key.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from shipstudy import geo
from shipstudy.errors import InputError
from shipstudy.sim import ais, dynamics, routes


class ScenarioError(InputError):
    """A scenario file or dict that does not follow the documented format."""


@dataclass
class Vessel:
    position: np.ndarray
    """Position ``(2,)`` [m, local frame]."""
    heading: float
    """Heading [deg clockwise from north]."""
    speed: float
    """Speed [m/s]."""
    destination: np.ndarray | None = None
    """Optional destination ``(2,)`` [m]; the vessel steers straight at it and stops there."""
    track: object | None = None
    """A recorded track (:class:`shipstudy.sim.ais.VesselTrack`, in the scenario's frame) the vessel
    is replayed along, or None (straight lines)."""
    track_start: int = 0
    """Second of the recording at the scenario's start [s]."""

    def replay(self, seconds: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The recorded ``(pos (seconds, 2), course, speed)`` from the start, for ``seconds`` seconds."""
        t = self.track_start + np.arange(seconds)
        pos, course, speed, _ = self.track.at(t)
        return pos, course, speed


@dataclass
class Scenario:
    """A loaded scenario, always in the local frame."""

    agent: Vessel
    vessels: list[Vessel]
    max_steps: int
    channel: np.ndarray | None = None
    """Optional channel polygon ``(n, 2)`` [m]; leaving it ends the episode."""
    rudder: float = 0.0
    """Initial rudder of the agent [deg]."""
    route: np.ndarray | None = None
    """The agent's waypoints ``(k, 2)`` [m], the last one its destination, or None (the destination alone)."""
    name: str = "scenario"
    source: str = "<dict>"
    extra: dict = field(default_factory=dict)
    frame: geo.Frame = geo.ROTTERDAM
    """The local frame the scenario's positions are in."""
    land: object | None = None
    """Where own ship runs aground (:class:`shipstudy.sim.land.LandMask`), or None (no land)."""


_TOP = {"name": str, "description": str, "frame": str, "centre": list, "agent": dict, "vessels": list,
        "channel": (list, dict), "land": (str, list), "max_steps": int, "family": str, "tags": list}
_AGENT = {"position": list, "heading": (int, float), "speed": (int, float),
          "destination": list, "rudder": (int, float), "route": (list, dict)}
_VESSEL = {"position": list, "heading": (int, float), "speed": (int, float), "destination": list,
           "name": str, "id": (str, int), "track": dict}
_TYPE_NAMES = {dict: "a mapping", list: "a list", str: "a string", int: "an integer"}


def _type_name(t) -> str:
    if isinstance(t, tuple):
        return " or ".join(_TYPE_NAMES.get(x, "a number") for x in t if x is not int or float not in t)
    return _TYPE_NAMES.get(t, t.__name__)


def _check_keys(obj: dict, schema: dict, required: set, where: str, source: str) -> None:
    for key in obj:
        if key not in schema:
            raise ScenarioError(f"{source}: unknown key {where}{key!r}; allowed keys are "
                                f"{', '.join(sorted(schema))}")
    for key in sorted(required):
        if key not in obj:
            raise ScenarioError(f"{source}: missing field {where}{key!r}")
    for key, value in obj.items():
        want = schema[key]
        if isinstance(value, bool) or not isinstance(value, want):
            raise ScenarioError(f"{source}: {where}{key!r} must be {_type_name(want)}, "
                                f"got {value!r}")


@dataclass(frozen=True)
class _Frame:
    """How a scenario file's positions and headings are read: ``kind`` local or latlon, into ``grid``."""

    kind: str
    grid: geo.Frame


def _pair(value, where: str, source: str) -> tuple[float, float]:
    if (not isinstance(value, list) or len(value) != 2
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)):
        raise ScenarioError(f"{source}: {where} must be a pair of numbers, got {value!r}")
    return float(value[0]), float(value[1])


def _latlon(value, where: str, source: str) -> tuple[float, float]:
    lat, lon = _pair(value, where, source)
    if not (-90 <= lat <= 90 and -180 <= lon <= 180):
        raise ScenarioError(f"{source}: {where} = {value!r} is not a [lat, lon] in range")
    return lat, lon


def _point(value, where: str, source: str, frame: _Frame) -> np.ndarray:
    if frame.kind == "local":
        return np.array(_pair(value, where, source))
    x, y = frame.grid.to_local(*_latlon(value, where, source))
    return np.array([float(x), float(y)])


def _frame(obj: dict, source: str) -> _Frame:
    kind = obj.get("frame", "local")
    if kind not in ("local", "latlon"):
        raise ScenarioError(f"{source}: 'frame' must be 'local' or 'latlon', got {kind!r}")
    if "centre" in obj:
        return _Frame(kind, geo.Frame(*_latlon(obj["centre"], "'centre'", source)))
    start = obj.get("agent", {}).get("position") if isinstance(obj.get("agent"), dict) else None
    if kind == "local" or start is None:
        return _Frame(kind, geo.ROTTERDAM)
    lat, lon = _latlon(start, "agent.'position'", source)
    return _Frame(kind, geo.Frame(round(lat, 2), round(lon, 2)))


def _vessel(obj: dict, where: str, source: str, frame: _Frame, schema: dict, agent: bool) -> Vessel:
    if not agent and "track" in obj:
        return _replayed(obj, where, source, frame)
    required = {"position", "speed", "heading"} if agent else {"position", "speed"}
    if agent and not isinstance(obj.get("route"), list):
        required.add("destination")
    if not agent and "destination" not in obj:
        required.add("heading")
    _check_keys(obj, schema, required, where, source)
    pos = _point(obj["position"], f"{where}'position'", source, frame)
    dest = (_point(obj["destination"], f"{where}'destination'", source, frame)
            if "destination" in obj else None)
    heading = obj.get("heading")
    if heading is None:
        heading = float(geo.bearing(*(dest - pos)))
    elif frame.kind == "latlon":  # a true heading, turned into the frame's grid
        lat, lon = frame.grid.to_latlon(*pos)
        heading = float(frame.grid.grid_heading(lat, lon, heading))
    if obj["speed"] < 0:
        raise ScenarioError(f"{source}: {where}'speed' must be >= 0, got {obj['speed']!r}")
    return Vessel(pos, float(heading) % 360.0, float(obj["speed"]), dest)


def _replayed(obj: dict, where: str, source: str, frame: _Frame) -> Vessel:
    """A vessel replayed along a recorded AIS track (see the module docstring)."""
    _check_keys(obj, _VESSEL, {"track"}, where, source)
    if set(obj) - {"track", "name", "id"}:
        raise ScenarioError(f"{source}: {where}'track': a replayed vessel takes its position, heading and "
                            f"speed from the recording; drop {sorted(set(obj) - {'track', 'name', 'id'})}")
    track = obj["track"]
    keys = {"ais": str, "mmsi": int, "start": (int, float)}
    _check_keys(track, keys, {"ais", "mmsi"}, f"{where}'track'.", source)
    path = ais.resolve(track["ais"], source)
    tracks = ais.load_tracks(path, frame.grid)
    if track["mmsi"] not in tracks:
        raise ScenarioError(f"{source}: {where}'track': MMSI {track['mmsi']} is not in {path}")
    vt = tracks[track["mmsi"]]
    start = int(round(track.get("start", vt.t[0])))
    if not vt.t[0] <= start <= vt.t[-1]:
        raise ScenarioError(f"{source}: {where}'track'.'start' = {start} s is outside MMSI {track['mmsi']}'s "
                            f"recording ({vt.t[0]}-{vt.t[-1]} s)")
    pos, course, speed, _ = vt.at(np.array([start]))
    return Vessel(pos[0].copy(), float(course[0]), float(speed[0]), None, vt, start)


def _route(obj: dict, agent: Vessel, channel: np.ndarray | None, source: str, frame: _Frame) -> np.ndarray | None:
    """The agent's route (the last point its destination), checked; sets ``agent.destination``."""
    value = obj.get("route")
    if value is None:
        return None
    where = "agent.'route'"
    if isinstance(value, dict):
        if set(value) != {"map"} or not isinstance(value["map"], str):
            raise ScenarioError(f"{source}: {where} as a mapping must be {{map: NAME}}, got {value!r}")
        from shipstudy.sim import maps

        try:
            west, east = maps.centreline(value["map"], frame.grid)
        except (FileNotFoundError, KeyError) as err:
            raise ScenarioError(f"{source}: {where}: {err}") from None
        pts = routes.centreline_route(west, east, agent.position, agent.destination)
    else:
        if len(value) < 1:
            raise ScenarioError(f"{source}: {where} needs at least one point [x, y], got none")
        pts = np.array([_point(p, f"{where}[{i}]", source, frame) for i, p in enumerate(value)])
    pts = routes.check_route(pts, where, source, channel)
    if agent.destination is not None and np.hypot(*(agent.destination - pts[-1])) > 1.0:
        raise ScenarioError(f"{source}: agent.'destination' must be the route's last point (or be left "
                            f"out), but they are {np.hypot(*(agent.destination - pts[-1])):.0f} m apart")
    agent.destination = pts[-1].copy()
    return pts


def _channel(value, source: str, frame: _Frame) -> np.ndarray:
    if isinstance(value, dict):
        if set(value) != {"map"} or not isinstance(value["map"], str):
            raise ScenarioError(f"{source}: 'channel' as a mapping must be {{map: NAME}}, got {value!r}")
        from shipstudy.sim import maps

        try:
            return maps.channel_polygon(value["map"], frame.grid)
        except (FileNotFoundError, KeyError) as err:
            raise ScenarioError(f"{source}: 'channel': {err}") from None
    pts = [_point(p, f"'channel'[{i}]", source, frame) for i, p in enumerate(value)]
    if len(pts) < 3:
        raise ScenarioError(f"{source}: 'channel' needs at least 3 vertices, got {len(pts)}")
    return np.array(pts)


def _land(value, source: str, frame: _Frame, agent: Vessel, max_steps: int):
    """The scenario's :class:`~shipstudy.sim.land.LandMask` (see the module docstring)."""
    from shipstudy.sim import land

    if isinstance(value, str):
        if value != "coastline":
            raise ScenarioError(f"{source}: 'land' must be 'coastline' or a list of polygons, got {value!r}")
        return land.coastline(frame.grid, land.reach_box(agent.position, agent.speed, max_steps))
    polygons = []
    for i, poly in enumerate(value):
        if not isinstance(poly, list) or len(poly) < 3:
            raise ScenarioError(f"{source}: 'land'[{i}] must be a polygon of at least 3 points, got {poly!r}")
        polygons.append([_point(p, f"'land'[{i}][{k}]", source, frame) for k, p in enumerate(poly)])
    if not polygons:
        raise ScenarioError(f"{source}: 'land' needs at least one polygon")
    return land.from_polygons(polygons)


def parse(obj: Any, source: str = "<dict>") -> Scenario:
    """Validate a scenario mapping and convert it to the local frame.

    Raises:
        ScenarioError: naming ``source`` and the offending key.
    """
    if not isinstance(obj, dict):
        raise ScenarioError(f"{source}: a scenario must be a mapping of keys, got {type(obj).__name__}")
    _check_keys(obj, _TOP, {"agent", "vessels", "max_steps"}, "", source)
    frame = _frame(obj, source)
    if obj["max_steps"] <= 0:
        raise ScenarioError(f"{source}: 'max_steps' must be positive, got {obj['max_steps']!r}")
    agent = _vessel(obj["agent"], "agent.", source, frame, _AGENT, agent=True)
    if isinstance(obj["agent"].get("route"), dict) and "destination" not in obj["agent"]:
        raise ScenarioError(f"{source}: agent.'route' {{map: ...}} needs agent.'destination'")
    vessels = []
    for i, v in enumerate(obj["vessels"]):
        if not isinstance(v, dict):
            raise ScenarioError(f"{source}: vessels[{i}] must be a mapping, got {v!r}")
        vessels.append(_vessel(v, f"vessels[{i}].", source, frame, _VESSEL, agent=False))
    channel = _channel(obj["channel"], source, frame) if "channel" in obj else None
    route = _route(obj["agent"], agent, channel, source, frame)
    rudder = float(obj["agent"].get("rudder", 0.0))
    if abs(rudder) > dynamics.RUDDER_LIMIT:
        raise ScenarioError(f"{source}: agent.'rudder' must be within ±{dynamics.RUDDER_LIMIT:g} deg")
    extra = {k: obj[k] for k in ("description", "family", "tags") if k in obj}
    for i, v in enumerate(vessels):
        if v.track is not None and v.track_start + int(obj["max_steps"]) > v.track.t[-1]:
            raise ScenarioError(f"{source}: vessels[{i}].'track': the recording ends {v.track.t[-1] - v.track_start}"
                                f" s after 'start', before 'max_steps' = {obj['max_steps']}")
    land = _land(obj["land"], source, frame, agent, int(obj["max_steps"])) if "land" in obj else None
    if land is not None and land.on_land(agent.position):
        raise ScenarioError(f"{source}: agent.'position' is on land ({land.source})")
    return Scenario(agent, vessels, int(obj["max_steps"]), channel, rudder, route,
                    obj.get("name", Path(source).stem if source != "<dict>" else "scenario"),
                    source, extra, frame.grid, land)


def named_files(obj: Any, source: str = "<dict>") -> list[Path]:
    """The files a scenario (or any mapping in the scenario format, a family's included) names: the map
    of every ``{map: NAME}`` (:func:`shipstudy.sim.maps.map_file`) and the recording of every
    ``track: {ais: FILE}`` (:func:`shipstudy.sim.ais.resolve`), sorted; the files themselves are not read."""
    from shipstudy.sim import maps

    found: set[Path] = set()

    def walk(x) -> None:
        if isinstance(x, dict):
            if set(x) == {"map"} and isinstance(x["map"], str):
                found.add(maps.map_file(x["map"]))
            track = x.get("track")
            if isinstance(track, dict) and isinstance(track.get("ais"), str):
                found.add(ais.resolve(track["ais"], source))
            for v in x.values():
                walk(v)
        elif isinstance(x, list):
            for v in x:
                walk(v)

    walk(obj)
    return sorted(found)


def load(path_or_dict) -> Scenario:
    """Load a scenario from a YAML file path, a :class:`Scenario` or a mapping."""
    if isinstance(path_or_dict, Scenario):
        return path_or_dict
    if isinstance(path_or_dict, dict):
        return parse(path_or_dict)
    path = Path(path_or_dict)
    if not path.exists():
        raise ScenarioError(f"{path}: no such scenario file")
    try:
        obj = yaml.load(path.read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))  # libyaml when built
    except yaml.YAMLError as err:
        raise ScenarioError(f"{path}: not valid YAML: {err}") from None
    return parse(obj, str(path))


def random_encounter(rng: np.random.Generator, n_vessels: int | None = None,
                     half_width: float = 5000.0) -> Scenario:
    """A random situation after the thesis's sampling design (§4.2.4).

    The own ship sits at the centre of a square of side ``2 * half_width`` [m] at 9.26 m/s on a
    random heading, with a random destination in the square at least 2 km away; ``n_vessels``
    ships (0-3 at random when None) start at random places in the square at 6.0 m/s, steering
    for the own ship's destination, so that encounters happen on the way.
    """
    if n_vessels is None:
        n_vessels = int(rng.integers(0, 4))
    while True:
        dest = rng.uniform(-half_width, half_width, 2)
        if np.hypot(*dest) >= 2000.0:
            break
    agent = Vessel(np.zeros(2), float(rng.uniform(0, 360)), dynamics.OWN_SPEED, dest)
    vessels = []
    for _ in range(n_vessels):
        pos = rng.uniform(-half_width, half_width, 2)
        vessels.append(Vessel(pos, float(geo.bearing(*(dest - pos))), dynamics.OTHER_SPEED, dest.copy()))
    steps = int(3 * 2 * half_width / dynamics.OWN_SPEED)
    return Scenario(agent, vessels, steps, None, 0.0, None, "random-encounter", "<random>")
