"""The package's structure: no import cycle between its modules (decel.report reads campaigns
through decel.campaign, never the reverse), campaigns without a plotting library, and type
hints on the public API."""
import ast
import inspect
import os
import subprocess
import sys

import decel
import decel.campaign
import decel.history

PACKAGE_DIR = os.path.dirname(os.path.abspath(decel.__file__))


def _imports(path, module):
    """Modules of the package that one source file imports, anywhere in the file (imports
    inside functions count: they are dependencies all the same)."""
    out = set()
    for node in ast.walk(ast.parse(open(path).read())):
        if isinstance(node, ast.ImportFrom):
            if node.level == 1 or (node.level == 0 and node.module and
                                   node.module.split(".")[0] == "decel"):
                base = node.module or ""
                base = base[len("decel."):] if base.startswith("decel.") else base
                base = "" if base == "decel" else base
                if base:
                    out.add(base.split(".")[0])
                else:  # from . import x: x is a module or a name of the package itself
                    for a in node.names:
                        name = a.name
                        is_module = os.path.exists(os.path.join(PACKAGE_DIR, name + ".py"))
                        out.add(name if is_module else "__init__")
        elif isinstance(node, ast.Import):
            for a in node.names:
                parts = a.name.split(".")
                if parts[0] == "decel":
                    out.add(parts[1] if len(parts) > 1 else "__init__")
    out.discard(module)
    return out


def test_no_import_cycle_between_modules():
    graph = {}
    for f in os.listdir(PACKAGE_DIR):
        if f.endswith(".py"):
            m = f[:-3]
            graph[m] = {d for d in _imports(os.path.join(PACKAGE_DIR, f), m)
                        if os.path.exists(os.path.join(PACKAGE_DIR, d + ".py"))}
    assert {"__init__", "history", "campaign"} <= set(graph)
    # Every submodule's import first runs the package's __init__, which imports none of them
    # but history: report -> campaign is allowed, campaign -> report (or plots) is not.
    assert "report" not in graph["campaign"] and "plots" not in graph["campaign"]
    assert graph["__init__"] <= {"history", "_build_info"}
    state = {}

    def visit(m, stack):
        state[m] = "open"
        for d in graph.get(m, ()):
            assert state.get(d) != "open", f"import cycle: {' -> '.join(stack + [m, d])}"
            if d not in state:
                visit(d, stack + [m])
        state[m] = "done"

    for m in graph:
        if m not in state:
            visit(m, [])


def test_campaign_imports_no_report_and_no_matplotlib():
    code = ("import sys, decel.campaign; "
            "print(sorted(m for m in sys.modules if m.startswith(('matplotlib', 'decel.'))))")
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True,
                         text=True).stdout
    loaded = eval(out)  # a list of module names
    assert "decel.campaign" in loaded
    assert not [m for m in loaded if m.startswith("matplotlib")], loaded
    assert "decel.report" not in loaded and "decel.plots" not in loaded


def _public_callables():
    for mod in (decel, decel.campaign, decel.history):
        for name, obj in vars(mod).items():
            if name.startswith("_") or getattr(obj, "__module__", None) != mod.__name__:
                continue
            if inspect.isfunction(obj):
                yield f"{mod.__name__}.{name}", obj
            elif inspect.isclass(obj) and not issubclass(obj, tuple):
                for mname, m in vars(obj).items():
                    if mname.startswith("_") and mname not in ("__init__", "__getitem__"):
                        continue
                    f = m.fget if isinstance(m, property) else m
                    f = f.__func__ if isinstance(f, (classmethod, staticmethod)) else f
                    if inspect.isfunction(f):
                        yield f"{mod.__name__}.{name}.{mname}", f


def test_public_api_has_type_hints():
    missing = []
    for qual, f in _public_callables():
        sig = inspect.signature(f)
        params = [p for p in sig.parameters.values() if p.name not in ("self", "cls")]
        if "return" not in f.__annotations__ or any(p.annotation is p.empty for p in params):
            missing.append(qual)
    assert not missing, f"without type hints: {missing}"
    assert os.path.exists(os.path.join(PACKAGE_DIR, "py.typed"))
    assert os.path.exists(os.path.join(PACKAGE_DIR, "_decel.pyi"))


def test_pip_metadata_version_is_the_projects():
    import re

    from conftest import SOURCE_DIR

    cmake = (SOURCE_DIR / "CMakeLists.txt").read_text()
    project = re.search(r"project\(decel VERSION ([0-9.]+)", cmake).group(1)
    pyproject = (SOURCE_DIR / "pyproject.toml").read_text()
    assert re.search(r'^version = "([0-9.]+)"', pyproject, re.M).group(1) == project
    assert decel.__version__ == project
