"""The package's shape, read from its source with :mod:`ast`: imports go one way, modules stay small.

The graph holds every ``shipstudy`` import of every module, those inside functions included
(a function-level import is still a dependency, only a later one). Checked here:

* no import circle anywhere in the package;
* no module over :data:`MAX_LINES` lines;
* the stages import one way, down :data:`LAYERS` (core, sim, school, demos, mdp, irl, agents,
  evaluation): a module never imports one of a later stage;
* :mod:`shipstudy.sim.episode`, the episode record every stage uses, imports no stage above ``sim``;
* no module imports a ``plots`` module but a ``plots`` module (or a ``cli``): a figure's edit
  never changes what a stage computes (nor the source fingerprint of its artifacts).
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "shipstudy"
MAX_LINES = 500
"""Most lines of one module (the house style's "about 500")."""
LAYERS = ("core", "sim", "school", "demos", "mdp", "manoeuvres", "irl", "agents", "evaluation")
"""The stages in the order they may import each other: each only from itself and earlier ones."""


def module_name(path: Path) -> str:
    parts = ("shipstudy",) + path.relative_to(PACKAGE).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def imports_of(name: str) -> set[str]:
    """The package modules ``name`` imports, at module level or inside functions."""
    path = MODULES[name]
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(anchor + ([base] if base else []))
            # ``from a import b``: the module a.b if there is one, else a itself
            targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in MODULES else base for a in node.names]
        else:
            continue
        found |= {t for t in targets if t in MODULES and t != name}
    return found


GRAPH = {name: imports_of(name) for name in MODULES}


def layer(name: str) -> str:
    """The stage a module belongs to (``core`` for the top-level modules and the package itself)."""
    parts = name.split(".")
    return parts[1] if len(parts) > 2 or (len(parts) == 2 and parts[1] in LAYERS) else "core"


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import circle of ``graph`` as a list of modules (first repeated last), or None."""
    state: dict[str, int] = {}  # 1: on the current path, 2: done
    path: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        path.append(node)
        for nxt in sorted(graph[node]):
            if state.get(nxt) == 1:
                return path[path.index(nxt):] + [nxt]
            if nxt not in state and (found := visit(nxt)):
                return found
        path.pop()
        state[node] = 2
        return None

    for start in sorted(graph):
        if start not in state and (found := visit(start)):
            return found
    return None


def test_the_graph_is_read_from_the_source():
    """The reader finds imports at module and function level, and the circle finder finds a known circle."""
    assert "shipstudy.evaluation.colregs" in GRAPH["shipstudy.evaluation.metrics"]
    assert "shipstudy.agents.registry" in GRAPH["shipstudy.evaluation.runner"]  # inside a function
    assert "shipstudy.sim.episode" in GRAPH["shipstudy.agents.policies"]
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": set(), "c": {"a", "b"}}) is None


def test_no_import_circle():
    cycle = find_cycle(GRAPH)
    assert cycle is None, "import circle: " + " -> ".join(cycle)


@pytest.mark.parametrize("name", sorted(MODULES))
def test_module_is_not_too_long(name):
    lines = len(MODULES[name].read_text().splitlines())
    assert lines <= MAX_LINES, f"{MODULES[name].relative_to(PACKAGE.parent)}: {lines} lines (at most {MAX_LINES})"


def test_stages_import_one_way():
    upward = sorted(f"{a} -> {b}" for a, targets in GRAPH.items() for b in targets
                    if LAYERS.index(layer(b)) > LAYERS.index(layer(a)))
    assert not upward, "imports of a later stage: " + "; ".join(upward)


def test_the_episode_record_imports_no_stage_that_uses_it():
    assert all(layer(b) in ("core", "sim") for b in GRAPH["shipstudy.sim.episode"])


def test_only_figures_and_command_lines_import_plots():
    def is_plots(name):
        return name.rpartition(".")[2] == "plots"

    bad = sorted(f"{a} -> {b}" for a, targets in GRAPH.items() for b in targets
                 if is_plots(b) and not is_plots(a) and a.rpartition(".")[2] != "cli")
    assert not bad, "a stage module imports plots: " + "; ".join(bad)
