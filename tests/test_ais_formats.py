"""The archives' AIS files read right (shipstudy.sim.ais, ais_csv, ais_formats): small files written here."""

import numpy as np
import pandas as pd
import pytest

from shipstudy import geo
from shipstudy.__main__ import main
from shipstudy.errors import InputError
from shipstudy.sim import ais, ais_csv, ais_formats, ais_seek

DMA = ("# Timestamp,Type of mobile,MMSI,Latitude,Longitude,Navigational status,ROT,SOG,COG,Heading,IMO,Callsign,Name,"
       "Ship type,Cargo type,Width,Length,Type of position fixing device,Draught,Destination,ETA,Data source type,"
       "A,B,C,D\n")
TAIL = ",Unknown,OXAB2,NAME,Cargo,,20,120,GPS,6.5,AARHUS,02/06/2018 06:00:00,AIS,100,20,10,10"
NOAA = "MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading,VesselName,IMO,CallSign,VesselType,Status,Length,Width,Draft,Cargo," \
       "TransceiverClass\n"


def write(tmp_path, text: str, name: str = "ais.csv"):
    path = tmp_path / name
    path.write_text(text)
    return path


def dma_row(stamp, mobile, mmsi, lat, lon, sog, cog, heading="") -> str:
    return f"{stamp},{mobile},{mmsi},{lat},{lon},Under way using engine,0,{sog},{cog},{heading}{TAIL}"


def test_a_dma_file_that_crosses_midnight_is_one_minute_long(tmp_path):
    """The DMA writes day first: 01/06 to 02/06 is one minute, not a month (read month first, the
    old loader made it 30 days); base stations and aids to navigation are left out and counted, and
    their empty SOG and COG, and a class B set's empty COG, are no error."""
    rows = [dma_row("01/06/2018 23:59:30", "Class A", 219000001, 55.70, 12.60, 10.0, 90.0, 90),
            dma_row("01/06/2018 23:59:45", "Base Station", 2190047, 55.72, 12.61, "", ""),
            dma_row("02/06/2018 00:00:00", "Class A", 219000001, 55.70, 12.6024, 10.0, 90.0, 90),
            dma_row("02/06/2018 00:00:10", "AtoN", 992191234, 55.71, 12.62, "", ""),
            dma_row("02/06/2018 00:00:15", "Class B", 219000002, 55.69, 12.55, 4.0, ""),
            dma_row("02/06/2018 00:00:30", "Class A", 219000001, 55.70, 12.6048, 10.0, 90.0, 90)]
    rec = ais.read(write(tmp_path, DMA + "\n".join(rows) + "\n", "aisdk-2018-06-01.csv"))
    assert rec.archive == "dma" and rec.times == "day first (archive)"
    assert rec.start == pd.Timestamp("2018-06-01 23:59:30", tz="UTC")
    assert rec.duration_s == 60.0 and rec.vessels == [219000001, 219000002]
    assert rec.dropped["base station"] == 1 and rec.dropped["aid to navigation"] == 1
    assert rec.fields["cog"]["missing"] == 1 and np.isnan(rec.reports.set_index("mmsi").loc[219000002, "cog"])
    assert "Danish Maritime Authority" in ais.describe(rec)
    track = ais.tracks(rec)[219000001]
    assert track.t[0] == 0 and track.t[-1] == 60 and len(track.t) == 61


def test_a_dma_date_that_is_no_day_first_date_is_an_error_naming_the_option(tmp_path):
    rows = [dma_row("06/13/2018 00:00:00", "Class A", 219000001, 55.7, 12.6, 10.0, 90.0)]
    path = write(tmp_path, DMA + "\n".join(rows) + "\n")
    with pytest.raises(InputError, match=r"row 2, column '# Timestamp': '06/13/2018 00:00:00' is not a time.*"
                                         r"--monthfirst"):
        ais.read(path)
    assert ais.read(path, order="monthfirst").start == pd.Timestamp("2018-06-13", tz="UTC")


def test_a_marinecadastre_file_reads_iso_times_and_its_not_available_values(tmp_path):
    rows = ["367000001,2023-01-01T00:00:00,40.70,-74.00,10.0,360.0,511,A,IMO1,WX,70,0,100,20,5,70,A",
            "367000001,2023-01-01T00:01:00,40.70,-73.9962,102.3,90.0,511,A,IMO1,WX,70,0,100,20,5,70,A",
            "367000002,2023-01-01T00:00:30,40.71,-74.01,0.0,360.0,511,B,IMO2,WY,30,5,20,5,2,30,B"]
    rec = ais.read(write(tmp_path, NOAA + "\n".join(rows) + "\n", "AIS_2023_01_01.csv"))
    assert rec.archive == "marinecadastre" and rec.times == "ISO 8601"
    assert rec.fields["cog"]["not available"] == 2 and rec.fields["sog"]["not available"] == 1
    assert list(rec.reports["t"]) == [0.0, 60.0, 30.0]  # by vessel, then time
    # Vessel 1's course: only the 90 deg of her second report; her speed: only the 10 kn of the first.
    frame = geo.Frame(40.70, -74.0)
    track = ais.tracks(rec, frame)[367000001]
    np.testing.assert_allclose(track.course, float(frame.grid_heading(40.70, -73.9962, 90.0)), atol=1e-9)
    np.testing.assert_allclose(track.speed, 10.0 * ais.KNOT)


def test_a_kystverket_file_with_semicolons(tmp_path):
    text = ("mmsi;date_time_utc;lon;lat;sog;cog;true_heading\n"
            "257000001;2022-03-01 12:00:00;5.30;60.39;8.0;180.0;180\n"
            "257000001;2022-03-01 12:00:20;5.30;60.3886;8.0;180.0;180\n")
    rec = ais.read(write(tmp_path, text))
    assert rec.archive == "kystverket" and rec.vessels == [257000001] and rec.duration_s == 20.0


GENERIC = "mmsi,time,lat,lon,sog,cog\n"


def generic(times, mmsi=244000001) -> str:
    return GENERIC + "".join(f"{mmsi},{t},52.0,{4.0 + 0.001 * k},10,90\n" for k, t in enumerate(times))


def test_an_unsettled_day_month_order_is_an_error_naming_both_options(tmp_path):
    path = write(tmp_path, generic(["03/04/2020 10:00:00", "03/04/2020 10:00:10"]))
    with pytest.raises(InputError) as err:
        ais.read(path)
    assert "--dayfirst" in str(err.value) and "--monthfirst" in str(err.value) and str(path) in str(err.value)
    assert ais.read(path, order="dayfirst").start == pd.Timestamp("2020-04-03 10:00", tz="UTC")
    assert ais.read(path, order="monthfirst").start == pd.Timestamp("2020-03-04 10:00", tz="UTC")
    assert ais.read(path, order="dayfirst").times == "day first (option)"


def test_the_values_settle_the_order_when_they_can(tmp_path):
    rec = ais.read(write(tmp_path, generic(["12/04/2020 23:59:50", "13/04/2020 00:00:10"])))
    assert rec.times == "day first (values)" and rec.duration_s == 20.0
    rec = ais.read(write(tmp_path, generic(["04/12/2020 23:59:50", "04/13/2020 00:00:10"])))
    assert rec.times == "month first (values)" and rec.duration_s == 20.0
    rec = ais.read(write(tmp_path, generic(["05/05/2020 10:00:00", "05/05/2020 10:00:30"])))
    assert rec.times == "day first (the same either way)"
    rec = ais.read(write(tmp_path, generic(["1577836800", "1577836830"])))
    assert rec.times == "Unix seconds" and rec.start == pd.Timestamp("2020-01-01", tz="UTC") and rec.duration_s == 30


def test_empty_fields_are_dropped_field_by_field_and_counted(tmp_path):
    text = GENERIC + ("244000001,2020-01-01T00:00:00,52.0,4.0,10,90\n"
                      "244000001,2020-01-01T00:00:10,52.0,4.0015,,\n"      # no SOG, no COG: report kept
                      "244000001,2020-01-01T00:00:20,,4.003,10,90\n"       # no latitude: report dropped
                      ",2020-01-01T00:00:30,52.0,4.0045,10,90\n"           # no MMSI
                      "244000001,,52.0,4.0045,10,90\n"                     # no time
                      "244000001,2020-01-01T00:00:40,52.0,4.006,10,400\n"  # COG out of range
                      "244000001,2020-01-01T00:00:50,52.0\n")              # a malformed row
    rec = ais.read(write(tmp_path, text))
    nonzero = {r: n for r, n in rec.dropped.items() if n}
    assert nonzero == {"malformed row": 1, "MMSI missing": 1, "time missing": 1, "position missing": 1}
    assert rec.fields["sog"]["missing"] == 1 and rec.fields["cog"] == {"missing": 1, "not available": 0,
                                                                     "out of range": 1}
    assert len(rec.reports) == 3 and rec.reports["cog"].isna().sum() == 2


def test_the_not_available_values_and_a_course_taken_from_the_positions(tmp_path):
    frame = geo.Frame(52.0, 4.0)
    east = [frame.to_latlon(100.0 * k, 0.0) for k in range(3)]
    text = GENERIC + "".join(f"244000001,2020-01-01T00:00:{10 * k:02d},{a:.8f},{o:.8f},19.4,{c}\n"
                             for k, ((a, o), c) in enumerate(zip(east, (90, 360, 90))))
    north = [frame.to_latlon(500.0, 100.0 * k) for k in range(3)]
    text += "".join(f"244000002,2020-01-01T00:00:{10 * k:02d},{a:.8f},{o:.8f},102.3,360\n"
                    for k, (a, o) in enumerate(north))
    text += "244000003,2020-01-01T00:00:00,91,181,0,0\n"
    rec = ais.read(write(tmp_path, text))
    assert rec.dropped["position not available"] == 1
    assert rec.fields["cog"]["not available"] == 4 and rec.fields["sog"]["not available"] == 3
    tr = ais.tracks(rec, frame)
    np.testing.assert_allclose(tr[244000001].course, 90.0, atol=0.01)  # the COG 360 left out: no turn to north
    np.testing.assert_allclose(geo.wrap_relative(tr[244000002].course), 0.0, atol=0.01)  # none: from the positions
    np.testing.assert_allclose(tr[244000002].speed, 10.0, atol=0.01)  # 100 m in 10 s


def test_non_vessels_are_left_out_by_mmsi_structure_and_counted(tmp_path):
    assert list(ais_formats.station_kind([2190047, 992191234, 111219000, 970123456, 972000001, 123456789, 12345,
                                219000001, 981234567, 81234567])) == [0, 1, 2, 3, 3, 4, 4, -1, -1, 4]
    text = GENERIC + "".join(f"{m},2020-01-01T00:00:{k:02d},52.0,4.0,0,0\n" for k, m in enumerate(
        [2190047, 992191234, 111219000, 970123456, 123456789, 244000001]))
    rec = ais.read(write(tmp_path, text))
    assert {r: n for r, n in rec.dropped.items() if n} == {"base station": 1, "aid to navigation": 1,
                                                           "SAR aircraft": 1, "distress device": 1,
                                                           "no ship station": 1}
    assert rec.vessels == [244000001]


def test_a_file_with_no_usable_report_is_a_one_line_error_and_exit_status_2(tmp_path, capsys):
    text = GENERIC + "".join(f"244000001,2020-01-01T00:00:{k:02d},91,181,102.3,360\n" for k in range(5))
    path = write(tmp_path, text)
    with pytest.raises(InputError, match="no usable report among its 5 rows \\(5 position not available\\)"):
        ais.read(path)
    assert main(["ais-encounters", str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert str(path) in err and err.count("\n") == 1


def test_a_bounding_box_and_a_time_window_are_applied_while_reading(tmp_path):
    text = GENERIC + "".join(f"244000001,2020-01-01T{h:02d}:00:00,52.0,{4.0 + 0.01 * h},10,90\n" for h in range(6))
    path = write(tmp_path, text)
    rec = ais.read(path, window=ais_csv.Window(bbox=(4.015, 51.0, 5.0, 53.0)))
    assert len(rec.reports) == 4 and rec.outside == {"outside the area": 2, "outside the time window": 0}
    rec = ais.read(path, window=ais_csv.Window(start=pd.Timestamp("2020-01-01T01:30", tz="UTC"), hours=2.0))
    assert len(rec.reports) == 2 and rec.outside["outside the time window"] == 4
    assert rec.start == pd.Timestamp("2020-01-01T02:00", tz="UTC")
    rec = ais.read(path, window=ais_csv.Window(start=pd.Timestamp("2020-01-01T03:30", tz="UTC")))  # to the end
    assert len(rec.reports) == 2 and rec.outside["outside the time window"] == 4


def test_a_time_ordered_file_is_read_up_to_the_window_and_the_rest_counted(tmp_path, monkeypatch):
    monkeypatch.setattr(ais_csv, "BLOCK_BYTES", 200)  # blocks of a few rows
    text = GENERIC + "".join(f"244000001,2020-01-01T{h:02d}:{m:02d}:00,52.0,4.0,10,90\n"
                             for h in range(6) for m in range(0, 60, 10))
    path = write(tmp_path, text)
    window = ais_csv.Window(start=pd.Timestamp("2020-01-01T01:00", tz="UTC"), hours=1.0)
    whole = ais.read(path, window=window)
    ordered = ais.read(path, window=ais_csv.Window(window.bbox, window.start, window.hours, ordered=True))
    assert len(whole.reports) == len(ordered.reports) == 6
    assert whole.outside == ordered.outside == {"outside the area": 0, "outside the time window": 30}
    shuffled = write(tmp_path, GENERIC + "".join(reversed(text.splitlines(True)[1:])), "back.csv")
    with pytest.raises(InputError, match="not in time order"):
        ais.read(shuffled, window=ais_csv.Window(window.bbox, window.start, window.hours, ordered=True))


def test_raw_nmea_sentences_with_their_three_kinds_of_time_stamp(tmp_path):
    """Position reports written by pyais's encoder, their times in a tag block, before the sentence
    and after it; a two-fragment static message, a base station's report and a damaged line counted."""
    from pyais.encode import encode_dict

    def sentence(**fields):
        return encode_dict(fields, radio_channel="A", talker_id="AI")

    frame = geo.Frame(52.0, 4.0)
    pts = [frame.to_latlon(0.0, 50.0 * k) for k in range(3)]
    reports = [sentence(type=1, mmsi=244000001, lat=float(a), lon=float(o), speed=9.7, course=0.0)[0] for a, o in pts]
    lines = [f"\\c:{1671620000 + 0}*00\\{reports[0]}", f"2022-12-21T10:53:30Z,{reports[1]}", f"{reports[2]},1671620020"]
    lines += sentence(type=5, mmsi=244000001, shipname="TEST", destination="ROTTERDAM")  # two fragments
    lines += [f"\\c:1671620030*00\\{sentence(type=4, mmsi=2442000, lat=52.1, lon=4.1)[0]}", "garbage line",
              f"\\c:1671620040*00\\{sentence(type=18, mmsi=244000002, lat=91.0, lon=181.0, speed=0.0)[0]}"]
    rec = ais.read(write(tmp_path, "\n".join(lines) + "\n", "receiver.nmea"))
    assert rec.vessels == [244000001] and list(rec.reports["t"]) == [0.0, 10.0, 20.0]
    assert rec.start == pd.Timestamp(1671620000, unit="s", tz="UTC") and rec.times == "NMEA time stamps"
    np.testing.assert_allclose(rec.reports["sog"], 9.7) and np.testing.assert_allclose(rec.reports["cog"], 0.0)
    assert {r: n for r, n in rec.dropped.items() if n} == {"malformed row": 1, "not a position report": 2,
                                                           "position not available": 1}
    track = ais.tracks(rec, frame)[244000001]
    np.testing.assert_allclose(track.pos[10], [0.0, 50.0], atol=1.0)  # positions to 1/10000 min: under a metre


def test_an_ordered_read_starts_near_the_window(tmp_path, monkeypatch):
    monkeypatch.setattr(ais_seek, "SEEK_BYTES", 64)
    text = GENERIC + "".join(f"244000001,2020-01-01T{h:02d}:{m:02d}:00,52.0,4.0,10,90\n"
                             for h in range(12) for m in range(0, 60, 5))
    path = write(tmp_path, text)
    window = ais_csv.Window(start=pd.Timestamp("2020-01-01T07:00", tz="UTC"), hours=1.0, ordered=True)
    offset, before = ais_seek.seek(path, ",", 1, ais_formats.TimeFormat("iso"), None,
                                   int(window.start.value // 1_000_000))
    assert 0 < offset and 60 < before < 84  # a little before 07:00, the 84th row
    rec = ais.read(path, window=window)
    assert list(rec.reports["row"]) == list(range(86, 98)) and rec.outside["outside the time window"] == 144 - 12
    assert list(ais.read(path, window=ais_csv.Window(start=window.start, hours=1.0)).reports["row"]) == list(
        range(86, 98))
