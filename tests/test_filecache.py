"""Memos keyed on the files they read (shipstudy.filecache): an edited file is read again, mid-process."""

from __future__ import annotations

import os

import numpy as np
import yaml

from shipstudy import filecache
from shipstudy.sim import maps


def counting_reader(calls: list):
    @filecache.cached_on_files(lambda path: [path])
    def read(path):
        calls.append(path)
        return path.read_text()
    return read


def test_a_memo_is_used_while_its_file_stays_and_read_again_when_it_changes(tmp_path, monkeypatch):
    monkeypatch.setattr(filecache, "SETTLE_S", -1.0)  # every file settled: memoised at once
    path, calls = tmp_path / "a.txt", []
    read = counting_reader(calls)
    path.write_text("one")
    assert read(path) == read(path) == "one" and len(calls) == 1
    path.write_text("two")  # the same size: the times and the change time tell it
    assert read(path) == "two" and len(calls) == 2
    replacement = tmp_path / "b.txt"
    replacement.write_text("six")
    os.replace(replacement, path)  # another inode
    assert read(path) == "six" and len(calls) == 3
    path.unlink()
    path.write_text("ten")
    assert read(path) == "ten" and len(calls) == 4
    read.cache_clear()
    assert read(path) == "ten" and len(calls) == 5


def test_a_file_changed_just_now_is_read_again_on_every_call(tmp_path):
    path, calls = tmp_path / "a.txt", []
    read = counting_reader(calls)
    path.write_text("one")
    assert read(path) == read(path) == "one" and len(calls) == 2  # inside SETTLE_S: not memoised


def test_a_map_edited_mid_process_is_read_again(tmp_path, monkeypatch):
    monkeypatch.setattr(maps, "MAPS", tmp_path)
    monkeypatch.setattr(filecache, "SETTLE_S", -1.0)
    square = [[52.0, 3.0], [52.0, 3.1], [52.1, 3.1], [52.1, 3.0]]
    (tmp_path / "box.yaml").write_text(yaml.safe_dump({"name": "box", "source": "a test", "polygon": square}))
    first = maps.channel_polygon("box")
    assert maps.channel_polygon("box") is not first and np.array_equal(maps.channel_polygon("box"), first)
    wider = [[lat, lon + (0.05 if lon > 3.05 else -0.05)] for lat, lon in square]
    (tmp_path / "box.yaml").write_text(yaml.safe_dump({"name": "box", "source": "a test", "polygon": wider}))
    again = maps.channel_polygon("box")
    assert np.ptp(again[:, 0]) > 1.9 * np.ptp(first[:, 0])  # the new polygon, twice as wide
