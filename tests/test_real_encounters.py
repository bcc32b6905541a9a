"""Real encounters found in AIS recordings, and the families of cases they make."""

import numpy as np
import pytest
import yaml

from shipstudy import config, geo
from shipstudy.__main__ import main
from shipstudy.evaluation import families, real_encounters as R, traffic
from shipstudy.sim import ais

SOLENT = config.SOLENT_AIS


def straight(mmsi: int, start, course: float, speed: float, seconds: int = 1500) -> ais.VesselTrack:
    t = np.arange(seconds)
    pos = np.asarray(start, float) + geo.heading_vector(course, speed) * t[:, None]
    return ais.VesselTrack(mmsi, t, pos, np.full(seconds, course), np.full(seconds, speed))


def test_two_crossing_tracks_are_one_encounter_found_once_per_role():
    """A northbound and a westbound vessel at 6 m/s that would meet at (0, 3000) at t = 500 s."""
    tracks = {1: straight(1, [0.0, 0.0], 0.0, 6.0), 2: straight(2, [3000.0, 3000.0], 270.0, 6.0),
              3: straight(3, [-9000.0, -9000.0], 90.0, 0.5)}  # a slow vessel far away: never in it
    found = R.find(tracks)
    assert [(e.own, e.other) for e in found] == [(1, 2), (2, 1)]
    first = found[0]
    # First detection: the first scan at which the TCPA is within 600 s (t >= 0: it is 500 s at t = 0).
    assert first.t0 == 0 and first.dcpa_m == pytest.approx(0.0, abs=1e-6) and first.tcpa_s == pytest.approx(500.0)
    kinds = traffic.encounters(tracks, "hand")["type"].tolist()
    assert kinds == ["crossing-give-way"]  # vessel 1 sees vessel 2 to starboard


def test_a_pass_that_stays_wide_is_no_encounter():
    # 1500 m behind her: the straight-line CPA is 1500 / sqrt(2) = 1061 m, above half a mile
    tracks = {1: straight(1, [0.0, 0.0], 0.0, 6.0), 2: straight(2, [3000.0, 4500.0], 270.0, 6.0)}
    assert R.find(tracks) == []


def test_the_solent_family_is_written_the_same_way_twice(tmp_path, capsys):
    for out in ("a", "b"):
        assert main(["ais-encounters", str(SOLENT), "--out", str(tmp_path / out), "--name", "solent-ais"]) == 0
    a, b = (tmp_path / d / "solent-ais.yaml" for d in "ab")
    assert a.read_bytes() == b.read_bytes()
    doc = yaml.safe_load(a.read_text())
    assert len(doc["cases"]) >= 20
    assert "1 jump" in capsys.readouterr().out
    shipped = config.SCENARIOS / "solent-ais.yaml"
    assert yaml.safe_load(shipped.read_text()) == doc  # the shipped family is the command's output


def test_the_shipped_family_replays_its_vessels():
    fam = families.load("solent-ais")
    assert len(fam.cases) >= 20 and fam.n_episodes(50) == len(fam.cases) and fam.n_episodes(6) == 6
    case = fam.variant(3, seed=7)
    assert case.name == "solent-ais#3" and all(v.track is not None for v in case.vessels)
    assert fam.variant(3, seed=0).agent.heading == case.agent.heading  # a case draws nothing
    assert families.situation("solent-ais") == "added"


@pytest.mark.parametrize("text", ["", "Time,MMSI\n2016-01-12 13:00:00,1\n",
                                  "Time,MMSI,Latitude,Longitude,COG,SOG\n2016-01-12 13:00:00,1,50,x,0,0\n"])
def test_a_bad_file_is_exit_status_2(tmp_path, capsys, text):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    assert main(["ais-encounters", str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert str(path) in err and err.count("\n") == 1
