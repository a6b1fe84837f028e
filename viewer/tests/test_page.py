"""The run pages of `crane simulate --html` in a real browser: headless Chromium from Debian,
driven through ChromeDriver by Selenium, with the network switched off.

One scenario per paper is run by the `crane` binary; each page must load from disk with no
console error and no request beyond the file itself, draw the crane, play, follow its
scrubber and plots, and draw each point where CasADi's own reading of the model file puts
it at the trajectory's q (`crane_casadi.crosscheck`, an independent parser and evaluator),
with each rope as long as the rope coordinate in the run's CSV.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import shutil
import subprocess
import tempfile
import time
import tomllib
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import casadi as ca
import pytest
from crane_casadi.crosscheck import load_model
from PIL import Image, ImageChops
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By

ROOT = Path(__file__).resolve().parents[2]
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
CHROMEDRIVER = os.environ.get("CHROMEDRIVER", "/usr/bin/chromedriver")

# One scenario of each paper, and the rope a view must draw as long as its coordinate:
# (from point, to point, coordinate), where the model has a rope coordinate.
SCENARIOS: dict[str, tuple[str, str, str] | None] = {
    "knuckle_boom_crane_nominal": ("tip", "payload", "d"),
    "bifilar_crane_payload_case1_fig7": None,
    "overhead_crane_3d_laus_fig4": None,
    "pendulum_varying_rope_egeland_outer_loop": ("cart", "load", "L"),
    "double_pendulum_crane_vrabel_fig3": ("trolley", "hook", "l1"),
}


@dataclass
class Run:
    """One scenario's page and what it was drawn from."""

    name: str
    page: Path
    rows: list[dict[str, float]]
    scenario: dict[str, object]


def crane_binary() -> Path:
    """The `crane` binary, built in release mode if it is not there yet."""
    binary = Path(os.environ.get("CRANE", ROOT / "target" / "release" / "crane"))
    if "CRANE" not in os.environ:
        subprocess.run(["cargo", "build", "--release", "--quiet", "--bin", "crane"], cwd=ROOT, check=True)
    return binary


@pytest.fixture(scope="session")
def runs() -> Iterator[dict[str, Run]]:
    out = Path(tempfile.mkdtemp(prefix="crane-view-"))
    files = [str(ROOT / "scenarios" / f"{name}.toml") for name in SCENARIOS]
    subprocess.run(
        [str(crane_binary()), "simulate", *files, "--out", str(out), "--html"], check=True, stdout=subprocess.DEVNULL
    )
    result = {}
    for name in SCENARIOS:
        with open(out / f"{name}.csv", newline="") as f:
            rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
        scenario = tomllib.loads((ROOT / "scenarios" / f"{name}.toml").read_text())
        result[name] = Run(name, out / f"{name}.html", rows, scenario)
    yield result
    shutil.rmtree(out)


def browser_options() -> tuple[webdriver.ChromeOptions, str]:
    """Headless Chromium with software WebGL and no background traffic, its logs on, in a new
    profile (whose folder is returned too)."""
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    profile = tempfile.mkdtemp(prefix="crane-chromium-")
    for flag in (
        "--headless=new",
        "--no-sandbox",
        "--disable-gpu",
        "--enable-unsafe-swiftshader",
        "--use-angle=swiftshader",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--window-size=1024,900",
        f"--user-data-dir={profile}",
    ):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    return options, profile


def chromium(options: webdriver.ChromeOptions) -> webdriver.Chrome:
    """Chromium driven by Debian's ChromeDriver."""
    return webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)


@pytest.fixture(scope="session")
def browser() -> Iterator[webdriver.Chrome]:
    options, profile = browser_options()
    driver = chromium(options)
    driver.execute_cdp_cmd("Network.enable", {})
    driver.execute_cdp_cmd(
        "Network.emulateNetworkConditions",
        {"offline": True, "latency": 0, "downloadThroughput": 0, "uploadThroughput": 0},
    )
    yield driver
    driver.quit()
    shutil.rmtree(profile, ignore_errors=True)


def log(browser: webdriver.Chrome, kind: str) -> list[dict[str, Any]]:
    """The entries of the browser's `kind` log since the last read."""
    entries: list[dict[str, Any]] = browser.get_log(kind)  # type: ignore[no-untyped-call]
    return entries


def open_page(browser: webdriver.Chrome, run: Run) -> float:
    """Loads the page and waits for its script; the seconds that took."""
    log(browser, "browser")
    log(browser, "performance")
    start = time.perf_counter()
    browser.get(run.page.as_uri())
    browser.execute_async_script(
        "const done = arguments[arguments.length - 1];"
        "(function wait() { if (window.craneView && window.craneView.ready) done(); else setTimeout(wait, 5); })();"
    )
    return time.perf_counter() - start


def screenshot(browser: webdriver.Chrome) -> Image.Image:
    canvas = browser.find_element(By.CSS_SELECTOR, "#scene canvas")
    # two animation frames, so the scene drawn is the one after the last change
    browser.execute_async_script(
        "const done = arguments[0]; requestAnimationFrame(() => requestAnimationFrame(() => done()));"
    )
    return Image.open(io.BytesIO(canvas.screenshot_as_png)).convert("RGB")


def changed_fraction(a: Image.Image, b: Image.Image) -> float:
    difference = ImageChops.difference(a, b).convert("L").point(lambda v: 255 if v > 16 else 0)
    histogram = difference.histogram()
    return histogram[255] / (a.width * a.height)


def parameters(run: Run, names: list[str], defaults: list[float]) -> list[float]:
    overrides = run.scenario.get("parameters", {})
    assert isinstance(overrides, dict)
    return [float(overrides.get(name, default)) for name, default in zip(names, defaults, strict=True)]


@pytest.mark.parametrize("name", SCENARIOS)
def test_the_page_loads_offline_with_no_console_error(
    browser: webdriver.Chrome, runs: dict[str, Run], name: str
) -> None:
    run = runs[name]
    seconds = open_page(browser, run)
    print(f"{name}: {run.page.stat().st_size / 1e6:.2f} MB, script ready after {seconds:.2f} s")
    assert browser.execute_script("return window.craneView.webgl"), "no WebGL context"
    errors = [entry for entry in log(browser, "browser") if entry["level"] == "SEVERE"]
    assert errors == [], errors
    requested = []
    for entry in log(browser, "performance"):
        message = json.loads(entry["message"])["message"]
        if message["method"] == "Network.requestWillBeSent":
            requested.append(message["params"]["request"]["url"])
    assert requested, "the performance log recorded no request at all"
    assert all(url.startswith(("file:", "data:", "blob:")) for url in requested), requested


@pytest.mark.parametrize("name", SCENARIOS)
def test_the_crane_is_drawn_and_plays(browser: webdriver.Chrome, runs: dict[str, Run], name: str) -> None:
    open_page(browser, runs[name])
    view = "window.craneView"
    browser.execute_script(f"{view}.setTime({view}.start + 0.4 * ({view}.end - {view}.start))")
    drawn = screenshot(browser)
    browser.execute_script(f"{view}.setCraneVisible(false)")
    empty = screenshot(browser)
    browser.execute_script(f"{view}.setCraneVisible(true)")
    assert changed_fraction(drawn, empty) > 0.002, "the crane leaves the scene as it is"

    start = browser.execute_script(f"{view}.setTime({view}.start); return {view}.time")
    before = screenshot(browser)
    browser.find_element(By.ID, "play").click()
    time.sleep(1.0)
    assert browser.execute_script(f"return {view}.playing")
    browser.find_element(By.ID, "play").click()
    after = screenshot(browser)
    now = browser.execute_script(f"return {view}.time")
    assert now > start, (start, now)
    assert changed_fraction(before, after) > 0.0, "playing left the scene as it was"


@pytest.mark.parametrize("name", SCENARIOS)
def test_the_scrubber_and_the_plots_set_the_time(browser: webdriver.Chrome, runs: dict[str, Run], name: str) -> None:
    open_page(browser, runs[name])
    start, end = browser.execute_script("return [window.craneView.start, window.craneView.end]")
    scrubber = browser.find_element(By.ID, "scrubber")
    # a click at three quarters of the slider's width sets about three quarters of the run
    ActionChains(browser).move_to_element_with_offset(scrubber, scrubber.size["width"] // 4, 0).click().perform()
    shown = browser.execute_script("return window.craneView.time")
    assert shown == pytest.approx(float(scrubber.get_attribute("value") or "nan"), abs=1e-9)
    assert start + 0.6 * (end - start) < shown < start + 0.9 * (end - start), (shown, start, end)
    clock = browser.find_element(By.ID, "clock").text
    assert f"t = {shown:.2f} s" in clock, clock
    # a click in the middle of a plot's area jumps to about the middle of the run
    plot = browser.find_element(By.CSS_SELECTOR, "#plots .u-over")
    ActionChains(browser).move_to_element(plot).click().perform()
    shown = browser.execute_script("return window.craneView.time")
    assert shown == pytest.approx((start + end) / 2, abs=0.05 * (end - start))


@pytest.mark.parametrize("name", SCENARIOS)
def test_each_point_is_drawn_where_the_model_puts_it(
    browser: webdriver.Chrome, runs: dict[str, Run], name: str
) -> None:
    run = runs[name]
    model = load_model(ROOT / "models" / f"{run.scenario['model']}.toml")
    positions = ca.Function("visual", [model.q, model.p], [model.visual])
    params = parameters(run, model.parameters, model.defaults)
    open_page(browser, run)
    frames = browser.execute_script("return window.craneView.frameCount")
    points = browser.execute_script("return window.craneView.points")
    assert points == model.visual_points
    times = [row["t"] for row in run.rows]
    rope = SCENARIOS[name]
    for frame in (0, frames // 3, frames - 1):
        t = browser.execute_script(f"return window.craneView.frameTime({frame})")
        browser.execute_script(f"window.craneView.setTime({t})")
        sample = min(range(len(times)), key=lambda k: abs(times[k] - t))
        assert abs(times[sample] - t) < 1e-6, (t, times[sample])
        row = run.rows[sample]
        q = [row[c] for c in model.coordinates]
        expected = positions(q, params).full()
        for k, point in enumerate(points):
            drawn = browser.execute_script(f"return window.craneView.drawnPoint({json.dumps(point)})")
            for axis in range(3):
                assert drawn[axis] == pytest.approx(expected[axis][k], abs=1e-4), (point, t, drawn)
        if rope is not None:
            a, b, coordinate = rope
            ends = [browser.execute_script(f"return window.craneView.drawnPoint({json.dumps(p)})") for p in (a, b)]
            length = math.dist(ends[0], ends[1])
            # a rope is as long as its coordinate says, in either direction: a run that leaves
            # the domain (Vrabel's l1 < 0, reported by the scenario) hangs the load above
            assert length == pytest.approx(abs(row[coordinate]), abs=1e-4), (t, length, row[coordinate])
