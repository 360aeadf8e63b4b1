"""Headless Debian chromium driven by selenium (chromium-driver, python3-selenium; run with
/usr/bin/python3): opens a `trajlab report --html` page and waits until its charts are drawn.
Used by tests/bench/dashboard_browser_test.py and bench/tools/dashboard_load_time.py."""

import pathlib
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"


def open_browser(width=1400, height=1800):
    """A fresh headless chromium with a fixed window and the console log kept."""
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                f"--window-size={width},{height}", "--hide-scrollbars"):
        options.add_argument(arg)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service(executable_path=CHROMEDRIVER), options=options)


def wait_ready(driver, timeout_s=30.0):
    """Waits for window.dashboardReady (no chart being drawn); raises on timeout."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if driver.execute_script("return window.dashboardReady === true"):
            return
        time.sleep(0.05)
    raise TimeoutError(f"the dashboard was not drawn within {timeout_s} s")


def open_page(driver, html_path):
    """Loads the page from file:// and returns the ms from navigation start until the charts of
    the first view are drawn."""
    driver.get(pathlib.Path(html_path).resolve().as_uri())
    wait_ready(driver)
    return driver.execute_script("return window.dashboardReadyMs")


def draw_every_chart(driver, timeout_s=60.0):
    """Scrolls each chart into view (the page draws charts as they come near the window) and
    waits until all are drawn; returns to the top."""
    for chart in driver.find_elements("css selector", ".chart"):
        driver.execute_script("arguments[0].scrollIntoView()", chart)
        end = time.monotonic() + timeout_s
        while not driver.execute_script(
                "return arguments[0].classList.contains('js-plotly-plot') && window.dashboardReady === true",
                chart):
            if time.monotonic() > end:
                raise TimeoutError(f"chart {chart.get_attribute('id')} not drawn within {timeout_s} s")
            time.sleep(0.05)
    driver.execute_script("window.scrollTo(0, 0)")
    wait_ready(driver)


def console_errors(driver):
    """The console messages of level SEVERE since the last call."""
    return [entry["message"] for entry in driver.get_log("browser") if entry["level"] == "SEVERE"]
