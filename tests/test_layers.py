"""The package's own import graph, read from its source (ast: nothing imported, fast): a study, an input reader or a
page of the report never stands on a command. studies/batch.py imported commands.analyze, .report and .configs for
its rows and reports; what both need is in judging/ (a file judged as analyze judges it) and present/report_file.py
now, and the commands show what those give."""
import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "windtunnel"
ENTRY = {"cli", "__main__"}   # the command line itself: it loads each command by name when it runs


def _module(path: Path) -> tuple[str, ...]:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return parts[:-1] if parts[-1] == "__init__" else parts


def imported(source: str, module: tuple[str, ...], package: bool = False) -> set[tuple[str, ...]]:
    """The windtunnel modules that ``source`` (of ``module``; ``package``: its __init__) imports, at its top or
    inside a function, relative imports resolved."""
    within = module if package else module[:-1]
    out = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            out |= {tuple(a.name.split(".")) for a in node.names if a.name.split(".")[0] == "windtunnel"}
        elif isinstance(node, ast.ImportFrom):
            base = within[:len(within) - node.level + 1] if node.level else ()
            target = base + tuple(node.module.split(".")) if node.module else base
            if target[:1] == ("windtunnel",):
                out.add(target)
                out |= {target + (a.name,) for a in node.names}   # (from . import analyze: the module analyze)
    return out


def upward(layer: str, below: str) -> list[str]:
    """Each import of the package ``layer`` by a module of the package ``below`` ("*": any outside ``layer``), as
    "path: module"."""
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        module = _module(path)
        if module[1:2] == (layer,) or below != "*" and module[1:2] != (below,) or module[1:] in {(e,) for e in ENTRY}:
            continue
        found += [f"{path.relative_to(PACKAGE)}: {'.'.join(t)}"
                  for t in sorted(imported(path.read_text(encoding="utf-8"), module, path.name == "__init__.py"))
                  if t[1:2] == (layer,)]
    return found


def test_no_module_outside_commands_imports_a_command():
    assert upward("commands", "*") == []


def test_the_graph_reader_sees_batch_s_old_imports():
    """The reader resolves what studies/batch.py imported (in a function, by a module and by a name), so the tests
    above can fail."""
    old = ("def row():\n    from ..commands.configs import differing\n    from ..commands import report as r\n"
           "    import windtunnel.commands.analyze\n")
    got = {t for t in imported(old, ("windtunnel", "studies", "batch")) if t[1:2] == ("commands",)}
    assert got == {("windtunnel", "commands", "configs"), ("windtunnel", "commands", "configs", "differing"),
                   ("windtunnel", "commands"), ("windtunnel", "commands", "report"),
                   ("windtunnel", "commands", "analyze")}
    assert imported("from .. import units\nfrom . import rows\n", ("windtunnel", "studies", "batch")) == {
        ("windtunnel",), ("windtunnel", "units"), ("windtunnel", "studies"), ("windtunnel", "studies", "rows")}
