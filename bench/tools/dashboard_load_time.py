#!/usr/bin/python3
"""Measures how long `trajlab report --html` pages take to open in headless chromium: for each
page, its size, the time from navigation start until the charts of the first view are drawn,
and until every chart is drawn when the page is scrolled through at once (medians of --repeats
fresh loads). Run with /usr/bin/python3 (Debian's selenium). docs/dashboard.md."""

import argparse
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import headless_chromium  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("pages", nargs="+", help="HTML files written by trajlab report --html")
    parser.add_argument("--repeats", type=int, default=5, help="loads per page (default 5)")
    args = parser.parse_args()
    driver = headless_chromium.open_browser()
    try:
        print("| page | size (bytes) | first view drawn (ms), median | min | max "
              "| every chart drawn (ms), median |")
        print("| --- | --- | --- | --- | --- | --- |")
        for page in args.pages:
            times, every = [], []
            for _ in range(args.repeats):
                driver.get("about:blank")
                times.append(headless_chromium.open_page(driver, page))
                headless_chromium.draw_every_chart(driver)
                every.append(driver.execute_script("return performance.now()"))
            errors = headless_chromium.console_errors(driver)
            if errors:
                print(f"{page}: console errors: {errors}", file=sys.stderr)
                return 1
            print(f"| {page} | {os.path.getsize(page)} | {statistics.median(times):.0f} "
                  f"| {min(times):.0f} | {max(times):.0f} | {statistics.median(every):.0f} |")
    finally:
        driver.quit()
    return 0


if __name__ == "__main__":
    sys.exit(main())
