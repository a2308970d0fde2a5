"""End-to-end fixtures: the app served in-process on a free port, Debian's Chromium driven by
Playwright (never a downloaded browser), screenshots under ``test-artifacts/``."""

from __future__ import annotations

import re
import shutil
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest

from gaitscope.server import Settings
from gaitscope.server._serve import RunningServer, running
from tests.conftest import ROOT, data_root

CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
ARTIFACTS = ROOT / "test-artifacts"
#: The simulated GaitWatch recording the flow loads.
SIM_NAME = "GaitWatch_sim.mat"

pytestmark = pytest.mark.browser


def write_gaitwatch_recording(folder: Path) -> Path:
    """A simulated 60 s GaitWatch walk."""
    from gaitscope.simulate import simulate

    path = folder / SIM_NAME
    simulate("gaitwatch", duration_s=60, seed=1).write(path)
    return path


def load_over_api(server: RunningServer, path: str = SIM_NAME) -> dict:
    """Load ``path`` of the first data root as another client of the server would (with its
    request token), not through the page."""
    import httpx

    r = httpx.post(
        server.url + "api/sessions",
        json={"root": 0, "path": path},
        headers=server.headers,
        timeout=30,
    )
    assert r.status_code == 201, r.text[:300]
    return r.json()


@pytest.fixture(scope="session")
def sim_folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("recordings")
    write_gaitwatch_recording(folder)
    return folder


@pytest.fixture(scope="session")
def server(sim_folder: Path, tmp_path_factory: pytest.TempPathFactory) -> Iterator[RunningServer]:
    if not (ROOT / "src/gaitscope/server/static/index.html").is_file():
        pytest.skip("the web front end is not built (run `make install`)")
    roots = [sim_folder] + ([data_root()] if data_root().is_dir() else [])
    settings = Settings(data_roots=roots, workspace_dir=tmp_path_factory.mktemp("workspaces"))
    with running(settings) as srv:
        yield srv


@pytest.fixture(scope="session")
def browser() -> Iterator[object]:
    if not CHROMIUM.exists():
        pytest.skip(f"{CHROMIUM} not found (make install installs Debian's chromium)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS)
        yield b
        b.close()


class Shots:
    """Numbered screenshots of one test in ``test-artifacts/<test name>/``."""

    def __init__(self, page, name: str) -> None:
        self.page = page
        self.folder = ARTIFACTS / re.sub(r"[^A-Za-z0-9_.-]", "_", name)
        shutil.rmtree(self.folder, ignore_errors=True)
        self.folder.mkdir(parents=True)
        self.count = 0

    def __call__(self, label: str) -> Path:
        self.count += 1
        path = self.folder / f"{self.count:02d}-{label}.png"
        self.page.screenshot(path=str(path))
        return path


@contextmanager
def app_page(
    browser, url: str, name: str, viewport: dict[str, int], timeout_ms: int = 20_000
) -> Iterator[object]:
    """A new page on the app at ``url`` with numbered screenshots (``page.shots``) under the
    test's ``name``; fails on any JavaScript error once it is closed."""
    context = browser.new_context(viewport=viewport, accept_downloads=True)
    pg = context.new_page()
    errors: list[str] = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    pg.set_default_timeout(timeout_ms)
    pg.goto(url)
    pg.shots = Shots(pg, name)
    yield pg
    pg.shots("end")
    context.close()
    assert errors == [], f"JavaScript errors: {errors}"


@pytest.fixture
def page(browser, server: RunningServer, request: pytest.FixtureRequest):
    import httpx

    httpx.put(
        server.url + "api/device", json={"device": "gaitwatch"}, headers=server.headers, timeout=10
    )  # fresh state
    with app_page(browser, server.url, request.node.name, {"width": 1280, "height": 800}) as pg:
        yield pg
