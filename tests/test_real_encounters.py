"""Real encounters found in AIS recordings, and the families of cases they make."""

import numpy as np
import pytest
import yaml

from shipstudy import config, features, geo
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


def all_pairs(tracks):
    """The encounters by the plain test of every pair of vessels under way at every scan (the
    search before the k-d tree), to check :func:`real_encounters.find` against."""
    out, busy = [], {}
    end = max(int(tr.t[-1]) for tr in tracks.values())
    for t in range(0, end + 1, R.SCAN_S):
        here = sorted(m for m, tr in tracks.items() if tr.t[0] <= t <= tr.t[-1])
        state = {m: tracks[m].at(np.array([t]))[:3] for m in here}
        moving = [m for m in here if state[m][2][0] >= R.MIN_SPEED_KN * ais.KNOT]
        for i, a in enumerate(moving):
            for b in moving[i + 1:]:
                if busy.get((a, b), -1) >= t:
                    continue
                (pa, ca, va), (pb, cb, vb) = state[a], state[b]
                dcpa, tcpa = features.cpa(pa[0], ca[0], va[0], pb[0], cb[0], vb[0])
                apart = np.hypot(*(pb[0] - pa[0]))
                if dcpa < R.CPA_BELOW_M and 0.0 < tcpa <= R.TCPA_WITHIN_S and apart > R.MIN_RANGE_M:
                    out += [(a, b, t), (b, a, t)]
                    busy[(a, b)] = t + int(tcpa)
    return out


def test_the_k_d_tree_search_finds_what_testing_every_pair_finds():
    """60 vessels on random straight and turning courses in 8 km: the same encounters, in order."""
    rng = np.random.default_rng(3)
    tracks = {}
    for m in range(1, 61):
        t = np.arange(int(rng.integers(0, 300)), int(rng.integers(900, 1500)))
        turn = rng.choice([0.0, rng.uniform(-0.3, 0.3)])
        course = (rng.uniform(0, 360) + turn * t) % 360.0
        speed = np.full(len(t), rng.uniform(0.0, 9.0))
        pos = rng.uniform(-4000, 4000, 2) + np.cumsum(geo.heading_vector(course, speed), axis=0)
        tracks[m] = ais.VesselTrack(m, t, pos, course, speed)
    found = [(e.own, e.other, e.t0) for e in R.find(tracks)]
    assert len(found) > 20 and found == all_pairs(tracks)


def test_the_solent_family_is_written_the_same_way_twice(tmp_path, capsys):
    source = "AIS data from the Stone Soup project demos (dstl/Stone-Soup, MIT licence, Crown Copyright Dstl)"
    for out in ("a", "b"):
        assert main(["ais-encounters", str(SOLENT), "--out", str(tmp_path / out), "--name", "solent-ais",
                     "--source", source]) == 0
    a, b = (tmp_path / d / "solent-ais.yaml" for d in "ab")
    assert a.read_bytes() == b.read_bytes()
    assert f"# Data: {source}\n" in a.read_text() and "SolentAIS_20160112_130211.csv" in a.read_text().splitlines()[1]
    doc = yaml.safe_load(a.read_text())
    assert len(doc["cases"]) >= 20 and all(c["land"] == "coastline" for c in doc["cases"])
    printed = capsys.readouterr().out
    assert "1 jump" in printed and "The land mask keeps" in printed and "the sailed-water rule" in printed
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


def test_the_command_reads_a_window_and_says_so_in_the_header(tmp_path, capsys):
    args = ["ais-encounters", str(SOLENT), "--out", str(tmp_path), "--name", "w", "--bbox=-1.4,50.7,-1.0,50.9",
            "--start", "2016-01-12T13:10:00", "--hours", "0.5", "--ordered", "--land", "none"]
    assert main(args) == 0
    text = (tmp_path / "w.yaml").read_text()
    assert "--bbox=-1.4,50.7,-1.0,50.9 --start=2016-01-12T13:10:00 --hours=0.5 --ordered --land none" in text
    assert "# Data: not given (--source names it)" in text
    printed = capsys.readouterr().out
    assert "outside the area" in printed and "outside the time window" in printed
    for bad in (["--bbox", "1,2"], ["--bbox=0,0,-1,1"], ["--start", "soon"], ["--hours=-1"]):
        assert main(["ais-encounters", str(SOLENT), "--out", str(tmp_path)] + bad) == 2
        assert capsys.readouterr().err.count("\n") == 1


def test_the_school_against_a_recording_is_read_from_the_summary_table():
    import pandas as pd
    index = ["vessels under way", "speed median [kn]", "speed 90 % [kn]", "turn rate median [deg/s]",
             "turn rate 90 % [deg/s]", "share turning > 0.5 deg/s", "encounters", "CPA median [m]", "TCPA median [s]",
             "share head-on", "share crossing", "share overtaking"]
    table = pd.DataFrame({"school": [10, 11.3, 14.4, 0, 0.01, 0.0, 70, 767, 568, 0.05, 0.40, 0.55],
                          "Harbour": [4, 8.2, 20.0, 0.11, 0.79, 0.17, 13, 687, 418, 0.03, 0.82, 0.15]}, index=index)
    text = traffic.differences_markdown(table)
    assert "in 0 % of the samples" in text and "Harbour in 17 % (0.79°/s)" in text
    assert "Harbour's 15 %, 82 % and 3 % (most often crossing)" in text
    assert "medians 767 m and 568 s in the school, 687 m and 418 s in Harbour" in text
