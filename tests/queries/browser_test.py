#!/usr/bin/python3
"""End-to-end test of the answering page in a real (headless) Chromium.

Usage:
  browser_test.py HSCOT_BINARY CONFIG WORKDIR   plan CONFIG, export its queries, answer them in the page, import
  browser_test.py HSCOT_BINARY lake WORKDIR     the same on make_lake.py's family of lakes built in Python from P
                                                dicts (PYTHONPATH must hold the compiled module), exported by the CLI
                                                from the result file
  browser_test.py --fixture WORKDIR             the same on the hand-written export of make_fixture.py, without
                                                hscot (no run, export or import)
Options: --all-screenshots also saves a picture of every question in WORKDIR/shots/<id>.png.
  --people L: the people profile's checks, in a 1366x768 viewport: no path longer than L steps; every cell drawn as
  its kind (data-kind, from queries.json), failure terminals never as goals; the pictures and the answer controls
  inside the viewport on every question; the playback driven by its keys; the study's instructions shown as text
  before the first question; the shuffled order recorded in answers.json; then a second round where a skip gives no
  row and "equally good" an equality pair.

Every question is answered with the designed answer of design.json through the page's own controls (mouse clicks,
key presses and dragging, a mix across the questions of each answer kind), the page is reloaded midway (answers must
persist) and at the end (saved orders must come back as the list's order), answers.json is downloaded and compared
with the design, and (with hscot) imported: the learnt reward's held-out regret must be 0.

Exit status: 0 passed, 1 failed, 77 skipped (no selenium, chromium or chromedriver, or Chromium does not start).
Runs with Debian's /usr/bin/python3 (python3-selenium), /usr/bin/chromium and /usr/bin/chromedriver.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

SKIPPED = 77
CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"
REGRET_TOLERANCE = 1e-9
ARROWS = {(1, 0): "ARROW_RIGHT", (0, 1): "ARROW_DOWN", (-1, 0): "ARROW_LEFT", (0, -1): "ARROW_UP"}
CHOICE_KEYS = {"A": "a", "B": "b", "equal": "e"}
ORDER_METHODS = ("buttons", "keys", "drag")  # how an order question's moves are made, in turn


class Failure(Exception):
    """A failed check; its message is the one-line report."""


def skip(reason):
    print("SKIP: " + reason)
    sys.exit(SKIPPED)


def check(condition, message):
    if not condition:
        raise Failure(message)


def heldout_regret(learned):
    """The held-out regret of the reward learnt from the answers, from `hscot answers import`'s output."""
    try:
        return learned["truth"]["heldout"]["mean_regret"]
    except (KeyError, TypeError):
        raise Failure("learned.json has no truth.heldout.mean_regret")


def load_json(path):
    try:
        return json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise Failure("cannot read %s: %s" % (path, e))


def run(command, timeout):
    """Run an hscot command; a failure reports its last line of error output."""
    started = time.monotonic()
    try:
        done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=timeout)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise Failure("`%s` did not run: %s" % (" ".join(command), e))
    if done.returncode != 0:
        lines = (done.stderr.strip() or done.stdout.strip() or "(no output)").splitlines()
        raise Failure("`%s` exited %d: %s" % (" ".join(command), done.returncode, lines[-1]))
    print("ran %s (%.1f s)" % (" ".join(command[:3]), time.monotonic() - started))


def without_seconds(entry):
    return {k: v for k, v in entry.items() if k != "seconds"}


def answer_kind(query):
    """The query's answer kind ("action-or-path", "choice", "stop", "path", "order"): what the page answers by."""
    answer = query.get("answer")
    return answer.get("kind", "") if isinstance(answer, dict) else ""


def order_labels(query):
    """The labels an order question puts in order: answer.labels, else the trajectories' labels."""
    labels = query.get("answer", {}).get("labels")
    return list(labels) if isinstance(labels, list) else [t.get("label") for t in query.get("trajectories", [])]


# ---------------------------------------------------------------------------------------------------------------
# The browser
# ---------------------------------------------------------------------------------------------------------------

def mulberry32_order(ids, seed):
    """The page's shuffle (index.html): Fisher-Yates driven by mulberry32(seed)."""
    a = seed & 0xFFFFFFFF
    out = list(ids)

    def imul(x, y):
        return (x * y) & 0xFFFFFFFF

    def random():
        nonlocal a
        a = (a + 0x6D2B79F5) & 0xFFFFFFFF
        t = a
        t = imul(t ^ (t >> 15), t | 1)
        t ^= (t + imul(t ^ (t >> 7), t | 61)) & 0xFFFFFFFF
        return ((t ^ (t >> 14)) & 0xFFFFFFFF) / 4294967296.0

    for i in range(len(out) - 1, 0, -1):
        j = int(random() * (i + 1))
        out[i], out[j] = out[j], out[i]
    return out


def cell_kind(state):
    """The kind a queries.json state is drawn as (states[s][5]; older files: terminal or floor)."""
    return state[5] if len(state) > 5 else ("terminal" if state[3] else "floor")


def start_browser(webdriver, workdir, downloads):
    from selenium.webdriver.chrome.service import Service
    from selenium.common.exceptions import WebDriverException

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage", "--window-size=1280,1000",
                 "--user-data-dir=" + str(workdir / "chrome-profile")]:
        options.add_argument(flag)
    options.add_experimental_option("prefs", {"download.default_directory": str(downloads),
                                              "download.prompt_for_download": False,
                                              "download.directory_upgrade": True})
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    try:
        driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    except (WebDriverException, OSError) as e:
        skip("Chromium does not start: " + (str(e).strip().splitlines() or ["?"])[0])
    for command in ["Browser.setDownloadBehavior", "Page.setDownloadBehavior"]:
        try:
            driver.execute_cdp_cmd(command, {"behavior": "allow", "downloadPath": str(downloads)})
        except WebDriverException:
            pass
    driver.set_window_size(1280, 1000)
    return driver


def laptop_viewport(driver):
    """A 1366 x 768 viewport (a laptop's window), whatever the window's frame."""
    driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                           {"width": 1366, "height": 768, "deviceScaleFactor": 1, "mobile": False})


class Page:
    """The answering page, driven like a person: clicks and key presses."""

    def __init__(self, driver, url, queries):
        from selenium.webdriver.common.by import By
        from selenium.webdriver.common.keys import Keys
        from selenium.webdriver.common.action_chains import ActionChains
        self.driver, self.url, self.By, self.Keys, self.ActionChains = driver, url, By, Keys, ActionChains
        self.queries = queries["queries"]
        self.envs = {e["environment"]: e for e in queries["environments"]}

    def open(self):
        self.driver.get(self.url)
        self.wait_ready()

    def intro_shown(self):
        found = self.driver.find_elements(self.By.ID, "intro")
        return bool(found) and found[0].is_displayed()

    def stored_answers(self):
        """How many answers the browser process holds for this page (DevTools DOMStorage, not the page's own view),
        or None when the protocol cannot tell."""
        try:
            items = self.driver.execute_cdp_cmd("DOMStorage.getDOMStorageItems", {
                "storageId": {"securityOrigin": "file://", "isLocalStorage": True}})["entries"]
        except Exception:  # noqa: BLE001 - an older Chromium or driver: no way to look
            return None
        for key, value in items:
            if key.startswith("hscot-answers-"):
                return len(json.loads(value).get("answers", {}))
        return 0

    def reload(self, answered=None):
        # The page saves every answer to localStorage at once, but Chromium hands a page's storage writes to its
        # browser process asynchronously: under load a reload could start the new document before they arrived
        # (seen as an empty progress). So wait, bounded, until the browser process holds `answered` answers.
        if answered is not None:
            deadline = time.monotonic() + 10
            while self.stored_answers() not in (None, answered) and time.monotonic() < deadline:
                time.sleep(0.05)
        self.driver.get("about:blank")
        self.driver.get(self.url)
        self.wait_ready()

    def wait_ready(self):
        from selenium.webdriver.support.ui import WebDriverWait
        WebDriverWait(self.driver, 10).until(
            lambda d: d.find_element(self.By.ID, "query-id").text.strip() != "" or self.intro_shown())

    def find(self, css):
        found = self.driver.find_elements(self.By.CSS_SELECTOR, css)
        check(found, "the page has no element %s (question %s)" % (css, self.text("query-id")))
        return found[0]

    def click(self, css):
        element = self.find(css)
        check(element.is_enabled(), "%s is disabled (question %s)" % (css, self.text("query-id")))
        element.click()

    def key(self, *keys):
        self.ActionChains(self.driver).send_keys(*keys).perform()

    def ctrl(self, key):
        self.ActionChains(self.driver).key_down(self.Keys.CONTROL).send_keys(key).key_up(self.Keys.CONTROL).perform()

    def arrow(self, dx, dy):
        self.key(getattr(self.Keys, ARROWS[(dx, dy)]))

    def text(self, element_id):
        found = self.driver.find_elements(self.By.ID, element_id)
        return found[0].text.strip() if found else ""

    def attribute(self, element_id, name):
        return self.find("#" + element_id).get_attribute(name)

    def answered(self):
        words = self.text("progress").split()
        check(len(words) >= 3 and words[0].isdigit(), "unexpected progress text %r" % self.text("progress"))
        return int(words[0])

    def pressed(self, css):
        # Read in one script: the playback redraws its bar while it runs, so a found element can go stale.
        return self.driver.execute_script(
            "const e = document.querySelector(arguments[0]); return !!e && e.getAttribute('aria-pressed') === 'true';",
            css)

    # --- answering ------------------------------------------------------------------------------------------

    def walk(self, query, path, use_arrows):
        """Walk path from its start: an arrow key where it names the move unambiguously, else the action button."""
        env = self.envs[query["environment"]]
        states, moves = env["states"], env["moves"]
        for t, a in enumerate(path["actions"]):
            s, n = path["states"][t], path["states"][t + 1]
            check(moves[s][a] == n, "%s: the designed path's step %d (%d -> %d by action %d) is not `moves` (%d)"
                  % (query["id"], t, s, n, a, moves[s][a]))
            d = (states[n][0] - states[s][0], states[n][1] - states[s][1])
            toward = [b for b, m in enumerate(moves[s])
                      if m >= 0 and (states[m][0] - states[s][0], states[m][1] - states[s][1]) == d]
            if use_arrows and d in ARROWS and toward == [a]:
                self.arrow(*d)
            else:
                self.click('button[data-action="%d"]' % a)

    def confirm(self, by_key):
        if by_key:
            self.key(self.Keys.ENTER)
        else:
            self.click("#confirm")

    def order_shown(self):
        """The labels of the order list, top (best) first."""
        items = self.driver.find_elements(self.By.CSS_SELECTOR, "#order-list li.order-item")
        return [item.get_attribute("data-label") for item in items]

    def move_in_order(self, query, label, by, method):
        """Move label one place up (by -1) or down (+1) in the list: its button, its key and an arrow, or a drag."""
        qid, before = query["id"], self.order_shown()
        at = before.index(label)
        want = list(before)
        want.insert(at + by, want.pop(at))
        item = '#order-list li[data-label="%s"]' % label
        if method == "keys" and order_labels(query).index(label) >= 9:
            method = "buttons"  # only the first nine paths have a number key
        if method == "buttons":
            button = self.find('%s button[data-move="%s"]' % (item, "up" if by < 0 else "down"))
            name = button.get_attribute("aria-label") or ""
            check("path %s" % label in name and "place %d of %d" % (at + 1, len(before)) in name,
                  "%s: the move button of %s is labelled %r" % (qid, label, name))
            check(button.is_enabled(), "%s: the move button of %s is disabled" % (qid, label))
            button.click()
        elif method == "keys":
            k = order_labels(query).index(label)
            self.key(str(k + 1))
            check(self.find(item).get_attribute("aria-current") == "true",
                  "%s: key %d did not pick path %s" % (qid, k + 1, label))
            self.key(self.Keys.ARROW_UP if by < 0 else self.Keys.ARROW_DOWN)
        else:  # drag by the grip, let go beyond the middle of the neighbour
            grip = self.find(item + " .grip")
            neighbour = self.find('#order-list li[data-label="%s"]' % before[at + by])
            beyond = int(round(neighbour.rect["height"] * 0.25)) * (1 if by > 0 else -1)
            (self.ActionChains(self.driver).click_and_hold(grip).move_by_offset(0, 8 * by)
             .move_to_element_with_offset(neighbour, 0, beyond).release().perform())
        shown = self.order_shown()
        check(shown == want, "%s: moving %s %s by %s gives %s, not %s"
              % (qid, label, "up" if by < 0 else "down", method, shown, want))
        said = self.find("#announce").get_attribute("textContent") or ""
        check("Path %s moved" % label in said and "place %d" % (at + by + 1) in said,
              "%s: the move was announced as %r" % (qid, said))

    def order(self, query, order, turn):
        """Put the list in the designed order (a move down, then up moves into place; the methods take turns) and
        save it: the button on even turns, Enter on odd ones."""
        qid, labels, before = query["id"], order_labels(query), self.answered()
        check(self.order_shown() == labels, "%s: the list starts as %s, not %s" % (qid, self.order_shown(), labels))
        check(sorted(order) == sorted(labels), "%s: the designed order %s is not of %s" % (qid, order, labels))
        step = 0

        def move(label, by):
            nonlocal step
            self.move_in_order(query, label, by, ORDER_METHODS[(turn + step) % len(ORDER_METHODS)])
            step += 1

        move(labels[0], 1)  # both directions are used
        for place, label in enumerate(order):
            while self.order_shown().index(label) > place:
                move(label, -1)
        check(self.order_shown() == order, "%s: the list reads %s, not %s" % (qid, self.order_shown(), order))
        check(self.answered() == before, "%s: moving the paths saved an answer" % qid)
        check(self.attribute("answer-status", "data-draft") == "true",
              "%s: the moved order is not shown as unsaved: %r" % (qid, self.text("answer-status")))
        if turn % 2 == 0:
            self.click("#save-order")
        else:
            self.key(self.Keys.ENTER)
        self.check_order_shown(query, order)

    def check_order_shown(self, query, order):
        """The saved order in the list and in words."""
        said = "Your answer: %s (best first)." % ", ".join(order)
        check(self.order_shown() == order and self.text("answer-status").startswith(said),
              "%s: the page shows the order %s and %r, not %s" % (query["id"], self.order_shown(),
                                                                 self.text("answer-status"), said))

    def answer(self, query, designed, turn):
        """Answer query with the designed entry; turn alternates mouse and keyboard between questions of a kind."""
        m = answer_kind(query)
        even = turn % 2 == 0
        if m == "action-or-path" and "action" in designed:
            if self.pressed("#mode-path"):
                self.click("#mode-action")
            a = designed["action"]
            if even or a >= 9:
                self.click('button[data-action="%d"]' % a)
            else:
                self.key(str(a + 1))
        elif m == "action-or-path" and "path" in designed:
            if not self.pressed("#mode-path"):
                if even:
                    self.key("p")
                else:
                    self.click("#mode-path")
            check(self.pressed("#mode-path"), "%s: the path mode did not switch on" % query["id"])
            self.walk(query, designed["path"], use_arrows=not even)
            self.confirm(by_key=even)
        elif m == "choice":
            c = designed["choice"]
            if even:
                self.key(CHOICE_KEYS[c])
            else:
                self.click('button[data-choice="%s"]' % c)
        elif m == "stop":
            t = designed["stop"]
            if t == "never" and even:
                self.click("#stop-never")
            elif t == "never":
                self.key("n")
            else:
                # The playback's step keys (".") or the arrow keys; the first press marks `first`.
                first = query["answer"].get("first", 0)
                self.key(*["." if even else self.Keys.ARROW_RIGHT] * (t - first + 1))
                marked = self.text("marker-text")
                want = "Marked: the robot stops after %d step%s." % (t, "" if t == 1 else "s")
                check(marked == want, "%s: the stop marker reads %r, not %r" % (query["id"], marked, want))
                check(self.find("#play-range").get_attribute("value") == str(t),
                      "%s: the timeline shows step %s, not %d" % (query["id"],
                                                                 self.find("#play-range").get_attribute("value"), t))
                if even:
                    self.click("#stop-here")
                else:
                    self.key(self.Keys.ENTER)
        elif m == "path" and designed.get("keep") is True:
            if even:
                self.key("k")
            else:
                self.click("#keep")
        elif m == "path" and "path" in designed:
            self.walk(query, designed["path"], use_arrows=True)
            self.confirm(by_key=not even)
        elif m == "order" and "order" in designed:
            self.order(query, designed["order"], turn)
        else:
            raise Failure("%s: no way to give the designed answer %s to a %s question (answer kind %r)"
                          % (query["id"], json.dumps(designed), query.get("modality"), m))

    def next(self, turn):
        """Go to the next question: the button, PageDown or ]."""
        if turn % 3 == 0:
            self.click("#next")
        else:
            self.key(self.Keys.PAGE_DOWN if turn % 3 == 1 else "]")

    # --- the people profile's checks ---------------------------------------------------------------------------

    def check_fits(self, query):
        """The pictures, the playback bar and every answer control inside the viewport, with no scrolling."""
        box = self.driver.execute_script("""
            const bottom = (e) => e.getBoundingClientRect().bottom;
            const shown = (e) => e.offsetParent !== null;
            const controls = [...document.querySelectorAll('#controls button, #timeline button, #timeline input')]
                .filter(shown);
            return {pictures: bottom(document.getElementById('pictures')), scrolled: window.scrollY,
                    controls: Math.max(0, ...controls.map(bottom)), right: Math.max(0, ...controls.map(
                        (e) => e.getBoundingClientRect().right)), width: innerWidth, height: innerHeight};""")
        check(box["scrolled"] == 0, "%s: the page is scrolled by %r" % (query["id"], box["scrolled"]))
        for part in ["pictures", "controls"]:
            check(box[part] <= box["height"], "%s: the %s reach %.0f px, below the %d px viewport"
                  % (query["id"], part, box[part], box["height"]))
        check(box["right"] <= box["width"], "%s: the controls reach %.0f px, right of the %d px viewport"
              % (query["id"], box["right"], box["width"]))

    def check_kinds(self, query):
        """Every cell of the pictures drawn as its kind in queries.json; failure terminals never as goals."""
        env = self.envs[query["environment"]]
        want = {}
        order = ["goal", "failure", "hazard", "terminal", "floor"]
        for state in env["states"]:
            key, kind = (state[0], state[1]), cell_kind(state)
            want[key] = kind if key not in want or order.index(kind) < order.index(want[key]) else want[key]
        cells = self.driver.execute_script("""
            const svg = document.querySelector('#pictures svg.map');
            return [...svg.querySelectorAll('rect.cell')].map((r) => [Number(r.dataset.x), Number(r.dataset.y),
                                                                       r.dataset.kind]);""")
        check(len(cells) == env["width"] * env["height"], "%s: %d cells drawn, not %d x %d"
              % (query["id"], len(cells), env["width"], env["height"]))
        for x, y, kind in cells:
            expected = want.get((x, y), "wall")
            check(kind == expected, "%s: cell (%d, %d) is drawn as %r, not %r" % (query["id"], x, y, kind, expected))
        legend = self.find("#legend").text
        for kind, words in [("failure", "failure"), ("goal", "goal")]:
            if kind in want.values():
                check(words in legend, "%s: the legend does not name the %s cells: %r" % (query["id"], kind, legend))
        return sum(1 for kind in want.values() if kind == "failure")

    def check_playback(self, query):
        """The playback keys: a step back, a step on, then play to the end (bounded, not timed)."""
        if not self.driver.find_elements(self.By.ID, "play-range") or answer_kind(query) == "stop":
            return False
        n = int(self.find("#play-range").get_attribute("max"))
        self.key(",")
        check(self.text("play-text") == "Step %d of %d." % (n - 1, n),
              "%s: after ',' the playback reads %r" % (query["id"], self.text("play-text")))
        self.key(".")
        check(self.text("play-text").startswith("The whole path"),
              "%s: after '.' the playback reads %r" % (query["id"], self.text("play-text")))
        self.key(" ")
        check(self.pressed("#play"), "%s: Space did not start the playback" % query["id"])
        deadline = time.monotonic() + 30
        while self.pressed("#play") and time.monotonic() < deadline:
            time.sleep(0.1)
        check(not self.pressed("#play") and self.driver.execute_script(
            "return document.getElementById('play-text').textContent").startswith("The whole path"),
              "%s: the playback did not reach the end: %r" % (query["id"], self.text("play-text")))
        return True

    def console_errors(self):
        """Errors in the browser console, or None when the driver cannot read the console."""
        try:
            entries = self.driver.get_log("browser")
        except Exception:  # the log is optional in WebDriver
            return None
        return [e.get("message", "") for e in entries if e.get("level") == "SEVERE"]


# ---------------------------------------------------------------------------------------------------------------
# The test
# ---------------------------------------------------------------------------------------------------------------

def check_intro(page, queries):
    """The study's instructions and consent before the first question, as text; then start."""
    study = queries.get("study")
    if not study or not (study.get("instructions", "").strip() or study.get("consent", "").strip()):
        check(not page.intro_shown(), "the page shows instructions, but the export has none")
        return
    check(page.intro_shown(), "the page does not show the study's instructions before the first question")
    shown = page.find("#intro").get_attribute("textContent")
    for part in (study["instructions"] + "\n\n" + study["consent"]).split("\n\n"):
        check(part.strip() in shown, "the instructions lack %r" % part.strip())
    markup = page.driver.find_elements(page.By.CSS_SELECTOR, "#intro b, #intro script")
    check(not markup, "the study's text was read as HTML")
    page.click("#start")
    check(not page.intro_shown(), "the instructions stay after \"Start\"")


def answer_everything(page, queries, design, workdir, all_screenshots, people=None):
    by_id = {q["id"]: q for q in queries["queries"]}
    designed = {a["id"]: a for a in design["answers"]}
    check(list(by_id) == [a["id"] for a in design["answers"]],
          "design.json's answers are not one per question in query order")
    page.open()
    if all_screenshots and page.intro_shown():
        (workdir / "shots").mkdir(exist_ok=True)
        page.driver.save_screenshot(str(workdir / "shots" / "intro.png"))
    if people is not None:
        check_intro(page, queries)
    # The questions in the order the page shows them (the study's shuffle, or query order).
    questions = []
    for i in range(len(by_id)):
        page.click('#query-list button[data-index="%d"]' % i)
        check(page.text("query-id") in by_id, "question %d shows %r" % (i + 1, page.text("query-id")))
        questions.append(by_id[page.text("query-id")])
    check(sorted(q["id"] for q in questions) == sorted(by_id), "the page does not show every question once")
    shuffled = bool(queries.get("study", {}).get("shuffle"))
    check(shuffled or [q["id"] for q in questions] == list(by_id), "the page shuffled an export without a study")
    page.click('#query-list button[data-index="0"]')
    failures = played = 0
    if people is not None:
        for q in questions:
            for t in q.get("trajectories", []):
                check(len(t["actions"]) <= people, "%s: a path of %d steps, more than L = %d"
                      % (q["id"], len(t["actions"]), people))
            length = q.get("answer", {}).get("max_length")
            check(length is None or length <= people, "%s: answers of up to %r steps, more than L = %d"
                  % (q["id"], length, people))
    check(page.answered() == 0, "a fresh page shows %r" % page.text("progress"))
    check(page.text("progress") == "0 of %d answered" % len(questions), "progress reads %r" % page.text("progress"))

    # Typing in the respondent field must not answer anything ("b", "e", "s" are keys of the page).
    page.click("#respondent")
    page.key("browser test, best seen")
    page.click("#prompt")  # the focus leaves the field
    check(page.answered() == 0, "typing the respondent's name answered a question")

    turns = {}
    midway = len(questions) // 2
    query_shot = False
    for i, q in enumerate(questions):
        check(page.text("query-id") == q["id"], "question %d shows %r, not %s" % (i + 1, page.text("query-id"),
                                                                                   q["id"]))
        kind = answer_kind(q) + ("-path" if "path" in designed[q["id"]] else "")
        turn = turns.get(kind, 0)
        turns[kind] = turn + 1
        if people is not None:
            page.check_fits(q)
            failures += page.check_kinds(q)
            if not played:
                played = page.check_playback(q)
        before = page.answered()
        page.answer(q, designed[q["id"]], turn)
        check(page.answered() == before + 1, "%s: progress is %r after answering" % (q["id"], page.text("progress")))
        check(page.attribute("answer-status", "data-saved") == "true" and
              page.attribute("answer-status", "data-draft") == "false",
              "%s: the answer is not shown as saved: %r" % (q["id"], page.text("answer-status")))
        if all_screenshots:
            (workdir / "shots").mkdir(exist_ok=True)
            page.driver.save_screenshot(str(workdir / "shots" / ("%s.png" % q["id"])))
        if not query_shot and q.get("trajectories"):
            page.driver.save_screenshot(str(workdir / "screenshot-query.png"))
            query_shot = True
        if i + 1 == midway:
            progress = page.text("progress")
            page.reload(page.answered())
            check(page.text("progress") == progress,
                  "after a reload the progress is %r, not %r" % (page.text("progress"), progress))
            check(page.text("query-id") == q["id"], "after a reload the page shows %r, not %s"
                  % (page.text("query-id"), q["id"]))
        if i + 1 < len(questions):
            page.next(i)
    check(page.text("progress") == "%d of %d answered" % (len(questions), len(questions)),
          "at the end the progress reads %r" % page.text("progress"))
    if people is not None:
        check(played, "no question could be played back")
        if any(cell_kind(st) == "failure" for env in queries["environments"] for st in env["states"]):
            check(failures > 0, "the environments have failure cells, but no picture showed one")

    # Going back shows the saved answer; "Clear answers", dismissed, keeps everything.
    if len(questions) > 1:
        page.key("[")
        check(page.text("query-id") == questions[-2]["id"], "[ did not go to the previous question")
    page.click("#clear")
    from selenium.webdriver.support.ui import WebDriverWait
    from selenium.webdriver.support import expected_conditions
    WebDriverWait(page.driver, 5).until(expected_conditions.alert_is_present())
    page.driver.switch_to.alert.dismiss()
    check(page.answered() == len(questions), "dismissing \"Clear answers\" cleared answers")
    page.driver.save_screenshot(str(workdir / "screenshot.png"))

    # After a reload, a saved order is the list's order again.
    ordered = [i for i, q in enumerate(questions) if answer_kind(q) == "order"]
    if ordered:
        page.reload(page.answered())
        check(page.answered() == len(questions), "after the last reload the progress is %r" % page.text("progress"))
        for i in ordered:
            page.click('#query-list button[data-index="%d"]' % i)
            check(page.text("query-id") == questions[i]["id"], "the list did not go to %s" % questions[i]["id"])
            page.check_order_shown(questions[i], designed[questions[i]["id"]]["order"])
    return questions


def download_answers(page, downloads, timeout=20):
    page.ctrl("s")
    target = downloads / "answers.json"
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        partial = list(downloads.glob("*.crdownload"))
        if target.exists() and not partial and target.stat().st_size > 0:
            return load_json(target)
        time.sleep(0.1)
    present = sorted(p.name for p in downloads.iterdir()) if downloads.exists() else []
    raise Failure("answers.json was not downloaded within %d s (downloads: %s)" % (timeout, present or "none"))


def check_answers(answers, queries, design, shown=None):
    check(answers.get("format") == "hscot-answers" and answers.get("version") == 1,
          "answers.json has format %r version %r" % (answers.get("format"), answers.get("version")))
    check(answers.get("export_id") == queries["export_id"],
          "answers.json has export_id %r, not %r" % (answers.get("export_id"), queries["export_id"]))
    check(answers.get("respondent") == "browser test, best seen",
          "answers.json has respondent %r" % answers.get("respondent"))
    extra = set(answers) - {"format", "version", "export_id", "respondent", "order_seed", "shown_order", "answers"}
    check(not extra, "answers.json has unexpected keys %s" % sorted(extra))
    if queries.get("study", {}).get("shuffle"):
        ids = [q["id"] for q in queries["queries"]]
        check(answers.get("shown_order") == [q["id"] for q in shown],
              "answers.json's shown_order %r is not the page's order" % answers.get("shown_order"))
        check(isinstance(answers.get("order_seed"), int) and mulberry32_order(ids, answers["order_seed"]) ==
              answers["shown_order"], "shown_order is not the shuffle of order_seed %r" % answers.get("order_seed"))
    else:
        check("shown_order" not in answers, "answers.json records a shuffle the page did not make")
    got, want = answers.get("answers", []), design["answers"]
    for entry in got:
        seconds = entry.get("seconds")
        check(isinstance(seconds, (int, float)) and seconds >= 0 and abs(seconds * 10 - round(seconds * 10)) < 1e-9,
              "%s: seconds is %r, not a number >= 0 rounded to 0.1" % (entry.get("id"), seconds))
    got = {e.get("id"): without_seconds(e) for e in got}
    want = [without_seconds(e) for e in want]
    for w in want:
        g = got.get(w["id"])
        check(g == w, "%s: answers.json has %s, the design %s" % (w["id"], json.dumps(g), json.dumps(w)))
    check(len(got) == len(want), "answers.json has %d answers, the design %d" % (len(got), len(want)))


def skip_and_equal(page, questions, design, downloads, hscot, study, workdir):
    """A second round: "equally good" on a comparison, "skip" on another question; the import must give the equal
    answer its pair of rows v, -v and the skip none. (Attention checks are scored, not learnt from: not those.)"""
    checks = set(design.get("attention_checks", []))
    choice = next((i for i, q in enumerate(questions) if answer_kind(q) == "choice" and q["id"] not in checks), None)
    check(choice is not None, "the export has no comparison to answer \"equally good\"")
    other = next(i for i in range(len(questions)) if i != choice)
    page.click('#query-list button[data-index="%d"]' % choice)
    page.key("e")
    check(page.pressed('button[data-choice="equal"]'), "%s: 'e' did not answer equally good" % questions[choice]["id"])
    page.click('#query-list button[data-index="%d"]' % other)
    page.key("x")
    check(page.pressed("#skip") and page.text("answer-status").startswith("You skipped"),
          "%s: 'x' did not skip: %r" % (questions[other]["id"], page.text("answer-status")))
    (downloads / "answers.json").rename(downloads / "answers-designed.json")
    answers = download_answers(page, downloads)
    entries = {e["id"]: e for e in answers["answers"]}
    check(entries[questions[other]["id"]].get("skip") is True, "answers.json does not record the skip")
    check(entries[questions[choice]["id"]].get("choice") == "equal", "answers.json does not record the equal answer")
    learned_path = workdir / "learned-skip.json"
    run([hscot, "answers", "import", str(study), str(downloads / "answers.json"), "--out", str(learned_path)],
        timeout=600)
    learned = {a["id"]: a for a in load_json(learned_path)["answers"]}
    skipped, equal = learned[questions[other]["id"]], learned[questions[choice]["id"]]
    check(skipped["answer"].get("skip") is True and skipped["rows"] == [],
          "the skip gave rows: %s" % json.dumps(skipped["rows"]))
    check(len(equal["rows"]) == 2 and all(abs(a + b) < 1e-12 for a, b in zip(*equal["rows"])),
          "\"equally good\" did not give an equality pair v, -v: %s" % json.dumps(equal["rows"]))


def prepare(workdir):
    """A clean WORKDIR: only what this test writes is removed."""
    workdir.mkdir(parents=True, exist_ok=True)
    for name in ["results", "study", "downloads", "chrome-profile", "shots"]:
        shutil.rmtree(workdir / name, ignore_errors=True)
    for name in ["learned.json", "learned-skip.json", "screenshot.png", "screenshot-query.png"]:
        (workdir / name).unlink(missing_ok=True)
    (workdir / "downloads").mkdir()


def main():
    parser = argparse.ArgumentParser(description="End-to-end test of the answering page in headless Chromium.")
    parser.add_argument("args", nargs="*", metavar="HSCOT_BINARY CONFIG WORKDIR")
    parser.add_argument("--fixture", metavar="WORKDIR", help="answer make_fixture.py's export; no hscot")
    parser.add_argument("--all-screenshots", action="store_true", help="also WORKDIR/shots/<id>.png per question")
    parser.add_argument("--people", type=int, metavar="L", help="the people profile's checks (paths of <= L steps)")
    options = parser.parse_args()
    if options.fixture is None and len(options.args) != 3:
        parser.error("give HSCOT_BINARY CONFIG WORKDIR, or --fixture WORKDIR")
    if options.fixture is not None and options.args:
        parser.error("--fixture takes no other arguments")

    try:
        from selenium import webdriver
    except ImportError as e:
        skip("selenium cannot be imported (%s); install python3-selenium" % e)
    for program in [CHROMIUM, CHROMEDRIVER]:
        if not os.access(program, os.X_OK):
            skip("%s is missing" % program)

    started = time.monotonic()
    workdir = Path(options.fixture if options.fixture is not None else options.args[2]).resolve()
    study, downloads = workdir / "study", workdir / "downloads"
    driver = None
    try:
        prepare(workdir)
        if options.fixture is not None:
            sys.path.insert(0, str(Path(__file__).resolve().parent))
            sys.dont_write_bytecode = True  # no __pycache__ in the source tree
            import make_fixture
            make_fixture.write_fixture(study)
        else:
            hscot, config = options.args[0], options.args[1]
            if config == "lake":  # a family built in Python from P dicts, run through the module
                done = subprocess.run([sys.executable, str(Path(__file__).resolve().parent / "make_lake.py"),
                                       str(workdir / "results")], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                      text=True, timeout=600)
                check(done.returncode == 0, "make_lake.py failed: %s" % (done.stderr.strip().splitlines() or ["?"])[-1])
            else:
                run([hscot, "run", config, "--out", str(workdir / "results"), "--threads", "2"], timeout=1800)
            seeds = sorted(p for p in (workdir / "results").rglob("seed_*.json")
                           if not p.name.endswith(".timings.json"))
            check(len(seeds) == 1, "expected one seed_*.json under %s, found %d" % (workdir / "results", len(seeds)))
            run([hscot, "queries", "export", str(seeds[0]), "--method", "hscot", "--out", str(study)], timeout=600)
        for name in ["queries.json", "design.json", "index.html"]:
            check((study / name).is_file(), "the export has no %s" % name)
        queries, design = load_json(study / "queries.json"), load_json(study / "design.json")
        check(design.get("export_id") == queries.get("export_id"), "design.json and queries.json differ in export_id")

        driver = start_browser(webdriver, workdir, downloads)
        if options.people is not None:
            laptop_viewport(driver)
        page = Page(driver, (study / "index.html").as_uri(), queries)
        shown = answer_everything(page, queries, design, workdir, options.all_screenshots, options.people)
        answers = download_answers(page, downloads)
        check_answers(answers, queries, design, shown)

        if options.fixture is None:
            learned_path = workdir / "learned.json"
            run([hscot, "answers", "import", str(study), str(downloads / "answers.json"), "--out",
                 str(learned_path)], timeout=600)
            regret = heldout_regret(load_json(learned_path))
            check(isinstance(regret, (int, float)) and regret <= REGRET_TOLERANCE,
                  "the held-out regret of the learnt reward is %r, above %g" % (regret, REGRET_TOLERANCE))
            checks = len(design.get("attention_checks", []))
            scored = load_json(learned_path).get("attention_checks", {})
            check(scored.get("answered") == checks and scored.get("passed") == checks,
                  "the import scores the attention checks as %r, not %d of %d passed" % (scored, checks, checks))
            if options.people is not None:
                skip_and_equal(page, shown, design, downloads, hscot, study, workdir)
        errors = page.console_errors()
        if errors is None:
            print("note: the browser console cannot be read; not checked")
        else:
            check(not errors, "the browser console has errors: %s" % " | ".join(errors))
        driver.quit()
        driver = None
    except Failure as e:
        print("FAIL: %s" % e)
        return 1
    except Exception as e:  # a selenium error or a bug: one line, then fail
        if os.environ.get("HSCOT_TEST_TRACEBACK"):
            import traceback
            traceback.print_exc()
        print("FAIL: %s: %s" % (type(e).__name__, (str(e).strip().splitlines() or [""])[0]))
        return 1
    finally:
        if driver is not None:
            driver.quit()
    print("PASS: %d questions answered in the page, answers.json matches the design (%.1f s)"
          % (len(queries["queries"]), time.monotonic() - started))
    return 0


if __name__ == "__main__":
    sys.exit(main())
