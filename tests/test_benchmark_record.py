"""The README's benchmark table is the committed benchmark records': written by benchmarks/record.py, never by hand."""

import importlib.util
import json

import pytest

from shipstudy import config

_spec = importlib.util.spec_from_file_location("record", config.ROOT / "benchmarks" / "record.py")
record = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(record)


def test_the_readme_table_is_that_of_the_committed_records():
    assert record.records(), "no benchmark records in benchmarks/results: run `make bench`"
    assert record.current(config.ROOT / "README.md") == record.block(), \
        "README.md's benchmark table is not benchmarks/results/*.json's: run `python benchmarks/record.py`"


def test_every_benchmark_keeps_a_record():
    names = {p.stem for p in (config.ROOT / "benchmarks").glob("*.py")} - {"record", "ais_synthetic"}
    assert names == {r["benchmark"] for r in record.records()}


def test_a_record_is_written_with_its_circumstances_and_read_back_as_a_table(tmp_path):
    r = record.Record("fake", "a fake hot path", arguments=[])
    r.row("stepping", f"{record.num(300406.4)} steps/s", "the reference: 47 212", "6.4×", record.verdict(12.0, 10))
    r.row("the learner", "1.35 ms", "", "", record.verdict(2.5, 3.0, higher_is_better=False, unit=" s"))
    saved = json.loads(r.write(tmp_path).read_text())
    assert saved["benchmark"] == "fake" and saved["cpus"] > 0 and len(saved["rows"]) == 2
    assert {"commit", "date", "load average at start", "load average at end", "uncommitted changes"} <= set(saved)
    table = record.block(tmp_path)
    assert "| `fake.py`: a fake hot path | stepping | 300 406 steps/s | the reference: 47 212 | 6.4× | 10: **met** |" \
        in table
    assert "|  | the learner | 1.35 ms |  |  | 3 s: **met** |" in table
    assert "- `fake.py`: commit " in table and table.startswith(record.BEGIN) and table.endswith(record.END)
    assert "- `fake.py` `--runs 3`: commit " in record.block(record.Record("fake", "t", ["--runs", "3"]).write(
        tmp_path / "with-arguments").parent)
    assert record.verdict(9.0, 10) == "10: **not met**"


def test_update_replaces_only_the_block(tmp_path):
    r = record.Record("fake", "a fake hot path")
    r.row("stepping", "1 steps/s")
    folder = tmp_path / "results"
    r.write(folder)
    page = tmp_path / "README.md"
    page.write_text(f"before\n{record.BEGIN}\nold figures\n{record.END}\nafter\n")
    assert record.update(page, folder)
    text = page.read_text()
    assert text.startswith("before\n") and text.endswith("\nafter\n") and "old figures" not in text
    assert not record.update(page, folder)


def test_a_record_without_its_fields_is_named(tmp_path):
    (tmp_path / "broken.json").write_text(json.dumps({"benchmark": "broken", "rows": []}))
    with pytest.raises(ValueError, match=r"broken.json: no commit, cpus, title"):
        record.records(tmp_path)
    (tmp_path / "broken.json").write_text(json.dumps({"benchmark": "b", "title": "t", "commit": "c", "cpus": 2,
                                                      "rows": [{"hot path": "x"}]}))
    with pytest.raises(ValueError, match="broken.json: row 0 has fields"):
        record.records(tmp_path)


def test_every_one_of_the_slowest_tests_is_justified_in_the_readme():
    suite = next((r for r in record.records() if r["benchmark"] == "suite"), None)
    assert suite is not None, "no record of benchmarks/suite.py: run it"
    slowest = [row["hot path"] for row in suite["rows"] if row["hot path"].startswith("slowest")]
    assert len(slowest) == 10
    readme = (config.ROOT / "README.md").read_text(encoding="utf-8")
    names = [cell.split("::")[1].split("[")[0].rstrip("`") for cell in slowest]
    assert [n for n in names if f"`{n}`" not in readme] == []
