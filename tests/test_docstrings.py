"""The public functions of the core carry numpydoc docstrings, and their examples run.

What is checked, for every public function and method of the modules below (griffe reads them, as
the API reference does): a docstring; a ``Parameters`` section naming exactly the signature's
parameters, each with a description; every float parameter's unit in brackets (``[m/s]``, ``[-]``
for a ratio); a ``Returns`` section unless the function returns None; a ``References`` section when
the function cites an equation (``Eq. 25`` in its docstring or its code); an ``Examples`` section in
the main entry points. Then every ``>>>`` example of these modules runs as a doctest.
"""

from __future__ import annotations

import doctest
import functools
import importlib
import re
from collections.abc import Iterator
from pathlib import Path

import griffe
import pytest

from auvsim_core import api

ROOT = Path(__file__).resolve().parents[1]

# the packages and modules whose public functions are the library's interface (issue: the facade,
# hydro, hull, mass, propulsion and dynamics; the simulation, metrics and stability with them)
CHECKED = (
    "auvsim_core.api",
    "auvsim_core.hydro",
    "auvsim_core.hull",
    "auvsim_core.mass",
    "auvsim_core.propulsion",
    "auvsim_core.dynamics",
    "auvsim_core.simulation",
    "auvsim_core.metrics",
    "auvsim_core.stability",
    "auvsim_core.explore",
    "auvsim_core.uncertainty",
)

# the entry points a reader meets first: each shows itself in an Examples section (where it is
# written; the facade's are also names of the package auvsim_core.api, checked below)
WITH_EXAMPLES = (
    "auvsim_core.api.design.load_design",
    "auvsim_core.api.design.geometry",
    "auvsim_core.api.hydrodynamics.derivatives",
    "auvsim_core.api.simulation.parse_scenario",
    "auvsim_core.api.simulation.simulate",
    "auvsim_core.api.hydrodynamics.stability",
    "auvsim_core.explore.study.parse_study",
    "auvsim_core.explore.run.run_study",
    "auvsim_core.stability.stability",
    "auvsim_core.uncertainty.study.parse_uncertainty_study",
)

EQUATION = re.compile(r"\bEqs?\.\s*\(?\d")
VAR_POSITIONAL, VAR_KEYWORD = griffe.ParameterKind.var_positional, griffe.ParameterKind.var_keyword
FLOAT = re.compile(r"\bfloat\b|FloatArray|NDArray")


def _module_names() -> list[str]:
    """The dotted names of the modules of CHECKED, from their files: cheap, at collection (griffe reads
    the modules once, in the test process that runs these tests, not in each that collects them)."""
    names: list[str] = []
    for name in CHECKED:
        path = ROOT.joinpath(*name.split("."))
        if path.with_suffix(".py").is_file():
            names.append(name)
            continue
        for file in path.rglob("*.py"):
            parts = file.relative_to(ROOT).with_suffix("").parts
            names.append(".".join(parts[:-1] if parts[-1] == "__init__" else parts))
    return sorted(names)


NAMES = _module_names()


@functools.cache
def _modules() -> dict[str, griffe.Module]:
    found: dict[str, griffe.Module] = {}
    for name in CHECKED:
        root = griffe.load(name, docstring_parser="numpy", search_paths=[str(ROOT)])
        stack = [root]
        while stack:
            module = stack.pop()
            if isinstance(module, griffe.Module):
                found[module.path] = module
                stack.extend(m for m in module.modules.values() if not m.is_alias)
    return found


def test_the_named_modules_are_those_griffe_reads() -> None:
    assert sorted(_modules()) == NAMES


def _public(module: griffe.Module) -> Iterator[griffe.Function]:
    for member in module.members.values():
        if member.is_alias or member.name.startswith("_"):
            continue
        if member.is_function:
            yield member  # type: ignore[misc]
        elif member.is_class:
            for method in member.members.values():
                if method.is_function and not method.is_alias and not method.name.startswith("_"):
                    yield method  # type: ignore[misc]


def _sections(fn: griffe.Function) -> dict[str, list[object]]:
    parsed = fn.docstring.parse("numpy", warnings=False) if fn.docstring else []
    out: dict[str, list[object]] = {}
    for section in parsed:
        value = section.value if isinstance(section.value, list) else [section.value]
        # griffe reads References (and Notes, See Also) as an admonition: its kind is the title's
        kind = section.value.kind if isinstance(section, griffe.DocstringSectionAdmonition) else None
        out.setdefault(kind or section.kind.value, []).extend(value)
    return out


def _problems(fn: griffe.Function) -> list[str]:
    if fn.docstring is None:
        return ["no docstring"]
    if "property" in fn.labels or fn.name.startswith("_"):
        return []
    problems = []
    sections = _sections(fn)
    wanted = [
        p
        for p in fn.parameters
        if p.name not in ("self", "cls") and p.kind not in (VAR_POSITIONAL, VAR_KEYWORD)
    ]
    documented: dict[str, griffe.DocstringParameter] = {}
    for entry in sections.get("parameters", []):
        assert isinstance(entry, griffe.DocstringParameter)
        for name in entry.name.split(","):
            documented[name.strip()] = entry
    names = [p.name for p in wanted]
    missing = [n for n in names if n not in documented]
    extra = [n for n in documented if n not in names and not n.startswith("*")]
    if missing:
        problems.append(f"parameters not documented: {', '.join(missing)}")
    if extra:
        problems.append(f"documented but not parameters: {', '.join(extra)}")
    for p in wanted:
        entry = documented.get(p.name)
        if entry is None:
            continue
        if not entry.description.strip():
            problems.append(f"{p.name}: no description (numpydoc: `name : type` then an indented line)")
        elif FLOAT.search(str(p.annotation or "")) and "[" not in entry.description:
            problems.append(f"{p.name}: a float without its unit in brackets ([m/s], [-])")
    returns = str(fn.returns or "")
    if returns not in ("None", "") and fn.name != "__init__" and "returns" not in sections:
        problems.append("no Returns section")
    source = fn.source if fn.lineno is not None else ""
    if EQUATION.search(source) and "references" not in sections:
        problems.append("cites an equation without a References section")
    if fn.path in WITH_EXAMPLES and "examples" not in sections:
        problems.append("an entry point without an Examples section")
    return problems


@pytest.mark.parametrize("name", NAMES, ids=NAMES)
def test_public_functions_have_numpydoc_docstrings(name: str) -> None:
    module = _modules()[name]
    found = {fn.path: _problems(fn) for fn in _public(module)}
    bad = {path: p for path, p in found.items() if p}
    assert not bad, "\n".join(f"{path}: {'; '.join(p)}" for path, p in sorted(bad.items()))


@pytest.mark.parametrize("name", NAMES, ids=NAMES)
def test_docstring_examples_run(name: str) -> None:
    imported = importlib.import_module(name)
    flags = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE
    failed, _ = doctest.testmod(imported, optionflags=flags, report=True)
    assert failed == 0, f"{failed} example(s) of {name} printed something else (see above)"


def test_entry_points_have_examples_that_run() -> None:
    checked = {}
    for path in WITH_EXAMPLES:
        module_name, _, name = path.rpartition(".")
        obj = getattr(importlib.import_module(module_name), name)
        checked[path] = len(doctest.DocTestFinder().find(obj)[0].examples)
        if module_name.startswith(("auvsim_core.api.", "auvsim_core.explore.")):
            assert getattr(api, name) is obj, f"{path} is not auvsim_core.api.{name}"
    assert all(n > 0 for n in checked.values()), checked
