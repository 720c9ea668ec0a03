#!/usr/bin/python3
"""End-to-end tests of the study server `hscot queries serve` (docs/queries.md "The study server"), on loopback only.

Usage:
  server_test.py HSCOT_BINARY CONFIG WORKDIR            the load test: export CONFIG's HSCOT set, serve it on
                                                         127.0.0.1 --port 0, 200 simulated respondents answer over
                                                         HTTP from 8 threads, the server is killed (SIGKILL) midway and
                                                         restarted on the same folder, the clients retry what was not
                                                         acknowledged; every acknowledged submission must be in
                                                         answers.sqlite exactly once. Also: bad requests get 4xx, a
                                                         non-loopback --bind without --allow-remote and another
                                                         export's database are one-line errors.
  server_test.py --browser HSCOT_BINARY CONFIG WORKDIR  two headless Chromium sessions answer through the served page
                                                         at once (one answer while the server is down, saved when it
                                                         is back); the database has both respondents' answers.

Bounded: at most 2,000 answers, 8 client threads, every wait has a deadline (the whole test stops within about
3 minutes). Exit status: 0 passed, 1 failed, 77 skipped (--browser only: no selenium or Chromium).
"""

import argparse
import hashlib
import http.client
import json
import os
import queue
import random
import shutil
import signal
import sqlite3
import subprocess
import sys
import threading
import time
from pathlib import Path

SKIPPED = 77
RESPONDENTS = 200
ANSWERS_PER_RESPONDENT = 10
CLIENT_THREADS = 8
DEADLINE_SECONDS = 180
URL_SECONDS = 60


class Failure(Exception):
    """A failed check; its message is the one-line report."""


def check(condition, message):
    if not condition:
        raise Failure(message)


def run(command, timeout=900):
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=timeout)
    if done.returncode != 0:
        raise Failure("`%s` exited %d: %s" % (" ".join(command), done.returncode,
                                               (done.stderr.strip() or done.stdout.strip()).splitlines()[-1:]))


def export(hscot, config, folder, method):
    shutil.rmtree(folder, ignore_errors=True)
    run([hscot, "queries", "export", str(config), "--method", method, "--out", str(folder), "--no-pictures",
         "--threads", "2"])
    return json.loads((folder / "queries.json").read_text()), json.loads((folder / "design.json").read_text())


class Server:
    """`hscot queries serve DIR --port P` as a child process; its URL is read from its first line of output."""

    def __init__(self, hscot, folder, log, port=0):
        self.log = open(log, "a")
        self.process = subprocess.Popen([hscot, "queries", "serve", str(folder), "--port", str(port)],
                                        stdout=subprocess.PIPE, stderr=self.log, text=True)
        lines = queue.Queue()
        threading.Thread(target=lambda: [lines.put(line) for line in self.process.stdout], daemon=True).start()
        try:
            line = lines.get(timeout=URL_SECONDS)
        except queue.Empty:
            self.kill()
            raise Failure("the server printed no URL within %d s" % URL_SECONDS)
        words = [w for w in line.split() if w.startswith("http://")]
        check(words, "the server's first line has no URL: %r" % line)
        self.url = words[0]
        self.host, port_text = self.url[len("http://"):].rstrip("/").rsplit(":", 1)
        self.port = int(port_text)
        check(self.host == "127.0.0.1", "the server listens on %s, not on loopback" % self.host)

    def kill(self, sig=signal.SIGKILL):
        if self.process.poll() is None:
            self.process.send_signal(sig)
        try:
            code = self.process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.process.kill()
            code = self.process.wait(timeout=20)
        self.log.close()
        return code


def request(host, port, method, path, body=None, headers=None, timeout=10):
    """One HTTP request on its own connection: (status, parsed JSON body or text)."""
    connection = http.client.HTTPConnection(host, port, timeout=timeout)
    try:
        data = body if isinstance(body, (bytes, type(None))) else json.dumps(body).encode()
        connection.request(method, path, body=data, headers=headers or {"Content-Type": "application/json"})
        reply = connection.getresponse()
        text = reply.read().decode("utf-8", "replace")
        try:
            return reply.status, json.loads(text)
        except ValueError:
            return reply.status, text
    finally:
        connection.close()


def stored_rows(folder):
    """Every row of answers.sqlite (read with Python's own SQLite, read-only)."""
    db = sqlite3.connect("file:%s?mode=ro" % (folder / "answers.sqlite"), uri=True, timeout=10)
    try:
        return db.execute("SELECT submission, respondent, query_id, answer FROM answers ORDER BY seq").fetchall()
    finally:
        db.close()


# ---------------------------------------------------------------------------------------------------------------
# The load test
# ---------------------------------------------------------------------------------------------------------------

def refused_unchanged(hscot, folder, what):
    """`hscot queries serve FOLDER` refuses FOLDER's answers.sqlite with one line naming it, and leaves it as it was."""
    before = hashlib.sha256((folder / "answers.sqlite").read_bytes()).hexdigest()
    done = subprocess.run([hscot, "queries", "serve", str(folder), "--port", "0"], stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True, timeout=60)
    check(done.returncode != 0 and len(done.stderr.strip().splitlines()) == 1 and "answers.sqlite" in done.stderr,
          "%s: exit %d, %r" % (what, done.returncode, done.stderr))
    check(hashlib.sha256((folder / "answers.sqlite").read_bytes()).hexdigest() == before,
          "%s: the refused database was changed" % what)


def load_test(hscot, config, workdir):
    started = time.monotonic()
    study = workdir / "study"
    queries, design = export(hscot, config, study, "hscot")
    export_id = queries["export_id"]
    answers = [a for a in design["answers"]][:ANSWERS_PER_RESPONDENT]
    check(answers, "the export has no designed answers")

    # A non-loopback address needs the explicit flag: a one-line error, nothing served. (A documentation address and a
    # host name that only looks like loopback: even were the check broken, nothing would listen beyond loopback.)
    for address in ["192.0.2.1", "127.example.invalid"]:
        done = subprocess.run([hscot, "queries", "serve", str(study), "--bind", address, "--port", "0"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=60)
        check(done.returncode != 0 and len(done.stderr.strip().splitlines()) == 1 and "--allow-remote" in done.stderr,
              "--bind %s without --allow-remote: exit %d, %r" % (address, done.returncode, done.stderr))
    check(not (study / "answers.sqlite").exists(), "the refused server created answers.sqlite")

    log = workdir / "server.log"
    log.unlink(missing_ok=True)
    server = Server(hscot, study, log)
    lock = threading.Lock()
    current = {"server": server}
    # Every submission: (id, respondent, answer entry); a few are sent twice on purpose (a client's retry).
    work = queue.Queue()
    submissions = []
    rng = random.Random(7)
    for r in range(RESPONDENTS):
        respondent = "load-%03d" % r
        for a in answers:
            entry = dict(a, seconds=round(rng.uniform(0.5, 20), 3))
            submissions.append(("%s-%s" % (respondent, a["id"]), respondent, entry))
    for s in submissions:
        work.put(s)
    acknowledged, repeated, errors = {}, [0], []
    total = len(submissions)
    deadline = time.monotonic() + DEADLINE_SECONDS

    def client():
        while time.monotonic() < deadline:
            try:
                submission, respondent, entry = work.get_nowait()
            except queue.Empty:
                return
            body = {"export_id": export_id, "respondent": respondent, "submission": submission, "answer": entry}
            with lock:
                target = current["server"]
            try:
                status, reply = request(target.host, target.port, "POST", "/api/answers", body, timeout=15)
            except (OSError, http.client.HTTPException):
                status, reply = 0, None
            if status == 200:
                with lock:
                    check_once = submission not in acknowledged
                    acknowledged[submission] = reply
                    if not reply.get("stored"):
                        repeated[0] += 1
                if check_once and random.Random(submission).random() < 0.02:
                    work.put((submission, respondent, entry))  # resent once after its acknowledgement
            elif status == 0 or status >= 500:
                time.sleep(0.05)
                work.put((submission, respondent, entry))  # not acknowledged: retried
            else:
                with lock:
                    errors.append("%s: %d %s" % (submission, status, reply))
                return

    threads = [threading.Thread(target=client, daemon=True) for _ in range(CLIENT_THREADS)]
    for t in threads:
        t.start()
    # Kill the server (SIGKILL) once a third of the answers are acknowledged, while the clients keep sending.
    while time.monotonic() < deadline and len(acknowledged) < total // 3 and not errors:
        time.sleep(0.01)
    in_flight = len(acknowledged)
    server.kill()
    time.sleep(0.3)  # the clients see refused connections and keep their submissions for a retry
    server = Server(hscot, study, log)
    with lock:
        current["server"] = server
    for t in threads:
        t.join(timeout=max(1.0, deadline - time.monotonic()))
    check(not errors, "answers refused: %s" % "; ".join(errors[:3]))
    check(not any(t.is_alive() for t in threads) and work.empty(),
          "the clients did not finish within %d s (%d of %d acknowledged)"
          % (DEADLINE_SECONDS, len(acknowledged), total))
    check(len(acknowledged) == total, "%d of %d submissions acknowledged" % (len(acknowledged), total))

    # Every acknowledged submission is stored exactly once, with its respondent and query.
    rows = stored_rows(study)
    ids = [row[0] for row in rows]
    check(len(ids) == len(set(ids)), "a submission is stored twice")
    check(set(ids) == set(acknowledged), "stored %d submissions, acknowledged %d; differing: %s"
          % (len(ids), len(acknowledged), sorted(set(ids) ^ set(acknowledged))[:3]))
    by_id = {s[0]: s for s in submissions}
    for submission, respondent, query_id, answer in rows:
        check(by_id[submission][1] == respondent and by_id[submission][2]["id"] == query_id,
              "%s stored for %s/%s" % (submission, respondent, query_id))
        check(json.loads(answer) == by_id[submission][2], "%s stored as %s" % (submission, answer))

    # The progress endpoint counts every respondent's answers.
    status, progress = request(server.host, server.port, "GET", "/api/progress")
    check(status == 200 and progress["queries"] == len(queries["queries"]), "GET /api/progress: %d" % status)
    counts = {p["respondent"]: p["answered"] for p in progress["respondents"]}
    check(len(counts) == RESPONDENTS and set(counts.values()) == {len(answers)},
          "progress: %d respondents, answered %s" % (len(counts), sorted(set(counts.values()))))
    status, page = request(server.host, server.port, "GET", "/progress")
    check(status == 200 and "load-000" in page, "GET /progress: %d" % status)

    # Bad requests: 4xx, each logged with its reason; nothing stored.
    good = {"export_id": export_id, "respondent": "bad-requests", "submission": "bad-1", "answer": answers[0]}
    cases = [
        ("malformed JSON", "POST", "/api/answers", b"{\"export_id\": ", 400),
        ("oversized", "POST", "/api/answers", b"{" + b" " * (70 * 1024) + b"}", 413),
        ("wrong export", "POST", "/api/answers", dict(good, export_id="0000000000000000"), 409),
        ("unknown query", "POST", "/api/answers", dict(good, answer=dict(answers[0], id="q999")), 422),
        ("invalid answer", "POST", "/api/answers", dict(good, answer={"id": answers[0]["id"], "stop": "soon"}), 422),
        ("bad respondent", "POST", "/api/answers", dict(good, respondent="a/b"), 400),
        ("bad respondent page", "GET", "/?respondent=%3Cscript%3E", None, 400),
        ("wrong method", "GET", "/api/answers", None, 405),
        ("wrong path", "POST", "/api/answer", dict(good), 404),
        ("outside pictures", "GET", "/pictures/../queries.json", None, 404),
    ]
    for name, method, path, body, expected in cases:
        status, reply = request(server.host, server.port, method, path, body)
        check(status == expected, "%s: HTTP %d, expected %d (%s)" % (name, status, expected, reply))
    check(len(stored_rows(study)) == total, "a refused request was stored")
    status, reply = request(server.host, server.port, "GET", "/")
    check(status == 302, "GET / for a new respondent: %d, expected a redirect" % status)
    status, reply = request(server.host, server.port, "GET", "/?respondent=someone")
    check(status == 200 and '"respondent":"someone"' in reply and export_id in reply,
          "GET /?respondent=someone: %d, or no study descriptor" % status)

    code = server.kill(signal.SIGTERM)
    check(code == 128 + signal.SIGTERM, "SIGTERM: the server exited %d, expected %d" % (code, 128 + signal.SIGTERM))
    logged = log.read_text()
    check(logged.count("refused ") >= len(cases), "%d refusals logged, expected %d" % (logged.count("refused "),
                                                                                       len(cases)))
    check("413 the body is over" in logged and "409 the answer is for export" in logged,
          "refusals are logged without their reasons")
    check(logged.count(" finished: ") >= 1 or len(answers) < len(queries["queries"]), "no respondent finished")

    # `hscot answers import DIR` learns from the database: one respondent per respondent id, their current answers.
    learned_path = workdir / "learned-from-database.json"
    done = subprocess.run([hscot, "answers", "import", str(study), "--out", str(learned_path), "--no-volume"],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=900)
    check(done.returncode == 0, "answers import from the database exited %d: %s" % (done.returncode,
                                                                                    done.stderr.strip()))
    learned = json.loads(learned_path.read_text())
    imported = {r["name"]: r["answers"] for r in learned["respondents"]}
    check(imported == counts, "the import read %d respondents, the server counted %d" % (len(imported), len(counts)))

    # Another export's database is refused at start, naming the file, and left as it was.
    other = workdir / "other"
    export(hscot, config, other, "uniform")
    shutil.copy(study / "answers.sqlite", other / "answers.sqlite")
    refused_unchanged(hscot, other, "another export's database")

    # So is an SQLite database that is not a study's (it keeps its rollback journal mode: nothing written).
    (other / "answers.sqlite").unlink()
    plain = sqlite3.connect(str(other / "answers.sqlite"))
    plain.execute("CREATE TABLE notes (text TEXT)")
    plain.execute("INSERT INTO notes VALUES ('mine')")
    plain.commit()
    plain.close()
    refused_unchanged(hscot, other, "a database that is not a study's")

    # A corrupt file (not SQLite at all) is refused by the server and by the import alike, and left as it was.
    (other / "answers.sqlite").write_bytes(b"SQLite format 3\x00" + bytes(range(256)) * 8)
    refused_unchanged(hscot, other, "a corrupt database")
    before = (other / "answers.sqlite").read_bytes()
    done = subprocess.run([hscot, "answers", "import", str(other), "--out", str(workdir / "never.json")],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=60)
    check(done.returncode != 0 and len(done.stderr.strip().splitlines()) == 1 and "answers.sqlite" in done.stderr
          and not (workdir / "never.json").exists() and (other / "answers.sqlite").read_bytes() == before,
          "answers import of a corrupt database: exit %d, %r" % (done.returncode, done.stderr))

    print("PASS: %d respondents x %d answers over HTTP with %d threads, SIGKILL after %d acknowledged, %d retried "
          "submissions acknowledged as repeats; every acknowledged submission stored once (%.1f s)"
          % (RESPONDENTS, len(answers), CLIENT_THREADS, in_flight, repeated[0], time.monotonic() - started))


# ---------------------------------------------------------------------------------------------------------------
# Two browsers
# ---------------------------------------------------------------------------------------------------------------

KEYS = {"choice": "a", "stop": "n", "path": "k", "action-or-path": "1"}


def browser_test(hscot, config, workdir):
    try:
        from selenium import webdriver
        from selenium.webdriver.support.ui import WebDriverWait
    except ImportError as e:
        print("SKIP: selenium cannot be imported (%s)" % e)
        sys.exit(SKIPPED)
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    sys.dont_write_bytecode = True  # no __pycache__ in the source tree
    import browser_test
    for program in [browser_test.CHROMIUM, browser_test.CHROMEDRIVER]:
        if not os.access(program, os.X_OK):
            print("SKIP: %s is missing" % program)
            sys.exit(SKIPPED)

    started = time.monotonic()
    study = workdir / "study"
    queries, _ = export(hscot, config, study, "hscot")
    n = len(queries["queries"])
    kinds = [q["answer"]["kind"] for q in queries["queries"]]
    check(all(k in KEYS for k in kinds), "the export has an answer kind this test cannot answer: %s" % kinds)
    log = workdir / "server.log"
    log.unlink(missing_ok=True)
    server = Server(hscot, study, log)
    drivers, pages = [], []
    try:
        for i in range(2):
            profile = workdir / ("browser-%d" % i)
            shutil.rmtree(profile, ignore_errors=True)
            (profile / "downloads").mkdir(parents=True)
            driver = browser_test.start_browser(webdriver, profile, profile / "downloads")
            drivers.append(driver)
            page = browser_test.Page(driver, server.url, queries)
            page.open()  # GET / redirects to the page of a fresh respondent id
            pages.append(page)
        respondents = [d.current_url.split("respondent=", 1)[-1] for d in drivers]
        check(len(set(respondents)) == 2 and all(len(r) == 16 for r in respondents),
              "the two sessions got respondent ids %s" % respondents)

        def wait_status(page, state, text=None):
            try:
                WebDriverWait(page.driver, 45).until(
                    lambda d: page.attribute("study-status", "data-state") == state and
                    (text is None or text in page.text("study-status")))
            except Exception:  # noqa: BLE001 - a timeout: report what the page shows
                raise Failure("the page shows %r (%s), expected %s %s" % (
                    page.text("study-status"), page.attribute("study-status", "data-state"), state, text or ""))

        # The two sessions answer in turn, question by question; the last answer of the first is given while the
        # server is down (kept, retried), and reaches the server when it is back on the same port.
        for index in range(n):
            for p, page in enumerate(pages):
                if p == 0 and index == n - 1:
                    port = server.port
                    server.kill()
                    page.key(KEYS[kinds[index]])
                    wait_status(page, "pending")
                    server = Server(hscot, study, log, port=port)
                    continue
                page.key(KEYS[kinds[index]])
                check(page.answered() == index + 1, "session %d: question %d was not saved (%s)"
                      % (p, index + 1, page.text("hint")))
                page.key("]")
        for page in pages:
            wait_status(page, "saved", "%d of %d" % (n, n))
        # Reloaded, a respondent's page learns from the server which answers it holds.
        address = drivers[1].current_url
        drivers[1].get("about:blank")
        drivers[1].get(address)
        pages[1].wait_ready()
        wait_status(pages[1], "saved", "%d of %d" % (n, n))
        rows = stored_rows(study)
        for respondent in respondents:
            answered = {q for _, r, q, _ in rows if r == respondent}
            check(len(answered) == n, "respondent %s has %d of %d answers stored" % (respondent, len(answered), n))
        check(len(rows) == 2 * n, "%d rows stored, expected %d" % (len(rows), 2 * n))
        for p, page in enumerate(pages):
            # The answer sent while the server was down shows as a failed request in the console: expected.
            errors = [e for e in page.console_errors() or [] if "/api/answers" not in e]
            check(not errors, "session %d: console errors: %s" % (p, errors))
    finally:
        for driver in drivers:
            driver.quit()
        server.kill(signal.SIGTERM)
    print("PASS: two Chromium sessions answered %d questions each through the served page, one answer retried "
          "across a server restart (%.1f s)" % (n, time.monotonic() - started))


def main():
    parser = argparse.ArgumentParser(description="End-to-end tests of hscot queries serve.")
    parser.add_argument("hscot")
    parser.add_argument("config")
    parser.add_argument("workdir")
    parser.add_argument("--browser", action="store_true", help="two Chromium sessions instead of the load test")
    options = parser.parse_args()
    workdir = Path(options.workdir).resolve()
    workdir.mkdir(parents=True, exist_ok=True)
    try:
        if options.browser:
            browser_test(options.hscot, options.config, workdir)
        else:
            load_test(options.hscot, options.config, workdir)
    except Failure as e:
        print("FAIL: %s" % e)
        return 1
    except Exception as e:  # noqa: BLE001 - a selenium error or a bug: one line, then fail
        print("FAIL: %s: %s" % (type(e).__name__, (str(e).strip().splitlines() or [""])[0]))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
