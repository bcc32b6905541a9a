"""Stage artifacts that record the parameters and the code that made them, so a stale one is rebuilt.

Every stage of the study has one contract, ``load_or_build(prof, **settings) -> (arrays, record)``:
``arrays`` a dict of numpy arrays, ``record`` a dict ``{"params": ..., "meta": ...}``. On disk an
artifact is a ``.npz`` file of arrays beside a ``.json`` file holding the record. :func:`load_or_build`
reuses an artifact only when its recorded parameters equal the ones asked for; otherwise it builds
it again, or copies the same artifact made with the same parameters and code for another navigation
of the profile (:func:`shipstudy.config.variant_paths`: the comparison of navigation modes builds
its inputs again under each mode, and what does not depend on the mode, such as the transition
counts, is then made once). (The study's bookkeeping, HOUSE_STYLE's "a stale one is detected"; no
thesis section.)

**The code is a parameter.** :func:`load_or_build` adds ``params["code"]``: the module that holds
the stage's ``build`` callable and a fingerprint of its source (:func:`source_fingerprint`): that
module and every ``shipstudy`` module it imports, transitively, found by reading the source
(:mod:`ast`), plus the data files those modules read (:data:`MODULE_DATA`). Edit the state
windows in ``states.py`` and every stage that imports them, directly or not, is rebuilt; edit a
plotting function and nothing is, since no stage imports the plots.

Left out of every fingerprint (:data:`EXCLUDED`), because their effect is recorded otherwise or
they do not shape any artifact's content:

* ``shipstudy.config``: paths and the run profile; each stage records the profile fields it
  uses in its parameters, and where a file lives does not change what is in it;
* ``shipstudy.artifacts`` (this module): how artifacts are stored and compared, not what they hold;
  including it would rebuild the whole study for an edit of the cache;
* ``shipstudy.errors``: the exception type of bad input, never part of a result;
* ``shipstudy.notebooks``: running the notebooks and printing versions;
* ``shipstudy.progress``: whether a progress bar shows.

What the static reading cannot see: imports by name at run time (``importlib.import_module``,
a gymnasium entry point string) and files read that are not declared in :data:`MODULE_DATA`. A
stage that relies on either passes ``code=`` or ``data=`` to :func:`load_or_build`. The parsed
imports are cached per process, keyed on each file's bytes, so an edited file is read again.
"""

from __future__ import annotations

import ast
import hashlib
import json
import os
from functools import lru_cache
from pathlib import Path
from typing import Callable, Iterable

import numpy as np

from shipstudy import config, determinism

PACKAGE_NAME = "shipstudy"
SOURCE_ROOT = Path(__file__).resolve().parent
"""The package folder whose source the fingerprints read (tests point it at a copy)."""
EXCLUDED = frozenset({"shipstudy.config", "shipstudy.artifacts", "shipstudy.errors",
                      "shipstudy.notebooks", "shipstudy.progress"})
"""Modules never part of a fingerprint, nor followed (see the module docstring for why)."""
MODULE_DATA = {"shipstudy.sim.maps": ("maps/*.yaml",)}
"""Data files shipped in the package (globs under its folder) that a module reads: part of the
fingerprint of every artifact whose code imports that module. Files named at run time (a
scenario file, a user's dataset) are not declared here: a stage that reads one records its
content in its parameters (as the demonstrations record the dataset's fingerprint) or passes
``data=`` to :func:`load_or_build`."""


# ---------------------------------------------------------------------------------------------
# Source fingerprints
# ---------------------------------------------------------------------------------------------


def _module_file(module: str, root: Path) -> Path | None:
    """The source file of ``shipstudy.a.b`` under ``root`` (the package folder), or None."""
    parts = module.split(".")
    if parts[0] != PACKAGE_NAME:
        return None
    base = root.joinpath(*parts[1:])
    for path in (base.with_suffix(".py") if len(parts) > 1 else None, base / "__init__.py"):
        if path is not None and path.is_file():
            return path
    return None


@lru_cache(maxsize=None)
def _imported_names(source: bytes, module: str, is_package: bool) -> tuple[str, ...]:
    """Every name an import statement of ``source`` may load (module and function level).

    ``from a import b`` gives ``a`` and ``a.b`` (``b`` is kept later only if it is a module);
    relative imports are made absolute. Cached on the source itself, so the graph is parsed once
    per process and an edited file is parsed again.
    """
    package = module if is_package else module.rpartition(".")[0]
    names = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            names += [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(anchor + ([base] if base else []))
            names += [base] + [f"{base}.{alias.name}" for alias in node.names]
    return tuple(n for n in names if n == PACKAGE_NAME or n.startswith(PACKAGE_NAME + "."))


def _with_parents(name: str) -> list[str]:
    """``a.b.c`` -> ``[a, a.b, a.b.c]``: importing a module runs its packages' ``__init__`` too."""
    parts = name.split(".")
    return [".".join(parts[: k + 1]) for k in range(len(parts))]


def module_closure(module: str, root: Path | None = None) -> dict[str, Path]:
    """``module`` and every ``shipstudy`` module it imports, transitively, with their files.

    Args:
        module: dotted name, e.g. ``shipstudy.mdp.transitions``.
        root: the package folder to read (default :data:`SOURCE_ROOT`).

    Returns:
        ``{module name: source file}``, excluded modules (:data:`EXCLUDED`) left out.

    Raises:
        ValueError: ``module`` is not a module of the package under ``root``.
    """
    root = Path(root or SOURCE_ROOT)
    if _module_file(module, root) is None:
        raise ValueError(f"{module!r} is not a module of {root}: name the stage's module with code=")
    found: dict[str, Path] = {}
    todo = _with_parents(module)
    while todo:
        name = todo.pop()
        path = None if name in found or name in EXCLUDED else _module_file(name, root)
        if path is None:
            continue
        found[name] = path
        for imported in _imported_names(path.read_bytes(), name, path.name == "__init__.py"):
            todo += _with_parents(imported)
    return found


def source_files(module: str, data: Iterable[str] = (), root: Path | None = None) -> list[Path]:
    """The files a fingerprint reads: :func:`module_closure` and the data files, sorted."""
    root = Path(root or SOURCE_ROOT)
    closure = module_closure(module, root)
    patterns = list(data) + [p for name in closure for p in MODULE_DATA.get(name, ())]
    files = set(closure.values()) | {f for p in patterns for f in root.glob(p) if f.is_file()}
    return sorted(files, key=lambda f: f.relative_to(root).as_posix())


def source_fingerprint(module: str, data: Iterable[str] = (), root: Path | None = None) -> str:
    """SHA-256 over the relative paths and bytes of :func:`source_files` (CRLF read as LF).

    Args:
        module: the module whose code makes the artifact (``build.__module__``).
        data: extra data files the build reads, as globs under the package folder.
        root: the package folder to read (default :data:`SOURCE_ROOT`).
    """
    root = Path(root or SOURCE_ROOT)
    h = hashlib.sha256()
    for path in source_files(module, data, root):
        content = path.read_bytes().replace(b"\r\n", b"\n")
        h.update(f"{PACKAGE_NAME}/{path.relative_to(root).as_posix()}\n{len(content)}\n".encode())
        h.update(content)
    return h.hexdigest()


def code_params(module: str, data: Iterable[str] = ()) -> dict:
    """What :func:`load_or_build` records as ``params["code"]``: module, data globs, fingerprint, and
    the CPU arithmetic in effect (:func:`shipstudy.determinism.in_effect`: an artifact made under
    other settings rounds otherwise, so it is stale)."""
    data = sorted(data)
    return {"module": module, "data": data, "sha256": source_fingerprint(module, data),
            "arithmetic": determinism.in_effect()}


# ---------------------------------------------------------------------------------------------
# Storing, comparing, loading
# ---------------------------------------------------------------------------------------------


def _canonical(params: dict) -> str:
    return json.dumps(params, sort_keys=True, default=str)


def save(path: Path, arrays: dict[str, np.ndarray], params: dict, meta: dict | None = None) -> None:
    """Write ``path`` (.npz) with ``arrays`` and ``path`` .json with ``params`` and ``meta``.

    Safe against a write cut short (a killed process): the old record goes first, each file is
    written beside its place and moved there in one step, the record last, so an artifact is
    either whole with its record or has none (and is rebuilt).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    side = path.with_suffix(".json")
    side.unlink(missing_ok=True)
    part = path.with_name(path.name + f".part-{os.getpid()}")
    with open(part, "wb") as f:
        np.savez_compressed(f, **arrays)
    os.replace(part, path)
    record = {"params": json.loads(_canonical(params)), "meta": meta or {}}
    part = side.with_name(side.name + f".part-{os.getpid()}")
    part.write_text(json.dumps(record, indent=2, sort_keys=True, default=str))
    os.replace(part, side)


def copy(source: Path, path: Path) -> None:
    """Copy the artifact at ``source`` (arrays and record) to ``path``, as safely as :func:`save` writes one."""
    import shutil

    path, side = Path(path), Path(path).with_suffix(".json")
    path.parent.mkdir(parents=True, exist_ok=True)
    side.unlink(missing_ok=True)
    for src, dst in ((Path(source), path), (Path(source).with_suffix(".json"), side)):
        part = dst.with_name(dst.name + f".part-{os.getpid()}")
        shutil.copyfile(src, part)
        os.replace(part, dst)


def read_params(path: Path) -> dict | None:
    """The record (``{"params": ..., "meta": ...}``) beside an artifact, or None if it has none."""
    side = Path(path).with_suffix(".json")
    if not side.exists() or not Path(path).exists():
        return None
    return json.loads(side.read_text())


def load(path: Path) -> tuple[dict[str, np.ndarray], dict]:
    """Arrays and record (``{"params": ..., "meta": ...}``) of an artifact."""
    with np.load(path, allow_pickle=False) as z:
        arrays = {k: z[k] for k in z.files}
    return arrays, read_params(path)


def _stale_reason(path: Path, params: dict) -> str | None:
    """None when the artifact is fresh for ``params``, else why not (missing, parameters, code).

    ``params`` without a ``"code"`` entry are compared with the code the artifact records
    fingerprinted again, so a caller that knows only the parameters still sees an edit of the
    code; an artifact that records no code is stale.
    """
    record = read_params(path)
    if record is None:
        return "missing"
    recorded = record["params"]
    if not isinstance(recorded.get("code"), dict):
        return "stale (no code fingerprint recorded)"
    if _canonical({**recorded, "code": None}) != _canonical({**params, "code": None}):
        return "stale (made with other parameters)"
    code = recorded["code"]
    try:
        wanted = params.get("code") or code_params(code["module"], code.get("data", ()))
    except ValueError:
        return f"stale (its module {code['module']} is gone)"
    return None if _canonical(wanted) == _canonical(code) else "stale (made by other code)"


def is_fresh(path: Path, params: dict) -> bool:
    """True when the artifact exists, was made with these parameters and by the code as it is now."""
    return _stale_reason(Path(path), params) is None


def load_or_build(
    path: Path,
    params: dict,
    build: Callable[[], tuple[dict[str, np.ndarray], dict]],
    progress: bool = True,
    code: str | None = None,
    data: Iterable[str] = (),
) -> tuple[dict[str, np.ndarray], dict]:
    """Load the artifact at ``path`` if it was made with ``params`` by the current code, else build it.

    Args:
        path: the ``.npz`` file.
        params: everything that determines the artifact's content (seed included), but the code.
        build: called with no arguments; returns ``(arrays, meta)``.
        progress: say when and why it builds (and the build's own bars are the caller's).
        code: the module whose source (and imports) makes the artifact (default
            ``build.__module__``).
        data: data files the build reads besides :data:`MODULE_DATA`'s (globs under the package).

    Returns:
        ``(arrays, record)`` as :func:`load` does; ``record["params"]["code"]`` is
        :func:`code_params` of the module.
    """
    path = Path(path)
    params = {**params, "code": code_params(code or build.__module__, data)}
    why = _stale_reason(path, params)
    if why is None:
        return load(path)
    twin = next((t for t in config.variant_paths(path) if _stale_reason(t, params) is None), None)
    if twin is not None:  # made already, with these parameters and this code, for another navigation
        if progress:
            print(f"reusing {twin.parent.name}/{twin.name} for {path.parent.name}: the same parameters and code")
        copy(twin, path)
        return load(path)
    if progress:
        print(f"building {path.name}: artifact {why}")
    arrays, meta = build()
    save(path, arrays, params, meta)
    return load(path)


def save_built(path: Path, params: dict, arrays: dict[str, np.ndarray], meta: dict, code: str,
               data: Iterable[str] = ()) -> None:
    """Store an artifact made outside :func:`load_or_build` (by a build that makes several at once)
    with the record :func:`load_or_build` writes: ``params`` and the code's fingerprint."""
    save(Path(path), arrays, {**params, "code": code_params(code, data)}, meta)
