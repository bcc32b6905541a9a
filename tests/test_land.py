"""Land and the coast (shipstudy.sim.land): the raster, grounding in the simulator, the shipped coastline tiles."""

import numpy as np
import pytest

from shipstudy import config, geo
from shipstudy.errors import InputError
from shipstudy.evaluation import families, metrics, report, stats
from shipstudy.sim import ais, land as L, scenario, world as W, world_compiled
from shipstudy.sim.env import ShipNavigationEnv
from shipstudy.sim.episode import outcome, run_episode

COAST = [[-20000.0, 500.0], [20000.0, 500.0], [20000.0, 6000.0], [-20000.0, 6000.0]]
"""A straight coast 500 m north of the start, land to the north of it [m]."""


class Keep:
    """An agent that holds the rudder amidships."""

    name, discrete = "keep", True

    def reset(self, env):
        pass

    def act(self, observation, env):
        return 1


def coastal(heading: float, destination) -> dict:
    return {"name": f"coast-{heading:g}", "max_steps": 700, "land": [COAST], "vessels": [],
            "agent": {"position": [0.0, 0.0], "heading": heading, "speed": 9.26, "destination": destination}}


def test_the_raster_is_its_polygons_and_the_compiled_lookup_is_the_reference():
    mask = L.from_polygons([COAST, [[0.0, -3000.0], [400.0, -3000.0], [200.0, -2600.0]]])
    assert mask.on_land([0.0, 600.0]) and not mask.on_land([0.0, 400.0]) and mask.on_land([200.0, -2900.0])
    assert not mask.on_land([5.0e4, 0.0])  # outside the raster: sea
    rng = np.random.default_rng(0)
    pts = np.concatenate([rng.uniform(-21000, 21000, (20000, 2)),
                          mask.x0 + mask.cell * rng.integers(-2, 3000, (2000, 2))])  # on cell edges too
    compiled = np.array([L.on_land_one(mask.grid, mask.x0, mask.y0, mask.cell, x, y) for x, y in pts])
    np.testing.assert_array_equal(compiled, mask.on_land(pts))
    # the compiled events of a batch: grounded where the NumPy reference says
    w = W.make_world(pts[:500], 0.0, 5.0, [0.0, 0.0])
    _, events, _ = world_compiled.observe_events(w, world_compiled.Channels(500), False, land=mask)
    np.testing.assert_array_equal(events["grounded"], W.grounded(w, mask))
    assert 0 < events["grounded"].sum() < 500


@pytest.mark.parametrize("compiled", [True, False])
def test_a_ship_steered_onto_the_coast_grounds_and_one_along_it_does_not(compiled):
    onto = run_episode(Keep(), scenario.parse(coastal(0.0, [0.0, 3000.0])), env=ShipNavigationEnv(compiled=compiled))
    assert onto.grounded and not onto.collided and not onto.reached and outcome(onto) == "ran aground"
    assert 500.0 <= onto.track.own_pos[-1, 1] < 500.0 + 9.26  # the first second on land
    assert onto.steps == int(np.ceil(500.0 / 9.26))
    along = run_episode(Keep(), scenario.parse(coastal(90.0, [4000.0, 0.0])), env=ShipNavigationEnv(compiled=compiled))
    assert along.reached and not along.grounded and outcome(along) == "reached"
    rec_onto, rec_along = metrics.episode_record(onto), metrics.episode_record(along)
    assert rec_onto["grounded"] and not metrics.success(rec_onto) and metrics.success(rec_along)
    agg = stats.aggregate([rec_onto, rec_along])
    assert agg["grounded"]["k"] == 1 and agg["success"]["k"] == 1
    row = report.summary_row(agg)
    assert row["grounded"] == report.format_rate(agg["grounded"]) and "50 %" in row["grounded"]


def test_land_in_a_scenario_is_checked():
    for land, words in (("moon", "'land' must be 'coastline' or a list of polygons"),
                        ([[[0.0, 0.0], [1.0, 1.0]]], "at least 3 points"), ([], "at least one polygon"),
                        ([[[-100.0, -100.0], [100.0, -100.0], [0.0, 100.0]]], "agent.'position' is on land")):
        with pytest.raises(InputError, match=words.replace("(", r"\(").replace(")", r"\)")):
            scenario.parse({**coastal(0.0, [0.0, 3000.0]), "land": land}, "c.yaml")


def test_the_shipped_coastline_tiles_keep_the_recording_at_sea(monkeypatch):
    """Every report of a vessel under way (above 3 kn) of the Solent recording that falls on the
    shipped tiles is at sea on them; the shipped family's cases start, and run their straight lines,
    at sea; and all of it comes from the shipped tiles, without the library."""
    monkeypatch.setattr(L, "_library", lambda: pytest.fail("a tile was missing from data/land/"))
    monkeypatch.setattr(L, "_folders", lambda: (config.REAL_DATA / "land", config.REAL_DATA / "land"))
    L._tiles.cache_clear()
    fam = families.load(config.SCENARIOS / "solent-ais.yaml")
    frame = fam.cases[0].frame
    rec = ais.read(config.SOLENT_AIS)
    under_way = rec.reports[rec.reports["sog"] > 3.0]
    x, y = frame.to_local(under_way["lat"].to_numpy(), under_way["lon"].to_numpy())
    tiles = L._tiles(frame)
    side = L.TILE_CELLS * L.CELL_M
    keys = list(zip(np.floor(y / side).astype(int), np.floor(x / side).astype(int)))
    held = np.array([k in tiles.tiles for k in keys])
    assert held.mean() > 0.9
    for i, j in set(k for k, h in zip(keys, held) if h):
        here = np.array([k == (i, j) for k in keys])
        mask = L.LandMask(tiles.tile(i, j), j * side, i * side)
        assert not mask.on_land(np.stack([x[here], y[here]], axis=-1)).any()
    for case in fam.cases:
        assert case.land is not None and case.land.source == L.SOURCE
        assert case.land.line_at_sea(case.agent.position, case.agent.destination)
    assert any(c.land.grid.any() for c in fam.cases)  # there is land around them
    L._tiles.cache_clear()


def test_a_frame_centred_elsewhere_gets_its_own_tiles():
    assert L.tile_path(geo.Frame(50.7, -1.06), config.REAL_DATA / "land") != L.tile_path(geo.Frame(55.0, 3.0),
                                                                                         config.REAL_DATA / "land")
