"""Benchmark: what the compatible CPU arithmetic (:mod:`shipstudy.determinism`) costs, and what it changes.

Trains one ship DQN (``gt-dqn``'s task: the ground-truth reward on fresh encounters, 20,000
simulator steps) in fresh processes under the package's settings (``MKL_CBWR=COMPATIBLE``,
``ATEN_CPU_CAPABILITY=avx2``) and under the machine's defaults (``MKL_CBWR=AUTO``, ATen's best
kernels), alternating, and prints the median wall time of each, their ratio, and whether the trained
weights agree to the bit. Run: ``.venv/bin/python benchmarks/determinism.py``.
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys

from record import Record  # benchmarks/record.py, beside this file

from shipstudy import determinism

REPEATS = 3
TRAIN = """
import hashlib, json, os, tempfile, time
from pathlib import Path
import shipstudy
import numpy as np, torch
from shipstudy import artifacts, config
from shipstudy.agents import registry
prof = config.Profile(name="bench", dqn_steps=20_000, dqn_eval_episodes=4, dqn_validation_episodes=4,
                      dqn_validations=1, channel_share=0.0)
with tempfile.TemporaryDirectory() as tmp:
    os.environ["SHIPSTUDY_DATA"] = tmp
    config.PROCESSED = Path(tmp) / "processed"
    start = time.perf_counter()
    registry.build("gt-dqn", prof, progress=False)
    seconds = time.perf_counter() - start
    arrays = artifacts.load(registry.artifact_path("gt-dqn", prof))[0]
digest = hashlib.sha256(b"".join(np.ascontiguousarray(arrays[k]).tobytes() for k in sorted(arrays))).hexdigest()
print(json.dumps({"seconds": seconds, "digest": digest, "capability": torch.backends.cpu.get_cpu_capability()}))
"""
MACHINE_DEFAULTS = {"MKL_CBWR": "AUTO", "ATEN_CPU_CAPABILITY": ""}
"""The variables as the machine leaves them (an empty value: unset)."""


def train(settings: dict[str, str]) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in determinism.SETTINGS}
    env.update({k: v for k, v in settings.items() if v})
    if "ATEN_CPU_CAPABILITY" in settings and not settings["ATEN_CPU_CAPABILITY"]:
        env["ATEN_CPU_CAPABILITY"] = ""  # the package sets only what is unset; empty leaves ATen's own choice
    out = subprocess.run([sys.executable, "-c", TRAIN], env=env, capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    record = Record("determinism", "the compatible CPU arithmetic")
    runs = {"compatible (the package's)": [], "machine defaults": []}
    for _ in range(REPEATS):
        runs["compatible (the package's)"].append(train({}))
        runs["machine defaults"].append(train(MACHINE_DEFAULTS))
    medians = {k: statistics.median(r["seconds"] for r in v) for k, v in runs.items()}
    for k, v in runs.items():
        print(f"{k:28s} median {medians[k]:6.1f} s over {REPEATS}; ATen {v[0]['capability']}; "
              f"weights {v[0]['digest'][:12]} ({'the same' if len({r['digest'] for r in v}) == 1 else 'NOT the same'}"
              " run to run)")
    (ka, a), (kb, b) = runs.items()
    print(f"ratio compatible / defaults: {medians[ka] / medians[kb]:.2f}; "
          f"weights {'equal' if a[0]['digest'] == b[0]['digest'] else 'differ'} between the two")
    same = "the same" if a[0]["digest"] == b[0]["digest"] else "other"
    record.row("a 20 000-step ship DQN under the package's arithmetic (`MKL_CBWR=COMPATIBLE`, ATen avx2)",
               f"{medians[ka]:.1f} s", f"the machine's defaults: {medians[kb]:.1f} s ({same} weights)",
               f"{medians[ka] / medians[kb]:.2f} (its cost)")
    record.write()


if __name__ == "__main__":
    main()
