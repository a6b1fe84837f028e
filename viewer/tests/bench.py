"""How fast the run pages open in headless Chromium, and how large they are: the longest shipped
run (the knuckle crane's 400 s) and one scenario of each other paper, medians of five loads.

`python3 viewer/tests/bench.py` prints the table; `--write` puts it in docs/performance.md
("Run pages"). Target: the 400 s knuckle-crane page loads and starts playing in under 2 s, and
stays under 5 MB.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from test_page import ROOT, SCENARIOS, browser_options, chromium, crane_binary

HEADING = "## Run pages"
LOADS = 5


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--write", action="store_true", help="write the table into docs/performance.md")
    args = parser.parse_args()
    out = Path(tempfile.mkdtemp(prefix="crane-view-bench-"))
    files = [str(ROOT / "scenarios" / f"{name}.toml") for name in SCENARIOS]
    subprocess.run(
        [str(crane_binary()), "simulate", *files, "--out", str(out), "--html"], check=True, stdout=subprocess.DEVNULL
    )
    options, _ = browser_options()
    driver = chromium(options)
    rows = []
    for name in SCENARIOS:
        page = out / f"{name}.html"
        ready, playing = [], []
        for _ in range(LOADS):
            start = time.perf_counter()
            driver.get(page.as_uri())
            driver.execute_async_script(
                "const done = arguments[arguments.length - 1]; (function wait() {"
                " if (window.craneView && window.craneView.ready) done(); else setTimeout(wait, 1); })();"
            )
            ready.append(time.perf_counter() - start)
            # play, and wait for the first frame drawn at a later time
            driver.execute_async_script(
                "const done = arguments[arguments.length - 1]; const t = craneView.time; craneView.play();"
                "(function wait() { if (craneView.time > t) done(); else requestAnimationFrame(wait); })();"
            )
            playing.append(time.perf_counter() - start)
        frames = driver.execute_script("return window.craneView.frameCount")
        duration = driver.execute_script("return window.craneView.end - window.craneView.start")
        rows.append(
            (name, duration, frames, page.stat().st_size / 1e6, statistics.median(ready), statistics.median(playing))
        )
    driver.quit()
    lines = [
        HEADING,
        "",
        "Produced by `python3 viewer/tests/bench.py --write`: each scenario's page from `crane simulate --html`, "
        f"opened from disk in headless Chromium (software WebGL, SwiftShader) {LOADS} times, medians. "
        "Ready: from the request to the page's script having built the scene; playing: to the first frame drawn "
        "at a later time after `play()`. Target: the 400 s knuckle-crane run plays within 2 s and its page stays "
        "under 5 MB.",
        "",
        "| scenario | run (s) | frames drawn | page (MB) | ready (s) | playing (s) |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for name, duration, frames, size, ready_s, playing_s in rows:
        lines.append(f"| {name} | {duration:.0f} | {frames} | {size:.2f} | {ready_s:.2f} | {playing_s:.2f} |")
    section = "\n".join(lines) + "\n"
    print(section)
    if args.write:
        sys.path.insert(0, str(ROOT / "crane-py"))
        from performance import write_section

        write_section(HEADING, section)
    return 0


if __name__ == "__main__":
    sys.exit(main())
