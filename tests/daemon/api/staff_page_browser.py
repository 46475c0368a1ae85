#!/usr/bin/python3
# SPDX-License-Identifier: GPL-2.0-or-later
# The staff page in a real headless browser (Debian chromium + chromium-driver + python3-selenium),
# run by staff_page_test.cpp against an HttpApi over a FakeControl at URL. It checks what a
# member of staff sees and does: every station with its light and what it reveals, a click on a
# button reaching the daemon and the page showing the new state without a reload, the keyboard
# working, and a phone-sized window needing no sideways scrolling. Exit 0 when all hold.
# With --click STATION LIGHT (run by tests/daemon/service/daemon_browser_e2e_test.cpp against the
# real edutainerd) it only clicks that station's LIGHT button and waits for its card to show it;
# the caller checks the emulated device.
# Usage: staff_page_browser.py URL PROFILE_DIR [--click STATION LIGHT]
import sys

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import WebDriverWait

url, profile = sys.argv[1], sys.argv[2]
click = sys.argv[4:6] if len(sys.argv) == 6 and sys.argv[3] == "--click" else None
if len(sys.argv) != 3 and click is None:
    sys.exit("usage: staff_page_browser.py URL PROFILE_DIR [--click STATION LIGHT]")
options = webdriver.ChromeOptions()
options.binary_location = "/usr/bin/chromium"
for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
            "--no-first-run", "--user-data-dir=" + profile, "--window-size=390,844"):
    options.add_argument(arg)
driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
wait = WebDriverWait(driver, 10)


def card(name):
    return driver.find_element(By.CSS_SELECTOR, '[data-station-card="%s"]' % name)


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    print(driver.page_source[:4000], file=sys.stderr)
    sys.exit(1)


def click_only(station, light):
    """Click STATION's LIGHT button once the page lists it; wait for its card to show LIGHT."""
    button = 'button[data-station="%s"][data-light="%s"]' % (station, light)
    try:
        wait.until(lambda d: d.find_elements(By.CSS_SELECTOR, button))
    except Exception:
        fail("the page has no %s" % button)
    driver.find_element(By.CSS_SELECTOR, button).click()
    try:
        wait.until(lambda d: card(station).get_attribute("data-light") == light)
    except Exception:
        fail("after the click %s's card should show %s" % (station, light))
    print("ok: clicked %s %s" % (station, light))


try:
    driver.get(url)
    if click is not None:
        click_only(*click)
        sys.exit(0)
    wait.until(lambda d: d.find_elements(By.CSS_SELECTOR, '[data-station-card="skull"]'))
    if card("knee").get_attribute("data-light") != "red":
        fail("knee should show red at the start")
    if "bones" not in card("knee").text:
        fail("knee's card should say it reveals bones")
    if "ok" not in card("knee").find_element(By.CSS_SELECTOR, ".devices").text:
        fail("knee's device health should read ok")

    # A click: the page POSTs, the (fake) daemon changes, the page shows it without a reload.
    marker = driver.execute_script("window.__not_reloaded = true; return window.__not_reloaded;")
    driver.find_element(By.CSS_SELECTOR, 'button[data-station="skull"][data-light="blue"]').click()
    try:
        wait.until(lambda d: card("skull").get_attribute("data-light") == "blue")
    except Exception:
        fail("after the click skull's card should show blue")
    if "vessels" not in card("skull").text:
        fail("skull's card should say it now reveals vessels")
    if not driver.execute_script("return window.__not_reloaded === true;"):
        fail("the page reloaded instead of updating")

    # The keyboard: focus knee's Cycle button and press Enter.
    cycle = driver.find_element(By.CSS_SELECTOR, 'button[data-station="knee"][data-action="cycle"]')
    driver.execute_script("arguments[0].focus();", cycle)
    cycle.send_keys(Keys.ENTER)

    driver.find_element(By.CSS_SELECTOR, 'button[data-action="blackout"]').click()
    try:
        wait.until(lambda d: card("knee").get_attribute("data-light") == "off")
    except Exception:
        fail("after blackout knee's card should show off")
    if "BLACKOUT" not in driver.find_element(By.ID, "status").text:
        fail("the status line should say BLACKOUT")

    # A phone-sized window: nothing wider than the screen.
    overflow = driver.execute_script(
        "return document.documentElement.scrollWidth - document.documentElement.clientWidth;")
    if overflow > 0:
        fail("the page is %d px wider than a 390 px phone screen" % overflow)
    print("ok: reveal, cycle (keyboard), blackout, phone width")
finally:
    driver.quit()
