"""The import graph is layered: foldnet -> pipeline -> stages -> storage -> schemas, and no module imports itself
back through others. Every import counts, those inside functions and type-only ones too."""

import ast
from functools import cache
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
LAYERS = ("foldnet", "pipeline", "stages", "storage", "schemas")  # each may import only those after it


def _modules() -> dict[str, Path]:
    found = {}
    for package in LAYERS:
        for path in (ROOT / package).rglob("*.py"):
            name = ".".join(path.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__")
            found[name] = path
    return found


@cache
def _imports() -> dict[str, set[str]]:
    """Module -> the modules of ours it imports (a name that is not a module stands for its package)."""
    modules, graph = _modules(), {}
    for name, path in modules.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        targets = []
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                targets += [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    base = ".".join([*package.split(".")[: len(package.split(".")) - node.level + 1], *base.split(".")])
                targets += [f"{base.strip('.')}.{alias.name}" for alias in node.names]
        graph[name] = set()
        for target in targets:
            while target and target not in modules:
                target = target.rpartition(".")[0]
            if target and target != name:
                graph[name].add(target)
    return graph


def test_no_module_imports_a_layer_above_its_own():
    graph = _imports()
    rank = {layer: i for i, layer in enumerate(LAYERS)}
    upward = sorted(
        (a, b) for a, targets in graph.items() for b in targets if rank[b.split(".")[0]] < rank[a.split(".")[0]]
    )
    assert upward == []


def test_no_import_cycles():
    graph = _imports()
    cycles, state = [], {}  # state: 1 while on the current path, 2 once finished

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        for target in sorted(graph[node]):
            if state.get(target) == 1:
                cycles.append(path[path.index(target) :] + [target])
            elif target not in state:
                visit(target, [*path, target])
        state[node] = 2

    for module in sorted(graph):
        if module not in state:
            visit(module, [module])
    assert cycles == []
