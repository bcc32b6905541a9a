"""AIS recordings (shipstudy.sim.ais) and local frames centred on the data (shipstudy.geo.Frame)."""

import numpy as np
import pandas as pd
import pytest
from pyproj import Geod

from shipstudy import config, geo
from shipstudy.errors import InputError
from shipstudy.sim import ais

SOLENT = config.SOLENT_AIS
HEADER = "Time,MMSI,Latitude_degrees,Longitude_degrees,COG_degrees,SOG_knots\n"


def write(tmp_path, text: str, name: str = "ais.csv"):
    path = tmp_path / name
    path.write_text(text)
    return path


# --- frames --------------------------------------------------------------------------------------

@pytest.mark.parametrize("lat, lon", [(1.29, 103.85), (59.3, 18.1), (50.78, -1.2)])  # Singapore, Stockholm, Solent
def test_a_centred_frame_turns_true_courses_into_grid_ones(lat, lon):
    """Far from Rotterdam: the grid bearing between two points 5 km apart on a geodesic is the grid
    heading of the geodesic's true azimuth at its middle, in a frame centred there and in the
    study's Rotterdam frame, where grid north is far from true north."""
    geod = Geod(ellps="WGS84")  # the geodesics drawn independently of geo's own
    for frame in (geo.Frame(lat, lon), geo.ROTTERDAM):
        for azimuth in (0.0, 45.0, 163.0, 290.0):
            lon1, lat1, _ = geod.fwd(lon, lat, azimuth, -2500.0)
            lon2, lat2, _ = geod.fwd(lon, lat, azimuth, 2500.0)
            x, y = frame.to_local([lat1, lat2], [lon1, lon2])
            grid = float(geo.bearing(x[1] - x[0], y[1] - y[0]))
            assert abs(float(geo.wrap_relative(grid - frame.grid_heading(lat, lon, azimuth)))) < 0.02
            assert float(frame.true_heading(lat, lon, frame.grid_heading(lat, lon, azimuth))) == pytest.approx(azimuth)
    assert abs(float(geo.Frame(lat, lon).convergence(lat, lon))) < 1e-6  # on the central meridian
    if lon < 0:
        assert float(geo.ROTTERDAM.convergence(lat, lon)) == pytest.approx(3.64, abs=0.01)  # the 3.7 deg


def test_centred_frame_and_the_study_frame_agree_off_rotterdam():
    np.testing.assert_allclose(geo.ROTTERDAM.to_local(51.9, 3.3), geo.to_local(51.9, 3.3))
    frame = geo.Frame.centred_on([50.7, 50.9], [-1.4, -1.0])
    assert (frame.lat0, frame.lon0) == (50.8, -1.2)
    x, y = frame.to_local(50.8, -1.2)
    assert abs(x) < 1e-6 and abs(y) < 1e-6
    np.testing.assert_allclose(frame.to_latlon(*frame.to_local(50.75, -1.3)), (50.75, -1.3))


# --- reading and checking --------------------------------------------------------------------------

def test_the_solent_file_loads_with_its_corrupt_row_reported_and_dropped():
    rec = ais.read(SOLENT)
    assert len(rec.vessels) == 91
    assert {r: n for r, n in rec.dropped.items() if n} == {"duplicate": 3, "jump": 1}
    assert rec.fields["cog"]["not available"] == 1027  # COG 360, "not available", never read as north
    assert rec.reports["cog"].isna().sum() == 1027 and not (rec.reports["cog"] == 360).any()
    corrupt = rec.dropped_rows[rec.dropped_rows["mmsi"] == 245188000]
    assert list(corrupt["reason"]) == ["jump"]
    raw = pd.read_csv(SOLENT)
    assert raw.loc[int(corrupt["row"].iloc[0]) - 2, "Longitude_degrees"] == pytest.approx(54.83, abs=0.01)
    assert rec.reports["lon"].between(-1.5, -0.6).all() and rec.reports["lat"].between(50.4, 51.0).all()
    assert len(rec.reports) + sum(rec.dropped.values()) == len(raw)  # nothing lost silently
    assert "1 jump" in ais.describe(rec) and "3 duplicate" in ais.describe(rec)


def test_the_jump_screen_by_chunks_is_the_same(monkeypatch):
    whole = ais.read(SOLENT)
    monkeypatch.setattr(ais, "JUMP_CHUNK", 7)  # chunks that split vessels and the corrupt row's legs
    chunked = ais.read(SOLENT)
    assert chunked.dropped == whole.dropped and chunked.reports.equals(whole.reports)


def test_impossible_rows_are_counted_by_reason(tmp_path):
    rows = [
        "2016-01-12 13:00:00,235000001,50.80,-1.20,90,10",
        "2016-01-12 13:00:00,235000001,50.80,-1.20,90,10",    # duplicate
        "2016-01-12 13:00:10,235000001,50.80,-1.1986,90,10",  # 10 s, 98 m: 19 kn, kept
        "2016-01-12 13:00:20,235000001,50.80,-1.10,90,10",    # 6.9 km in 10 s: a jump
        "2016-01-12 13:00:30,235000001,91.00,-1.20,90,10",    # position not available
        "2016-01-12 13:00:40,235000001,50.80,-1.1973,90,102.3",  # speed not available: the field alone
        "2016-01-12 13:00:45,235000001,50.80,-1.1970,90,61",  # 61 kn: no plausible speed, dropped
        "2016-01-12 13:00:50,235000002,50.70,-1.30,0,0",
        "2016-01-12 13:00:55,235000002,50.70,-1.30,0,0",
    ]
    rec = ais.read(write(tmp_path, HEADER + "\n".join(rows) + "\n"))
    assert {r: n for r, n in rec.dropped.items() if n} == {"position not available": 1, "speed": 1, "duplicate": 1,
                                                           "jump": 1}
    assert list(rec.dropped_rows["row"]) == [3, 5, 6, 8]
    assert rec.vessels == [235000001, 235000002] and len(rec.reports) == 5
    assert rec.fields["sog"] == {"missing": 0, "not available": 1, "out of range": 0}
    assert len(rec.reports) + sum(rec.dropped.values()) == len(rows)


@pytest.mark.parametrize("text, words", [
    ("", "empty"),
    (HEADER, "no reports"),
    ("Time,MMSI,Breite,Longitude,COG,SOG\n2016-01-12 13:00:00,235000001,50,-1,0,0\n", "no lat column"),
    (HEADER + "2016-01-12 13:00:00,235000001,50.8,-1.2,90,10\n2016-01-12 13:00:01,235000001,50.8,east,90,10\n",
     "row 3, column 'Longitude_degrees': 'east' is not a number"),
    (HEADER + "2016-01-12 13:00:00,235000001,50.8,-1.2,90,10\nyesterday,235000001,50.8,-1.2,90,10\n",
     "row 3, column 'Time': 'yesterday' is not a time"),
    (HEADER + "yesterday,235000001,50.8,-1.2,90,10\n", "row 2, column 'Time'"),
])
def test_malformed_files_are_one_line_errors(tmp_path, text, words):
    path = write(tmp_path, text)
    with pytest.raises(InputError) as err:
        ais.read(path)
    assert words in str(err.value) and str(path) in str(err.value) and "\n" not in str(err.value)


def test_column_spellings_of_other_archives(tmp_path):
    text = ("MMSI,BaseDateTime,LAT,LON,SOG,COG\n"
            "367000007,2020-01-01T00:00:00,40.0,-74.0,10.0,90.0\n367000007,2020-01-01T00:01:00,40.0,-73.9962,10.0,90.0\n")
    rec = ais.read(write(tmp_path, text))
    assert rec.vessels == [367000007] and list(rec.reports["t"]) == [0.0, 60.0]


# --- tracks ----------------------------------------------------------------------------------------

def test_interpolation_against_a_hand_made_track(tmp_path):
    """A vessel due east then due north in a frame centred on her: positions and courses at every
    second are those of straight lines between the reports."""
    frame = geo.Frame(50.0, 0.0)
    corners = np.array([[0.0, 0.0], [300.0, 0.0], [300.0, 200.0]])  # metres, reports at 0, 30, 50 s
    lat, lon = frame.to_latlon(corners[:, 0], corners[:, 1])
    cog = frame.true_heading(lat, lon, [90.0, 90.0, 0.0])
    rows = [f"2020-01-01 00:00:{s:02d},235000005,{a:.9f},{o:.9f},{c:.4f},19.4"
            for s, a, o, c in zip((0, 30, 50), lat, lon, cog)]
    track = ais.tracks(ais.read(write(tmp_path, HEADER + "\n".join(rows) + "\n")), frame)[235000005]
    np.testing.assert_array_equal(track.t, np.arange(51))
    np.testing.assert_allclose(track.pos[15], [150.0, 0.0], atol=0.01)
    np.testing.assert_allclose(track.pos[40], [300.0, 100.0], atol=0.01)
    np.testing.assert_allclose(track.course[:31], 90.0, atol=1e-6)
    np.testing.assert_allclose(track.course[40], 45.0, atol=1e-6)  # half way from 90 to 0, the short way
    np.testing.assert_allclose(track.speed, 19.4 * ais.KNOT)
    pos, course, speed, present = track.at(np.array([-5, 10, 60]))
    np.testing.assert_array_equal(present, [False, True, False])


# --- replayed vessels ------------------------------------------------------------------------------

V9, V4 = 235000009, 235000004


def hand_recording(tmp_path, frame: geo.Frame):
    """Vessel 235000009: a zig-zag at 6 m/s, reports every 20 s over 200 s; vessel 235000004: anchored."""
    t = np.arange(0, 201, 20)
    xy = np.stack([np.where((t // 40) % 2 == 0, t % 40, 40 - t % 40) * 3.0 + 500.0, t * 5.0 + 1000.0], axis=-1)
    lat, lon = frame.to_latlon(xy[:, 0], xy[:, 1])
    rows = [f"2020-01-01 00:{s // 60:02d}:{s % 60:02d},{V9},{a:.9f},{o:.9f},10,11.7" for s, a, o in zip(t, lat, lon)]
    alat, alon = frame.to_latlon(-800.0, 2000.0)
    rows += [f"2020-01-01 00:0{m}:00,{V4},{alat:.9f},{alon:.9f},0,0" for m in range(4)]
    return write(tmp_path, HEADER + "\n".join(rows) + "\n")


def test_a_replayed_ship_is_where_the_recording_says_every_second(tmp_path):
    from shipstudy.sim import scenario
    from shipstudy.sim.env import ShipNavigationEnv

    frame = geo.Frame(50.8, -1.2)
    path = hand_recording(tmp_path, frame)
    doc = {"frame": "latlon", "centre": [50.8, -1.2], "max_steps": 120,
           "agent": {"position": [float(v) for v in frame.to_latlon(0.0, 0.0)], "heading": 0.0, "speed": 9.26,
                     "destination": [float(v) for v in frame.to_latlon(0.0, 5000.0)]},
           "vessels": [{"track": {"ais": str(path), "mmsi": V9, "start": 30}},
                       {"track": {"ais": str(path), "mmsi": V4}},
                       {"position": [float(v) for v in frame.to_latlon(900.0, 900.0)], "heading": 270.0, "speed": 2.0}]}
    sc = scenario.parse(doc)
    recorded = ais.tracks(ais.read(path), frame)[V9]
    env = ShipNavigationEnv(scenario=sc, navigation="thesis")
    env.reset(seed=0)
    for second in range(1, 100):
        env.step(1)
        w = env.unwrapped.world
        pos, course, speed, present = recorded.at(np.array([30 + second]))
        assert present[0]
        np.testing.assert_allclose(w.others_pos[0, 0], pos[0], atol=1e-9)
        assert w.others_heading[0, 0] == pytest.approx(course[0]) and w.others_speed[0, 0] == pytest.approx(speed[0])
        np.testing.assert_allclose(w.others_pos[0, 1], [-800.0, 2000.0], atol=1e-3)  # anchored
    # The straight-line vessel is moved by physics: 2 m/s due west (true; 0.02 deg off the grid's
    # west, the meridian convergence 900 m east of the frame's central meridian), for 99 s.
    np.testing.assert_allclose(w.others_pos[0, 2], [900.0 - 2.0 * 99, 900.0], atol=0.1)


def test_replayed_tracks_are_checked(tmp_path):
    from shipstudy.sim import scenario

    frame = geo.Frame(50.8, -1.2)
    path = hand_recording(tmp_path, frame)
    base = {"frame": "latlon", "centre": [50.8, -1.2], "max_steps": 120,
            "agent": {"position": [50.8, -1.2], "heading": 0.0, "speed": 9.26, "destination": [50.85, -1.2]}}
    for vessel, words in (({"track": {"ais": str(path), "mmsi": 77}}, "MMSI 77 is not in"),
                          ({"track": {"ais": str(path), "mmsi": V9, "start": 150}}, "the recording ends"),
                          ({"track": {"ais": str(path), "mmsi": V9}, "speed": 3.0}, "drop ['speed']"),
                          ({"track": {"ais": str(tmp_path / "none.csv"), "mmsi": V9}}, "no such AIS file")):
        with pytest.raises(InputError, match=words.replace("[", r"\[").replace("]", r"\]")):
            scenario.parse({**base, "vessels": [vessel]}, "s.yaml")


def test_latlon_headings_are_true_and_turned_into_the_grid():
    from shipstudy.sim import scenario

    doc = {"frame": "latlon", "max_steps": 10, "vessels": [],
           "agent": {"position": [50.8, -1.2], "heading": 90.0, "speed": 9.26, "destination": [50.8, -1.1]}}
    sc = scenario.parse(doc)
    assert (sc.frame.lat0, sc.frame.lon0) == (50.8, -1.2)  # centred on the agent's start
    assert sc.agent.heading == pytest.approx(90.0, abs=1e-6)  # on the central meridian
    in_rotterdam = scenario.parse({**doc, "centre": [52.0, 3.5]})
    assert in_rotterdam.agent.heading == pytest.approx(90.0 + 3.64, abs=0.01)
