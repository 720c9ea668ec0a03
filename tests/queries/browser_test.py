#!/usr/bin/python3
"""End-to-end test of the answering page in a real (headless) Chromium.

Usage:
  browser_test.py HSCOT_BINARY CONFIG WORKDIR   plan CONFIG, export its queries, answer them in the page, import
  browser_test.py --fixture WORKDIR             the same on the hand-written export of make_fixture.py, without
                                                hscot (no run, export or import)
Option: --all-screenshots also saves a picture of every question in WORKDIR/shots/<id>.png.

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
        WebDriverWait(self.driver, 10).until(lambda d: d.find_element(self.By.ID, "query-id").text.strip() != "")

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
        found = self.driver.find_elements(self.By.CSS_SELECTOR, css)
        return bool(found) and found[0].get_attribute("aria-pressed") == "true"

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

def answer_everything(page, queries, design, workdir, all_screenshots):
    questions = queries["queries"]
    designed = {a["id"]: a for a in design["answers"]}
    check([q["id"] for q in questions] == [a["id"] for a in design["answers"]],
          "design.json's answers are not one per question in query order")
    page.open()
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


def check_answers(answers, queries, design):
    check(answers.get("format") == "hscot-answers" and answers.get("version") == 1,
          "answers.json has format %r version %r" % (answers.get("format"), answers.get("version")))
    check(answers.get("export_id") == queries["export_id"],
          "answers.json has export_id %r, not %r" % (answers.get("export_id"), queries["export_id"]))
    check(answers.get("respondent") == "browser test, best seen",
          "answers.json has respondent %r" % answers.get("respondent"))
    extra = set(answers) - {"format", "version", "export_id", "respondent", "answers"}
    check(not extra, "answers.json has unexpected keys %s" % sorted(extra))
    got, want = answers.get("answers", []), design["answers"]
    for entry in got:
        seconds = entry.get("seconds")
        check(isinstance(seconds, (int, float)) and seconds >= 0 and abs(seconds * 10 - round(seconds * 10)) < 1e-9,
              "%s: seconds is %r, not a number >= 0 rounded to 0.1" % (entry.get("id"), seconds))
    got = [without_seconds(e) for e in got]
    want = [without_seconds(e) for e in want]
    for g, w in zip(got, want):
        check(g == w, "%s: answers.json has %s, the design %s" % (w["id"], json.dumps(g), json.dumps(w)))
    check(len(got) == len(want), "answers.json has %d answers, the design %d" % (len(got), len(want)))


def prepare(workdir):
    """A clean WORKDIR: only what this test writes is removed."""
    workdir.mkdir(parents=True, exist_ok=True)
    for name in ["results", "study", "downloads", "chrome-profile", "shots"]:
        shutil.rmtree(workdir / name, ignore_errors=True)
    for name in ["learned.json", "screenshot.png", "screenshot-query.png"]:
        (workdir / name).unlink(missing_ok=True)
    (workdir / "downloads").mkdir()


def main():
    parser = argparse.ArgumentParser(description="End-to-end test of the answering page in headless Chromium.")
    parser.add_argument("args", nargs="*", metavar="HSCOT_BINARY CONFIG WORKDIR")
    parser.add_argument("--fixture", metavar="WORKDIR", help="answer make_fixture.py's export; no hscot")
    parser.add_argument("--all-screenshots", action="store_true", help="also WORKDIR/shots/<id>.png per question")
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
        page = Page(driver, (study / "index.html").as_uri(), queries)
        answer_everything(page, queries, design, workdir, options.all_screenshots)
        answers = download_answers(page, downloads)
        check_answers(answers, queries, design)
        errors = page.console_errors()
        if errors is None:
            print("note: the browser console cannot be read; not checked")
        else:
            check(not errors, "the browser console has errors: %s" % " | ".join(errors))
        driver.quit()
        driver = None

        if options.fixture is None:
            learned_path = workdir / "learned.json"
            run([hscot, "answers", "import", str(study), str(downloads / "answers.json"), "--out",
                 str(learned_path)], timeout=600)
            regret = heldout_regret(load_json(learned_path))
            check(isinstance(regret, (int, float)) and regret <= REGRET_TOLERANCE,
                  "the held-out regret of the learnt reward is %r, above %g" % (regret, REGRET_TOLERANCE))
    except Failure as e:
        print("FAIL: %s" % e)
        return 1
    except Exception as e:  # a selenium error or a bug: one line, then fail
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
