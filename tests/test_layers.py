"""The core's layers contract (pyproject.toml, run by import-linter in `make lint`) names every part
of the core, so that a new package cannot sit outside the one-way flow unchecked (import-linter
checks only the parts a contract names)."""

from __future__ import annotations

import importlib.util
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CORE = ROOT / "auvsim_core"


def layers_contract() -> list[list[str]]:
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]
    (contract,) = [c for c in config["contracts"] if c["type"] == "layers"]
    return [[name.strip() for name in layer.replace(":", "|").split("|")] for layer in contract["layers"]]


def core_parts() -> set[str]:
    """Every package and module directly under auvsim_core."""
    packages = {p.name for p in CORE.iterdir() if (p / "__init__.py").is_file()}
    modules = {p.stem for p in CORE.glob("*.py") if p.stem != "__init__"}
    return {f"auvsim_core.{name}" for name in packages | modules}


def test_every_part_of_the_core_is_in_exactly_one_layer() -> None:
    named = [name for layer in layers_contract() for name in layer]
    assert sorted(named) == sorted(set(named)), "a part named in two layers"
    assert set(named) == core_parts(), (
        f"not in the layers contract: {sorted(core_parts() - set(named))}; "
        f"named but not in the tree: {sorted(set(named) - core_parts())}"
    )


def test_the_architecture_page_draws_the_contracts() -> None:
    # docs/architecture.md's layers section is what scripts/layers.py writes from the contracts
    spec = importlib.util.spec_from_file_location("layers_page", ROOT / "scripts" / "layers.py")
    assert spec is not None and spec.loader is not None
    generator = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(generator)
    assert generator.PAGE.read_text() == generator.page(), (
        "docs/architecture.md's layers are not what the contracts say: run  python scripts/layers.py"
    )
    assert all(f"| `{part}` |" in generator.render() for part in core_parts())  # explore, uncertainty, …
