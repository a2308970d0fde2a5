"""The web app in Debian's Chromium on a 1-hour 200 Hz GaitWatch recording (720,000 samples).

Measures (issue 6 targets): the app shell loading (< 1 s); from pressing "Next" on the
figure-structure screen to a painted 3×3 tab (< 1 s); a zoom and a pan repaint (< 100 ms
each), and how long after a zoom the finer data for the new range are painted; and, server
side, one plot cell's binary downsampled response against sending the same samples as a JSON
list (the reference the binary form replaces).

    .venv/bin/python benchmarks/bench_web.py
"""

from __future__ import annotations

import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import httpx  # noqa: E402
import numpy as np  # noqa: E402
from tests.e2e.conftest import CHROMIUM, CHROMIUM_ARGS  # noqa: E402
from tests.e2e.flows import body_part, check_signal, put_signals, set_figure_dimensions  # noqa: E402
from tests.readers.gaitwatch_files import smooth_data, write_mat_v5  # noqa: E402

from gaitscope.server import Settings  # noqa: E402
from gaitscope.server._serve import running  # noqa: E402

N = 720_000
UNITS = ["Right Shank", "Right Thigh", "Left Shank"]
ALGOS = ["Acc", "Gyro", "KF"]
SIGNALS = [f"Pitch-{a}-{u}" for u in UNITS for a in ALGOS]

PAINTED_9 = """n => {
  const plots = [...document.querySelectorAll('.plot-grid .timeplot')];
  return plots.length === n && plots.every(p => p.dataset.state === 'ready'
    && p.querySelector('canvas')
    && Number(p.dataset.paints || 0) > 0);
}"""
SETTLED = """([n, before]) => {
  const plots = [...document.querySelectorAll('.plot-grid .timeplot')];
  return plots.length === n && plots.every((p, k) => Number(p.dataset.paints) > before[k]
    && !p.querySelector('.plot-busy') && p.dataset.view !== '');
}"""


WATCH_FETCHES = """() => {
  window.__lastFetch = null;
  window.__fetchObserver?.disconnect();
  window.__fetchObserver = new MutationObserver(() => { window.__lastFetch = performance.now(); });
  window.__fetchObserver.observe(document.querySelector('.plot-grid'),
    { subtree: true, attributes: true, attributeFilter: ['data-fetches'] });
}"""


def fetches(page) -> list[int]:
    return page.evaluate(
        "() => [...document.querySelectorAll('.plot-grid .timeplot')]"
        ".map(p => Number(p.dataset.fetches || 0))"
    )


def paints(page) -> list[int]:
    return page.evaluate(
        "() => [...document.querySelectorAll('.plot-grid .timeplot')]"
        ".map(p => Number(p.dataset.paints || 0))"
    )


def timed_click(page, name: str, wait: str, arg) -> float:
    """ms from a click (in the page's clock) until ``wait`` holds."""
    page.evaluate(
        "name => { window.__t0 = performance.now(); "
        "[...document.querySelectorAll('button')]"
        ".find(b => b.textContent.trim() === name).click(); }",
        name,
    )
    page.wait_for_function(wait, arg=arg, timeout=30_000, polling="raf")
    return float(page.evaluate("() => performance.now() - window.__t0"))


def server_side(url: str, session: str, ids: list[str]) -> None:
    q = [("ids", i) for i in ids] + [("n", "1500")]
    times = []
    for _ in range(10):
        t0 = time.perf_counter()
        r = httpx.get(f"{url}api/sessions/{session}/data", params=q, timeout=30)
        times.append(time.perf_counter() - t0)
    body = r.content
    json_bytes = len(
        json.dumps({"time": list(np.arange(N) / 200.0), "values": [[0.123456] * N] * len(ids)})
    )
    median_ms = statistics.median(times) * 1e3
    print(f"data endpoint, 1 cell ({len(ids)} signals, 1 h): {median_ms:.1f} ms, "
          f"{len(body) / 1e3:.0f} kB binary vs {json_bytes / 1e6:.0f} MB as a full JSON list "
          f"(ratio {json_bytes / len(body):.0f}x)")  # fmt: skip


def main() -> None:
    from playwright.sync_api import expect, sync_playwright

    with tempfile.TemporaryDirectory() as tmp:
        data = Path(tmp) / "data"
        data.mkdir()
        write_mat_v5(data / "GaitWatch_1h.mat", smooth_data(N))
        settings = Settings(data_roots=[data], workspace_dir=Path(tmp) / "ws")
        with running(settings) as srv, sync_playwright() as p:
            browser = p.chromium.launch(
                executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS
            )
            page = browser.new_page(viewport={"width": 1280, "height": 800})
            shell = []
            for _ in range(5):
                t0 = time.perf_counter()
                page.goto(srv.url)
                expect(page.get_by_role("heading", name="No recording loaded")).to_be_visible()
                shell.append(time.perf_counter() - t0)
            print(f"app shell load: median {statistics.median(shell) * 1e3:.0f} ms (5 loads)")
            page.get_by_role("menuitem", name="File", exact=True).click()
            page.get_by_role("menuitem", name="Load data").click()
            page.get_by_role("option", name="GaitWatch_1h.mat").click()
            t0 = time.perf_counter()
            page.get_by_role("button", name="Load", exact=True).click()
            expect(page.get_by_role("heading", name="Magnetometer review")).to_be_visible(
                timeout=60_000
            )
            print(
                f"load 1 h recording to the magnetometer review: {time.perf_counter() - t0:.2f} s"
            )
            page.get_by_role("button", name="Apply").click()
            for u in UNITS:
                body_part(page, u).click()
            page.get_by_role("button", name="Next").click()
            for s in SIGNALS:
                check_signal(page, "Orientation", s + " [deg]")
            t0 = time.perf_counter()
            page.get_by_role("button", name="Next").click()
            expect(page.get_by_role("heading", name="Set structure of figures")).to_be_visible(
                timeout=300_000
            )
            print(f"processing 3 units x (acc, gyro, kf), 1 h: {time.perf_counter() - t0:.2f} s")
            set_figure_dimensions(page, "3", "3")
            for k, s in enumerate(SIGNALS, start=1):
                put_signals(page, [k], [s])
            paint = timed_click(page, "Next", PAINTED_9, 9)
            print(f"Next on figure structure -> painted 3x3 tab: {paint:.0f} ms")
            page.wait_for_timeout(500)
            zooms, pans, refined = [], [], []
            for _ in range(4):
                zooms.append(timed_click(page, "Zoom in", SETTLED, [9, paints(page)]))
                page.wait_for_timeout(300)
                pans.append(timed_click(page, "Pan right", SETTLED, [9, paints(page)]))
                page.wait_for_timeout(300)
                page.get_by_role("button", name="Reset zoom").click()
                page.wait_for_timeout(300)
            # zooming deeper, step by step: where the loaded samples no longer suffice, a plot
            # asks for finer data; time from the click until the last of them is painted
            for _ in range(8):
                before = fetches(page)
                page.evaluate(WATCH_FETCHES)
                timed_click(page, "Zoom in", SETTLED, [9, paints(page)])
                page.wait_for_timeout(1000)
                last = page.evaluate("() => window.__lastFetch && window.__lastFetch - window.__t0")
                n_refined = sum(a > b for a, b in zip(fetches(page), before, strict=True))
                if last is not None:
                    refined.append((float(last), n_refined))
            page.get_by_role("button", name="Reset zoom").click()
            print(f"zoom repaint (9 plots, at the new range): median "
                  f"{statistics.median(zooms):.0f} ms, "
                  f"max {max(zooms):.0f} ms")  # fmt: skip
            if refined:
                print(f"zoom -> finer data painted ({len(refined)} of 8 deeper zooms asked "
                      f"for them, up to {max(n for _, n in refined)} of 9 plots): median "
                      f"{statistics.median(t for t, _ in refined):.0f} ms, "
                      f"max {max(t for t, _ in refined):.0f} ms")  # fmt: skip
            print(f"pan repaint (9 plots, at the new range): median "
                  f"{statistics.median(pans):.0f} ms, "
                  f"max {max(pans):.0f} ms")  # fmt: skip
            session_id = next(iter(srv.app.state.gaitscope.sessions._sessions))
            ids = ["right_shank/pitch/kf", "right_shank/pitch/acc", "right_shank/pitch/gyro"]
            server_side(srv.url, session_id, ids)
            browser.close()


if __name__ == "__main__":
    main()
