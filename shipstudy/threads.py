"""Thread counts of the study's numeric libraries, set for a block of code and given back after it.

A stage that runs small networks or sparse products on few cores sets torch's thread count for
its own work (one thread is fastest for the study's tiny networks, and a second OpenMP thread
stalls on a busy two-core machine, ``benchmarks/irl.py``); :func:`torch_threads` is the one way it
does so, and the caller's count is always given back, so a training or a solve never changes
what the code after it runs with. (No thesis section: how the study computes.)
"""

from __future__ import annotations

import sys
from contextlib import contextmanager


@contextmanager
def torch_threads(n: int | None):
    """Run the enclosed code with torch on ``n`` threads, then give back the caller's count.

    Nothing is changed when ``n`` is None, when torch already runs on ``n`` threads, or when torch
    is not loaded (code that never imports torch does not load it for this). Also a decorator:
    ``@torch_threads(1)``.
    """
    torch = sys.modules.get("torch")
    if n is None or torch is None or torch.get_num_threads() == int(n):
        yield
        return
    before = torch.get_num_threads()
    torch.set_num_threads(int(n))
    try:
        yield
    finally:
        torch.set_num_threads(before)
