"""The page of `foon serve` in headless Chromium, as a person would use it:
type "greek", pick greek salad, see the 25-unit optimal tree (and its schedule), open a unit's
FOON lines, untick an ingredient and see the why-not name it, add what it
asks for, browse around an object step by step, open the experiment table.
Screenshots go to --pictures. Run by scripts/ci-browser.sh."""

import argparse
import os
import re
import subprocess
import sys
import time

from selenium import webdriver
from selenium.common.exceptions import (ElementClickInterceptedException,
                                        StaleElementReferenceException, TimeoutException)
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import Select, WebDriverWait

WAIT = 30  # seconds any one thing may take to appear

checks = []


def check(name, ok, detail=""):
    checks.append((name, bool(ok)))
    print(("ok    " if ok else "FAIL  ") + name + (f": {detail}" if detail and not ok else ""))
    return ok


def start_server(foon, data):
    args = [foon, "serve", "--port", "0"] + (["--data", data] if data else [])
    server = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = server.stdout.readline()
    m = re.search(r"http://\S+", line)
    if not m:
        server.kill()
        sys.exit(f"foon serve printed no address: {line!r} {server.stderr.read()!r}")
    return server, m.group(0).rstrip("/")


def browser():
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for a in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
              "--window-size=1400,900", "--disable-extensions", "--no-first-run"]:
        options.add_argument(a)
    # The Debian driver: Selenium then never looks for one to download.
    return webdriver.Chrome(service=Service(executable_path="/usr/bin/chromedriver"), options=options)


def click_at(d, element):
    """Clicks where a picture's node is drawn (its label lies on top)."""
    ActionChains(d).move_to_element(element).click().perform()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--foon", required=True, help="the foon binary")
    ap.add_argument("--data", required=True, help="the shared data directory")
    ap.add_argument("--pictures", required=True, help="where the screenshots go")
    a = ap.parse_args()
    os.makedirs(a.pictures, exist_ok=True)
    server, url = start_server(a.foon, a.data)
    d = browser()
    wait = WebDriverWait(d, WAIT)
    started = time.monotonic()
    try:
        d.get(url + "/")
        wait.until(lambda d: d.find_element(By.ID, "data-name").text)
        wait.until(lambda d: d.find_elements(By.CSS_SELECTOR, "#kitchen details"))

        # Type "greek", pick greek salad from the suggestions.
        goal = d.find_element(By.ID, "goal")
        goal.send_keys("greek")
        pick = wait.until(lambda d: d.find_element(By.CSS_SELECTOR, '#suggestions li.label[data-label="greek salad"]'))
        objects = d.find_elements(By.CSS_SELECTOR, "#suggestions li.object")
        check("suggestions offer the label and full objects", objects and "greek salad" in objects[0].text)
        pick.click()
        Select(d.find_element(By.ID, "algorithm")).select_by_value("optimal")
        wait.until(lambda d: d.find_elements(By.ID, "units") and d.find_element(By.ID, "units").text == "25 units")
        check("greek salad: a 25-unit optimal tree", "executable" in d.find_element(By.ID, "summary").text)
        motions = d.find_elements(By.CSS_SELECTOR, "#tree-picture g.motion")
        check("the picture has 25 motions", len(motions) == 25, str(len(motions)))
        steps = d.find_elements(By.CSS_SELECTOR, "#steps li")
        check("25 steps in execution order", len(steps) == 25, str(len(steps)))
        check("the address holds the goal", "goal=greek+salad" in d.current_url, d.current_url)
        # The shown tree's schedule on two arms: one bar per unit.
        d.find_element(By.ID, "schedule-run").click()
        bars = wait.until(lambda d: d.find_elements(By.CSS_SELECTOR, "#schedule-picture g.slot"))
        check("the tree's schedule on two arms: 25 bars, optimal", len(bars) == 25
              and "optimal" in d.find_element(By.CSS_SELECTOR, "#schedule-picture text.title").text, str(len(bars)))
        # It opens at a zoom where its labels can be read: fitted to the
        # width (or at the readable scale), scrolled down from the top.
        sizes = d.execute_script("""
            const box = document.getElementById('tree-picture');
            const names = [...box.querySelectorAll('g.object text')].slice(0, 40);
            return {box: box.clientWidth, svg: box.querySelector('svg').getBoundingClientRect().width,
                    top: box.scrollTop, text: Math.min(...names.map(t => t.getBoundingClientRect().height))};""")
        check("the tree opens with readable labels (8 px or more)", sizes["text"] >= 8, str(sizes))
        check("the tree opens fitted to the width or wider", sizes["svg"] >= sizes["box"] - 2 and sizes["top"] == 0, str(sizes))

        # Open a unit's FOON lines: click the first motion of the picture.
        click_at(d, d.find_element(By.CSS_SELECTOR, "#tree-picture g.motion rect"))
        at = wait.until(lambda d: d.find_element(By.CSS_SELECTOR, "#details .at code"))
        lines = d.find_element(By.CSS_SELECTOR, "#details pre.foon-lines").text
        check("a unit's FOON lines with file and line", re.search(r"FOON\.txt:\d+$", at.text), at.text)
        check("the lines are FOON text", lines.startswith("//") and re.search(r"^M\s", lines, re.M), lines[:80])
        d.save_screenshot(os.path.join(a.pictures, "serve-goal.png"))

        # Untick the cucumber: the why-not names it.
        d.find_element(By.ID, "kitchen-filter").send_keys("cucumber")
        box = wait.until(lambda d: next((l for l in d.find_elements(By.CSS_SELECTOR, "#kitchen label.item")
                                         if l.text.strip() == "cucumber (whole)"), None))
        box.find_element(By.TAG_NAME, "input").click()
        why = wait.until(lambda d: d.find_element(By.ID, "why-not").is_displayed() and d.find_element(By.ID, "why-not"))
        blocking = [e.text for e in why.find_elements(By.CSS_SELECTOR, "p a.object-link")]
        check("the why-not names the cucumber", any(b.startswith("cucumber") for b in blocking), str(blocking))
        check("the summary says it cannot be made", "cannot be made" in d.find_element(By.ID, "summary").text)
        check("the kitchen change is in the address", "off=" in d.current_url, d.current_url)
        blocked = d.find_elements(By.CSS_SELECTOR, "#tree-picture g.object.blocking")
        check("cannot be made is drawn: the blocking objects ringed",
              blocked and d.find_element(By.ID, "tree-picture").is_displayed(), str(len(blocked)))
        d.save_screenshot(os.path.join(a.pictures, "serve-why-not.png"))
        d.execute_script("document.getElementById('tree-picture').scrollIntoView()")
        d.save_screenshot(os.path.join(a.pictures, "serve-cannot-make.png"))
        d.execute_script("window.scrollTo(0, 0)")

        # Add everything the why-not asks for: the tree is back.
        d.find_element(By.ID, "add-asked").click()
        wait.until(lambda d: d.find_elements(By.ID, "units") and d.find_element(By.ID, "units").text == "25 units")
        check("adding what the why-not asks for brings the tree back", not d.find_element(By.ID, "why-not").is_displayed())

        # Browse around an object: click the goal in the picture, then
        # "browse around", then one step more.
        click_at(d, d.find_element(By.CSS_SELECTOR, "#tree-picture g.object.goal circle"))
        wait.until(lambda d: d.find_element(By.CSS_SELECTOR, "#details button")).click()
        wait.until(lambda d: "within 1 step of greek salad" in d.find_element(By.ID, "browse-summary").text)
        one = len(d.find_elements(By.CSS_SELECTOR, "#browse-picture g.motion"))
        d.find_element(By.ID, "radius-more").click()
        wait.until(lambda d: "within 2 steps of greek salad" in d.find_element(By.ID, "browse-summary").text)
        two = len(d.find_elements(By.CSS_SELECTOR, "#browse-picture g.motion"))
        check("browse expands step by step", 0 < one < two, f"{one} then {two}")
        d.save_screenshot(os.path.join(a.pictures, "serve-browse.png"))

        # The experiment table: a cell opens its tree.
        d.find_element(By.ID, "tab-experiment").click()
        rows = wait.until(lambda d: d.find_elements(By.CSS_SELECTOR, "#experiment tbody tr"))
        check("the experiment table has a row per goal", len(rows) >= 20, str(len(rows)))
        d.save_screenshot(os.path.join(a.pictures, "serve-experiment.png"))
        cell = next(r for r in rows if r.find_element(By.TAG_NAME, "th").text == "greek salad")
        cell.find_elements(By.CSS_SELECTOR, "td a")[3].click()  # optimal
        wait.until(lambda d: d.find_elements(By.ID, "units") and d.find_element(By.ID, "units").text == "25 units")
        check("a cell opens its tree", d.find_element(By.ID, "view-tree").is_displayed())

        # The address alone brings the view back.
        shared = d.current_url
        d.get("about:blank")
        d.get(shared)
        wait.until(lambda d: d.find_elements(By.ID, "units") and d.find_element(By.ID, "units").text == "25 units")
        check("a shared address shows the same view", True)
    except (TimeoutException, StaleElementReferenceException, ElementClickInterceptedException) as e:
        d.save_screenshot(os.path.join(a.pictures, "serve-failure.png"))
        check("the page answered in time", False, f"{e.msg or 'timed out'} at {d.current_url}")
    finally:
        d.quit()
        server.terminate()
        server.wait(timeout=10)
    failed = sum(1 for _, ok in checks if not ok)
    print(f"browser: {len(checks) - failed} passed, {failed} failed ({time.monotonic() - started:.1f} s)")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
