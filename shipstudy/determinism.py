"""The arithmetic settings that make one seed give the same numbers on any CPU of the study's kind.

The study runs on x86-64 CPUs with AVX2, from Intel or AMD, with or without AVX-512. Two libraries
pick their arithmetic by the CPU they find, and a pick can round differently:

* **MKL** (torch's BLAS on x86) takes other kernels on Intel than on AMD CPUs, and on AVX-512 than
  on AVX2. ``MKL_CBWR=COMPATIBLE`` is MKL's conditional numerical reproducibility switch: the same
  code path, so the same bits, on every x86 CPU.
* **ATen** (torch's own vectorised operators: the activations, the optimiser's element-wise steps)
  dispatches to AVX-512 or AVX2 kernels; ``ATEN_CPU_CAPABILITY=avx2`` holds it to the AVX2 ones,
  which every CPU of the study's kind has.

:func:`apply` sets both, unless the environment already names them (a user's choice wins), and must
run before torch is imported: the package runs it first thing (:mod:`shipstudy`), and the processes
it starts (the notebooks' kernels, the Dask workers) inherit the variables. What it does not cover
(NumPy's and numba's own CPU dispatch) is listed in the README's reproducibility section.
"""

from __future__ import annotations

import os
import sys
import warnings

SETTINGS = {"MKL_CBWR": "COMPATIBLE", "ATEN_CPU_CAPABILITY": "avx2"}
"""The environment variables the study's arithmetic is fixed by, and their values."""


def apply() -> dict[str, str]:
    """Set :data:`SETTINGS` where the environment does not name them; warn when torch came first.

    Returns the values in effect."""
    for name, value in SETTINGS.items():
        os.environ.setdefault(name, value)
    if "torch" in sys.modules:
        warnings.warn("torch was imported before shipstudy: the CPU settings of shipstudy.determinism "
                      "(MKL_CBWR, ATEN_CPU_CAPABILITY) may not hold in this process; import shipstudy first",
                      RuntimeWarning, stacklevel=3)
    return in_effect()


def in_effect() -> dict[str, str]:
    """The values of :data:`SETTINGS`' variables in this process's environment (``""`` when unset)."""
    return {name: os.environ.get(name, "") for name in SETTINGS}
