"""One seed, the same weights whatever the CPU's arithmetic: the settings of shipstudy.determinism.

A small DQN is trained in fresh processes under the package's settings: run to run, and with MKL
told that the CPU lacks AVX-512 or AVX2 (an older or another vendor's CPU), the trained weights
agree to the bit. (Without the settings they do not: on this study's AMD EPYC machines MKL's
automatic path and ATen's AVX-512 kernels each give other weights than the compatible ones;
``benchmarks/determinism.py`` shows it and what the settings cost.)
"""

import json
import os
import subprocess
import sys

import pytest

from shipstudy import determinism

TRAIN = """
import hashlib, json, os, sys
import shipstudy
import numpy as np, torch
from shipstudy.agents import corridor, dqn
config = dqn.DQNConfig(total_steps=600, n_envs=8, hidden=(64, 64), learning_starts=80, buffer_size=2000,
                       batch_size=64, train_frequency=1, target_update_interval=80, gamma=0.9,
                       learning_rate=3e-3, temperature_start=1.0, temperature_end=0.02, seed=3)
result = dqn.train(corridor.Corridor(n_envs=8, length=6, step_cost=0.01), config, progress=False)
digest = hashlib.sha256(b"".join(np.ascontiguousarray(v).tobytes()
                                 for v in dqn.network_arrays(result.q_network).values())).hexdigest()
print(json.dumps({"digest": digest, "capability": torch.backends.cpu.get_cpu_capability(),
                  "settings": {k: os.environ.get(k, "") for k in shipstudy.determinism.SETTINGS}}))
"""


def train_in_subprocess(**env) -> dict:
    clean = {k: v for k, v in os.environ.items() if k not in determinism.SETTINGS}
    out = subprocess.run([sys.executable, "-c", TRAIN], env={**clean, **env}, capture_output=True, text=True,
                         timeout=600, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def under_the_settings():
    return train_in_subprocess()


def test_the_package_sets_the_compatible_arithmetic_before_torch(under_the_settings):
    assert under_the_settings["settings"] == determinism.SETTINGS
    assert under_the_settings["capability"] == "AVX2"


def test_a_users_choice_wins():
    assert train_in_subprocess(MKL_CBWR="AUTO")["settings"]["MKL_CBWR"] == "AUTO"


@pytest.mark.parametrize("cpu", ["AVX2", "SSE4_2"])
def test_a_small_dqn_trains_to_the_same_weights_on_a_cpu_without_avx512(under_the_settings, cpu):
    """MKL told the CPU has no more than ``cpu`` (``MKL_ENABLE_INSTRUCTIONS``, MKL's own switch), as an
    older or other vendor's CPU: under the compatible path the weights do not move."""
    assert train_in_subprocess(MKL_ENABLE_INSTRUCTIONS=cpu)["digest"] == under_the_settings["digest"]


def test_the_same_weights_run_to_run(under_the_settings):
    assert train_in_subprocess()["digest"] == under_the_settings["digest"]
