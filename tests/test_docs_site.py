"""The documentation site builds with --strict (no broken link or reference) and holds the API reference;
its pages name the paper by its reference, never by a folder."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_the_site_builds_strict_with_the_api_reference(tmp_path: Path) -> None:
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    done = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(tmp_path)],
        cwd=ROOT, env=env, capture_output=True, text=True, timeout=240,
    )  # fmt: skip
    assert done.returncode == 0, done.stdout[-5000:] + done.stderr[-5000:]
    reference = (tmp_path / "reference" / "index.html").read_text()
    # the facade's functions, rendered from their docstrings
    for name in ("load_design", "derivatives", "simulate", "stability", "warm_up"):
        assert f"auvsim_core.api.{name}" in reference, name
    assert (tmp_path / "physics" / "index.html").is_file()


PAGES = sorted((ROOT / "docs").glob("*.md"))
PAPER = re.compile(r"\b[Tt]he paper\b(?! preset)")  # "the paper preset" is the preset's name


def test_every_page_that_cites_the_paper_links_its_reference() -> None:
    index = (ROOT / "docs" / "index.md").read_text()
    assert "## The paper" in index and "Modares Mechanical Engineering* 26(12), 935–947" in index
    texts = {p.name: p.read_text() for p in PAGES}
    unlinked = [
        name for name, text in texts.items() if PAPER.search(text) and "index.md#the-paper" not in text
    ]
    assert unlinked == ["index.md"], unlinked  # the page that holds the reference
    for path in [*PAGES, ROOT / "README.md", *sorted((ROOT / "tests").glob("*.py"))]:
        if path != Path(__file__):  # a folder of this machine is no reference (the paper's seed copy)
            assert not re.search(r"/work/shared|seed/0\d\d_", path.read_text()), path.name
