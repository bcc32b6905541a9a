"""numba's on-disk cache kept true to the code it was compiled from (no thesis section: the study's bookkeeping).

``@njit(cache=True)`` keys a compiled function on its own file only: a function that calls compiled
functions of another module, or freezes another module's constants, would keep its old machine
code after that module changed (numba issue #1833). Every module of compiled functions
(:mod:`shipstudy.features_compiled`, :mod:`shipstudy.sim.world_compiled`, the transition sampler,
the students' look-ahead, ...) therefore calls :func:`refresh_caches` at import with a
:func:`fingerprint` of what its functions were compiled from, and the cache is flushed when that
fingerprint has changed.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

from numba.core.registry import CPUDispatcher


def fingerprint(*depends_on) -> str:
    """SHA-256 of what compiled code was made from: files (``Path``: their bytes), other values (``repr``)."""
    h = hashlib.sha256()
    for item in depends_on:
        h.update(Path(item).read_bytes() if isinstance(item, Path) else repr(item).encode())
        h.update(b"\0")
    return h.hexdigest()



def refresh_caches(namespace: dict, stamp: str) -> None:
    """Flush numba's on-disk cache of a module's compiled functions when ``stamp`` changed.

    The last stamp is kept in a small file beside the module's cache; a different one (or none)
    empties the cache index of every ``@njit(cache=True)`` function defined in the module, so
    each is compiled again on its first call. Call it at import, after the definitions.

    Args:
        namespace: the module's ``globals()``.
        stamp: a :func:`fingerprint` of everything outside the module its functions depend on
            (a caller of :mod:`shipstudy.features_compiled` includes its
            :data:`~shipstudy.features_compiled.KERNEL_FINGERPRINT`).
    """
    module = namespace["__name__"]
    cached = [f for f in namespace.values() if isinstance(f, CPUDispatcher)
              and f.py_func.__module__ == module and hasattr(f._cache, "_cache_path")]
    if not cached:
        return
    marker = Path(cached[0]._cache._cache_path) / f"{module}.fingerprint"
    try:
        if marker.exists() and marker.read_text() == stamp:
            return
        for f in cached:
            f._cache.flush()
        marker.write_text(stamp)
    except OSError:  # a read-only cache: numba compiles in memory anyway
        pass
