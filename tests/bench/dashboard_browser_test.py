#!/usr/bin/python3
"""The dashboard in a real browser (issue 16): a small real sweep (one generated home with two
seeds, two random queries each, two variants) with --save-trajectories, its page and the page
comparing it with a second sweep, opened in headless Debian chromium. Checks: no console error;
every chart drawn (Plotly's drawn traces and boxes counted against the data); the drill-down of
a query shows one trajectory per variant; a click on a column header sorts the overview; the
comparison lists matched runs and the runs only in one sweep; a page of bad input (a cut
runs.jsonl and a missing folder) shows both warnings and its charts. Writes screenshot PNGs."""

import argparse
import os
import shutil
import subprocess
import sys

from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import Select


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--trajlab", required=True, help="the trajlab binary")
    parser.add_argument("--source-dir", required=True, help="the source tree (configs/, bench/tools/)")
    parser.add_argument("--work-dir", required=True, help="scratch folder, emptied first")
    parser.add_argument("--screenshots", required=True, help="folder for the PNGs")
    return parser.parse_args()


ARGS = parse_args()
sys.path.insert(0, os.path.join(ARGS.source_dir, "bench", "tools"))
import headless_chromium  # noqa: E402

VARIANTS = ["paper", "paper_uniform"]
FAILURES = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        FAILURES.append(what)


def run(*command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"{' '.join(command)} exited {result.returncode}:\n{result.stdout}{result.stderr}")
    return result.stdout


def make_sweeps(work):
    paper = os.path.join(ARGS.source_dir, "configs", "paper.yaml")
    suite = os.path.join(work, "suite.yaml")
    with open(suite, "w") as f:
        f.write("name: dashboard_browser\n"
                "maps:\n"
                "  - name: flat\n"
                "    generator: {width_m: 6, height_m: 5, rooms_x: 2, rooms_y: 1, obstacle_count: 4}\n"
                "    seeds: [1, 2]\n"
                "queries:\n"
                "  random: {count: 2, seed: 11, min_distance: 2.0}\n"
                "variants:\n"
                f"  - {{config: {paper}}}\n"
                f"  - {{config: {paper}, name: paper_uniform, set: {{timealloc.type: uniform}}}}\n")
    base, other = os.path.join(work, "base"), os.path.join(work, "after")
    run(ARGS.trajlab, "bench", suite, "--out", base, "--no-progress", "--save-trajectories",
        "--html", os.path.join(work, "base.html"))
    # The "after" sweep lacks the second home's runs: the comparison must name them.
    run(ARGS.trajlab, "bench", suite, "--out", other, "--no-progress", "--filter", "flat_s1")
    run(ARGS.trajlab, "report", base, other, "--html", os.path.join(work, "compare.html"))
    # Bad input: the base rows cut inside the last line, and a folder that does not exist.
    partial = os.path.join(work, "partial")
    os.makedirs(partial)
    with open(os.path.join(base, "runs.jsonl"), "rb") as f:
        rows = f.read()
    with open(os.path.join(partial, "runs.jsonl"), "wb") as f:
        f.write(rows[:-100])
    run(ARGS.trajlab, "report", partial, os.path.join(work, "missing"), "--html",
        os.path.join(work, "bad_input.html"))
    return [os.path.join(work, name) for name in ("base.html", "compare.html", "bad_input.html")]


CHART_STATE = """
return Array.from(document.querySelectorAll('.chart')).map((div) => {
  const data = div.data || [];
  const boxes = data.filter((t) => t.type === 'box').reduce((n, t) => n + t.x.length, 0);
  return {id: div.id, traces: data.length,
          drawn: div.querySelectorAll('g.trace').length + div.querySelectorAll('g.hm image').length,
          boxes: boxes, drawn_boxes: div.querySelectorAll('g.trace.boxes path.box').length};
});
"""


def check_charts(driver, page):
    headless_chromium.draw_every_chart(driver)
    charts = driver.execute_script(CHART_STATE)
    check(len(charts) >= 10, f"{page}: {len(charts)} charts on the page")
    for c in charts:
        check(c["traces"] > 0 and c["drawn"] == c["traces"],
              f"{page}: chart {c['id']} drew {c['drawn']} of {c['traces']} traces")
        if c["boxes"]:
            check(c["drawn_boxes"] == c["boxes"],
                  f"{page}: chart {c['id']} drew {c['drawn_boxes']} of {c['boxes']} boxes")


def check_drill_down(driver, expected):
    Select(driver.find_element(By.ID, "drill-select")).select_by_index(1)
    headless_chromium.wait_ready(driver)
    state = driver.execute_script("""
      const map = document.getElementById('drill-map');
      const speed = document.getElementById('drill-speed');
      const lines = Array.from(map.querySelectorAll('g.trace.scatter path.js-line'));
      return {instance: document.getElementById('drill-select').selectedOptions[0].text,
              trajectories: map.data.filter((t) => t.meta === 'trajectory').length,
              scatter: map.data.filter((t) => t.type === 'scatter').length,
              drawn_scatter: map.querySelectorAll('g.trace.scatter').length,
              longest_line: Math.max(...lines.map((p) => ((p.getAttribute('d') || '').match(/L/g) || []).length)),
              boxes: map.querySelectorAll('.layer-above path, .layer-below path').length,
              speed_trajectories: speed.data.filter((t) => t.meta === 'trajectory').length};""")
    check(state["trajectories"] == expected,
          f"drill-down {state['instance']}: {state['trajectories']} trajectories, {expected} variants")
    check(state["drawn_scatter"] == state["scatter"],
          f"drill-down: {state['drawn_scatter']} of {state['scatter']} path/trajectory traces drawn")
    check(state["longest_line"] >= 20, f"drill-down: a trajectory line of {state['longest_line']} segments")
    check(state["boxes"] > 0, f"drill-down: {state['boxes']} corridor box shapes drawn")
    check(state["speed_trajectories"] == expected,
          f"drill-down: {state['speed_trajectories']} speed profiles")


def overview_column(driver, index):
    return driver.execute_script(
        "return Array.from(document.querySelectorAll('#overview-table tbody tr'))"
        f".map((tr) => tr.cells[{index}].dataset.value);")


def check_sorting(driver):
    headers = driver.find_elements(By.CSS_SELECTOR, "#overview-table th")
    index = next(i for i, h in enumerate(headers) if h.text.startswith("total median"))
    before = overview_column(driver, 0)
    headers[index].click()
    ascending_names, ascending = overview_column(driver, 0), [float(v) for v in overview_column(driver, index)]
    headers[index].click()
    descending_names, descending = overview_column(driver, 0), [float(v) for v in overview_column(driver, index)]
    check(ascending == sorted(ascending), f"sorted by total median ascending: {ascending}")
    check(descending == sorted(descending, reverse=True), f"then descending: {descending}")
    check(ascending_names != descending_names and before in (ascending_names, descending_names),
          f"rows reordered: {before} -> {ascending_names} -> {descending_names}")


def texts(driver, selector):
    return driver.execute_script(
        f"return Array.from(document.querySelectorAll('{selector}')).map((e) => e.textContent)")


def check_no_console_error(driver, page):
    errors = headless_chromium.console_errors(driver)
    check(not errors, f"{page}: no console error {errors}")


def screenshot(driver, element_id, path):
    element = driver.find_element(By.ID, element_id)
    driver.execute_script("arguments[0].scrollIntoView()", element)
    headless_chromium.wait_ready(driver)
    element.screenshot(path)
    check(os.path.getsize(path) > 10000, f"screenshot {path} ({os.path.getsize(path)} bytes)")


def main():
    shutil.rmtree(ARGS.work_dir, ignore_errors=True)
    os.makedirs(ARGS.work_dir)
    os.makedirs(ARGS.screenshots, exist_ok=True)
    base_page, compare_page, bad_input_page = make_sweeps(ARGS.work_dir)
    driver = headless_chromium.open_browser()
    try:
        ms = headless_chromium.open_page(driver, base_page)
        print(f"base page drawn after {ms:.0f} ms")
        check_charts(driver, "base")
        check_sorting(driver)
        driver.execute_script("window.scrollTo(0, 0)")
        driver.save_screenshot(os.path.join(ARGS.screenshots, "dashboard_overview.png"))
        screenshot(driver, "distributions", os.path.join(ARGS.screenshots, "dashboard_distributions.png"))
        screenshot(driver, "outcomes", os.path.join(ARGS.screenshots, "dashboard_profile.png"))
        check_drill_down(driver, len(VARIANTS))
        screenshot(driver, "drilldown", os.path.join(ARGS.screenshots, "dashboard_drilldown.png"))
        check_no_console_error(driver, "base")

        headless_chromium.open_page(driver, compare_page)
        check_charts(driver, "compare")
        only = texts(driver, "#comparison .only-in")
        matched = len(texts(driver, "#compare-runs-0 tbody tr"))
        check(matched == 2 * len(VARIANTS) and len(only) == 1 and "flat_s2" in only[0],
              f"comparison: {matched} matched runs listed, {only}")
        screenshot(driver, "comparison", os.path.join(ARGS.screenshots, "dashboard_comparison.png"))
        screenshot(driver, "distributions",
                   os.path.join(ARGS.screenshots, "dashboard_compare_distributions.png"))
        check_no_console_error(driver, "compare")

        headless_chromium.open_page(driver, bad_input_page)
        check_charts(driver, "bad input")
        warnings = texts(driver, ".warning")
        check(len(warnings) == 2 and "partial last line" in warnings[0] and "missing" in warnings[1],
              f"bad input: the page names what it could not read: {warnings}")
        check_no_console_error(driver, "bad input")
    finally:
        driver.quit()
    if FAILURES:
        print(f"{len(FAILURES)} check(s) failed")
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
