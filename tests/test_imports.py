"""What every process pays at import: the CLI's parser (built by every ``auvsim`` command, its
choices read from the registries: maneuvers, export targets) loads neither the compiler nor the
statistics packages; those load where a run or an uncertainty study first needs them."""

from __future__ import annotations

import subprocess
import sys

HEAVY = ("numba", "scipy.stats", "SALib")  # 0.4 s, 1.3 s and more of CPU at import, measured


def test_building_the_cli_parser_loads_no_compiler_and_no_statistics() -> None:
    code = (
        "import sys; from auvsim_cli import main; main.build_parser(); "
        f"print(sorted(m for m in {HEAVY!r} if m in sys.modules))"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "[]", done.stderr
