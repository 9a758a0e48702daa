"""Write the layers section of docs/architecture.md from the import-linter contracts.

The contracts in pyproject.toml's ``[tool.importlinter]`` are what ``lint-imports`` checks in ``make
test``; the page draws them: the core's layers top to bottom, each part with the first sentence of
its docstring and its modules, then the forbidden imports. ``python scripts/layers.py`` rewrites the
section between its two marker lines; tests/test_layers.py fails when the page differs from it.
"""

from __future__ import annotations

import ast
import re
import tomllib
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
PAGE = ROOT / "docs" / "architecture.md"
BEGIN = (
    "<!-- The layers, written by `python scripts/layers.py` from pyproject.toml's [tool.importlinter]:"
    " edit the contracts, not this section. -->"
)
END = "<!-- end of the layers -->"


def contracts() -> list[dict[str, Any]]:
    """The import-linter contracts, as pyproject.toml declares them."""
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]
    return list(config["contracts"])


def layers(contract: dict[str, Any]) -> list[list[str]]:
    """A layers contract's layers, top first, each its parts (``a | b``: independent siblings)."""
    return [[name.strip() for name in re.split(r"[|:]", layer)] for layer in contract["layers"]]


def _source(module: str) -> Path:
    path = ROOT.joinpath(*module.split("."))
    return path / "__init__.py" if path.is_dir() else path.with_suffix(".py")


def summary(module: str) -> str:
    """The first paragraph of a module's docstring, on one line, in Markdown."""
    doc = ast.get_docstring(ast.parse(_source(module).read_text())) or ""
    first = " ".join(doc.split("\n\n")[0].split())
    first = re.sub(r":\w+:`~?([^`]+)`", r"`\1`", first).replace("``", "`")  # reST roles and literals
    return first.replace("|", "\\|")


def _sentence(name: str) -> str:
    return name[0].upper() + name[1:]


def parts_of(module: str) -> str:
    """A package's modules and sub-packages (``simulators/``), in the order of their names."""
    path = ROOT.joinpath(*module.split("."))
    if not path.is_dir():
        return ""
    names = [p.stem for p in path.glob("*.py") if p.stem != "__init__"]
    names += [f"{p.name}/" for p in path.iterdir() if (p / "__init__.py").is_file()]
    return ", ".join(f"`{n}`" for n in sorted(names, key=lambda n: n.rstrip("/")))


def render() -> str:
    """The section: the layers' table, then each forbidden contract in a line."""
    out = [BEGIN, "", "## Layers", ""]
    for contract in contracts():
        if contract["type"] != "layers":
            continue
        out += [
            f"**{_sentence(contract['name'])}.** A part imports only the parts of the layers below its own;",
            "two parts of one layer do not import each other.",
            "",
            "| layer | part | what it is | its modules |",
            "|---:|---|---|---|",
        ]
        for k, layer in enumerate(layers(contract), 1):
            out += [f"| {k} | `{part}` | {summary(part)} | {parts_of(part)} |" for part in layer]
        out.append("")
    for contract in contracts():
        if contract["type"] != "forbidden":
            continue
        sources = ", ".join(f"`{m}`" for m in contract["source_modules"])
        forbidden = ", ".join(f"`{m}`" for m in contract["forbidden_modules"])
        how = "directly" if contract.get("allow_indirect_imports") else "directly or through another module"
        verb = "imports" if len(contract["source_modules"]) == 1 else "import"
        out.append(f"- **{_sentence(contract['name'])}:** {sources} {verb} none of {forbidden}, {how}.")
    return "\n".join([*out, "", END])


def page() -> str:
    """docs/architecture.md with its layers section as :func:`render` writes it."""
    text = PAGE.read_text()
    start, end = text.index(BEGIN), text.index(END) + len(END)
    return text[:start] + render() + text[end:]


if __name__ == "__main__":
    PAGE.write_text(page())
    print(f"wrote the layers of {PAGE.relative_to(ROOT)}")
