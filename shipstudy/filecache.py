"""Memos of what was read from files, keyed on the files' stamps, so an edited file is read again.

A function that reads a file (a map, an AIS recording, a dataset's logs) may keep what it read
for the rest of the process, but only while the file stays as it was: :func:`cached_on_files`
keys its memo on each file's :func:`stamp` (inode, size, modification and change times), so an
edit, a replacement or a deletion of the file makes the next call read it again. A file changed
within :data:`SETTLE_S` of being read is not memoised (a file system's clock may not tell an edit
made in the same tick), so what was read from it is read again on the next call. (No thesis
section: the study's bookkeeping, HOUSE_STYLE's "caches keyed on the file, not its path".)
"""

from __future__ import annotations

import functools
import hashlib
import os
import time
from collections import OrderedDict
from pathlib import Path
from typing import Callable, Iterable

SETTLE_S = 2.0
"""A file changed less than this long before it was read is read again next time [s]."""


def stamp(path: Path | str) -> tuple | None:
    """What tells an edited file from the one read before: ``(inode, size, mtime_ns, ctime_ns)``, None when missing."""
    try:
        s = os.stat(path)
    except OSError:
        return None
    return (s.st_ino, s.st_size, s.st_mtime_ns, s.st_ctime_ns)


def settled(stamps: Iterable[tuple | None], since_ns: int) -> bool:
    """Whether every stamped file last changed at least :data:`SETTLE_S` before ``since_ns`` [ns since the
    epoch] (a missing file counts as settled)."""
    newest = max((max(s[2], s[3]) for s in stamps if s is not None), default=0)
    return newest < since_ns - int(SETTLE_S * 1e9)


def sha256(path: Path | str) -> str:
    """SHA-256 of a file's bytes, hashed once while the file stays as it is."""
    return _sha256(str(path))


def cached_on_files(files: Callable[..., Iterable[Path | str]], maxsize: int = 16):
    """Decorator: memoise a function of hashable arguments on its arguments and the stamps of the files it reads.

    Args:
        files: ``files(*args, **kwargs)`` -> the files the call reads (their stamps join the key).
        maxsize: most results kept (the least recently used go first).

    The wrapped function has ``cache_clear()``, as :func:`functools.lru_cache`'s.
    """
    def decorate(fn):
        memo: OrderedDict = OrderedDict()

        @functools.wraps(fn)
        def wrapper(*args, **kwargs):
            started = time.time_ns()
            stamps = tuple(stamp(f) for f in files(*args, **kwargs))
            key = (args, tuple(sorted(kwargs.items())), stamps)
            if key in memo:
                memo.move_to_end(key)
                return memo[key]
            value = fn(*args, **kwargs)
            if settled(stamps, started):
                memo[key] = value
                while len(memo) > maxsize:
                    memo.popitem(last=False)
            return value

        wrapper.cache_clear = memo.clear
        return wrapper

    return decorate


@cached_on_files(lambda path: [path], maxsize=64)
def _sha256(path: str) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()
