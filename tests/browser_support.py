"""Headless Chromium (Debian's ``chromium`` package) driven by Playwright, for the GUI tests.

Playwright's own browser download is not used: the system browser is launched by its path. When it
cannot start, the tests fail with the command that installs it (``make browser``). :class:`Page` is
a page of the GUI with its console errors recorded, for every GUI test file; the fixtures
``server`` and ``browser`` are the module's (import :func:`gui_server` and :func:`launched_browser`)."""

from __future__ import annotations

import os
import shutil
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import pytest
from api_support import Server, running

CHROMIUM = os.environ.get("AUVSIM_CHROMIUM", "/usr/bin/chromium")
ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
ARTIFACTS = Path(__file__).resolve().parent.parent / "test-artifacts"
INSTALL = "apt-get update && apt-get install -y chromium   (or: make browser)"
TIMEOUT_MS = 20_000


@contextmanager
def chromium() -> Iterator[Any]:
    """A launched browser; AssertionError (a failure, never a skip) when it cannot start."""
    from playwright.sync_api import Error, sync_playwright

    if not (Path(CHROMIUM).exists() or shutil.which(CHROMIUM)):
        raise AssertionError(f"no browser at {CHROMIUM}: install it with  {INSTALL}")
    with sync_playwright() as pw:
        try:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS, headless=True)
        except Error as exc:
            raise AssertionError(f"chromium at {CHROMIUM} did not start ({exc}); install: {INSTALL}") from exc
        try:
            yield browser
        finally:
            browser.close()


@pytest.fixture(scope="module", name="server")
def gui_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Server]:
    """The module's ``auvsim serve``: one worker, room for a job (or a study's point) long enough
    to cancel (2e6 steps, about a minute)."""
    with running(
        tmp_path_factory.mktemp("gui"), AUVSIM_WORKERS="1", AUVSIM_MAX_STEPS_PER_JOB="2000000"
    ) as srv:
        yield srv


@pytest.fixture(scope="module", name="browser")
def launched_browser() -> Iterator[Any]:
    """The module's browser (:func:`chromium`)."""
    with chromium() as browser:
        yield browser


def screenshot(page: Any, name: str, selector: str | None = None) -> Path:
    """The whole page (or the element of ``selector``) as ``test-artifacts/NAME.png``."""
    ARTIFACTS.mkdir(exist_ok=True)
    path = ARTIFACTS / f"{name}.png"
    page.evaluate("window.scrollTo(0, 0)")
    if selector:
        page.locator(selector).screenshot(path=str(path))
    else:
        page.screenshot(path=str(path), full_page=True)
    page.set_viewport_size(page.viewport_size)  # a full-page capture can leave clicks off target
    page.wait_for_timeout(100)
    return path


class Page:
    """A page of the GUI with its console errors and uncaught exceptions recorded."""

    def __init__(self, browser: Any, url: str, width: int = 1280, height: int = 800) -> None:
        self.context = browser.new_context(viewport={"width": width, "height": height})
        self.page = self.context.new_page()
        self.page.set_default_timeout(TIMEOUT_MS)
        self.console_errors: list[str] = []
        self.page_errors: list[str] = []
        self.page.on("console", self._console)
        self.page.on("pageerror", lambda e: self.page_errors.append(str(e)))
        self.page.goto(url)
        self.page.wait_for_selector('[data-path="design:hull.length_m"]')
        self.wait_geometry()

    def _console(self, message: Any) -> None:
        if message.type == "error":
            self.console_errors.append(message.text)

    def field(self, path: str) -> Any:
        return self.page.locator(f'[data-path="{path}"]')

    def fill(self, path: str, value: object) -> None:
        self.field(path).fill(str(value))

    def wait_geometry(self) -> None:
        self.page.wait_for_selector("#geometry-table tr")

    def close(self) -> None:
        self.context.close()
