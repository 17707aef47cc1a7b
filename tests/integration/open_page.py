#!/usr/bin/env python3
"""Opens local HTML pages in headless Chromium and fails on anything that does not load.

Each page is opened by its file:// URL in a fresh tab; through the DevTools protocol
(--remote-debugging-pipe, NUL-separated JSON on fds 3 and 4) it checks that
  - every request finished: no Network.loadingFailed, no HTTP status >= 400, and only
    file: and data: URLs (a report must open offline, on any machine);
  - nothing went wrong in the page: no console error or failed console.assert
    (Runtime.consoleAPICalled), no error in the browser log (Log.entryAdded, e.g.
    "Failed to load resource"), no uncaught exception (Runtime.exceptionThrown), no
    alert/confirm dialog (it would block the page);
  - the loaded page has a non-empty <title> and body text, and every <img> is complete
    with naturalWidth > 0 (an embedded data: URI that does not decode shows up only here).
It saves a PNG screenshot of the whole page (1280 px wide), prints one summary line per
page, lists every problem, and exits 1 if there is any; 2 when Chromium cannot be driven
or the hard time limit is reached. Chromium and its temporary profile are removed on every
exit and on SIGTERM (if this script is killed outright, Chromium quits when the pipe closes).

  open_page.py [--chromium PATH] [--screenshot-dir DIR] [--timeout SECONDS] PAGE.html...
"""
import argparse
import base64
import fcntl
import json
import math
import os
import pathlib
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import time

VIEWPORT_WIDTH = 1280
VIEWPORT_HEIGHT = 900
MAX_SHOT_HEIGHT = 16000  # beyond this Chromium's capture tiles badly; taller pages are cut
SETTLE_SECONDS = 0.5  # after the load event, for late console messages and timers

# Flags for a root, offline, throw-away browser. The background-networking group keeps
# Chromium from contacting Google services, which on a closed network only logs errors.
CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--no-default-browser-check", "--disable-background-networking", "--disable-component-update",
    "--disable-sync", "--disable-extensions", "--disable-default-apps", "--mute-audio",
    "--hide-scrollbars", f"--window-size={VIEWPORT_WIDTH},{VIEWPORT_HEIGHT}", "--remote-debugging-pipe",
]

# Evaluated in the loaded page; returns what the DOM says about title, text and images.
PAGE_STATE_JS = """(() => ({
  title: document.title.trim(),
  text: document.body ? document.body.innerText.trim().length : 0,
  tables: document.querySelectorAll('table').length,
  readyState: document.readyState,
  images: Array.from(document.images, (im) => ({
    src: (im.getAttribute('src') || '').slice(0, 80),
    alt: im.alt,
    complete: im.complete,
    width: im.naturalWidth,
  })),
}))()"""


class HarnessError(Exception):
    """Chromium could not be started, answered with an error, died, or ran out of time."""


class Browser:
    """One headless Chromium driven over the DevTools pipe; a context manager that cleans up."""

    def __init__(self, chromium, deadline):
        self.deadline = deadline
        self.tmp = tempfile.mkdtemp(prefix="pkmfem-browser-")
        self.log_path = os.path.join(self.tmp, "chromium.log")
        self.next_id = 0
        self.responses = {}
        self.events = []
        self.buffer = b""
        # Chromium reads commands on fd 3 and writes replies on fd 4. The child ends are first
        # moved above 10 (close-on-exec) so that the dup2 onto 3 and 4, the only inherited
        # copies, cannot overwrite each other.
        cmd_read, self.cmd_write = os.pipe()
        self.reply_read, reply_write = os.pipe()
        child_in = fcntl.fcntl(cmd_read, fcntl.F_DUPFD_CLOEXEC, 10)
        child_out = fcntl.fcntl(reply_write, fcntl.F_DUPFD_CLOEXEC, 10)
        os.close(cmd_read)
        os.close(reply_write)

        def wire_fds():
            os.dup2(child_in, 3)
            os.dup2(child_out, 4)

        profile = os.path.join(self.tmp, "profile")
        try:
            with open(self.log_path, "wb") as log:
                self.proc = subprocess.Popen(
                    [chromium, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", "about:blank"],
                    stdin=subprocess.DEVNULL, stdout=log, stderr=log, close_fds=False,
                    preexec_fn=wire_fds, start_new_session=True)
        except OSError as e:
            for fd in (self.cmd_write, self.reply_read):
                os.close(fd)
            shutil.rmtree(self.tmp, ignore_errors=True)
            raise HarnessError(f"cannot start {chromium}: {e.strerror}") from None
        finally:
            os.close(child_in)
            os.close(child_out)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        """Asks Chromium to quit, then kills its process group, then removes the profile."""
        if self.proc.poll() is None:
            try:
                self.send("Browser.close")
                self.proc.wait(timeout=5)
            except (HarnessError, subprocess.TimeoutExpired):
                pass
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)  # the group holds the renderer and zygote
        except ProcessLookupError:
            pass
        self.proc.wait()
        for fd in (self.cmd_write, self.reply_read):
            try:
                os.close(fd)
            except OSError:
                pass
        shutil.rmtree(self.tmp, ignore_errors=True)

    def log_tail(self, lines=15):
        try:
            text = pathlib.Path(self.log_path).read_text(errors="replace").splitlines()
        except OSError:
            return ""
        return "\n".join(text[-lines:])

    def send(self, method, params=None, session=None):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        data = json.dumps(msg).encode() + b"\0"
        try:
            while data:
                data = data[os.write(self.cmd_write, data):]
        except OSError as e:
            raise HarnessError(f"cannot send {method} to Chromium ({e.strerror}, exit status "
                               f"{self.proc.poll()}); its log ends:\n{self.log_tail()}") from None
        return self.next_id

    def pump(self, timeout):
        """Reads whatever arrives within timeout seconds (bounded by the deadline)."""
        timeout = min(timeout, self.deadline - time.monotonic())
        if timeout <= 0:
            raise HarnessError("hard time limit (--timeout) reached")
        ready, _, _ = select.select([self.reply_read], [], [], timeout)
        if not ready:
            return
        chunk = os.read(self.reply_read, 1 << 20)
        if not chunk:
            raise HarnessError("Chromium closed the DevTools pipe (exit status "
                               f"{self.proc.poll()}); its log ends:\n{self.log_tail()}")
        self.buffer += chunk
        *messages, self.buffer = self.buffer.split(b"\0")
        for raw in messages:
            msg = json.loads(raw)
            if "id" in msg:
                self.responses[msg["id"]] = msg
            else:
                self.events.append(msg)
                if msg.get("method") == "Page.javascriptDialogOpening":
                    self.send("Page.handleJavaScriptDialog", {"accept": False}, msg.get("sessionId"))

    def call(self, method, params=None, session=None):
        """Sends a command and waits for its reply; a protocol error is a HarnessError."""
        cid = self.send(method, params, session)
        while cid not in self.responses:
            self.pump(1.0)
        reply = self.responses.pop(cid)
        if "error" in reply:
            raise HarnessError(f"{method}: {reply['error'].get('message')}")
        return reply.get("result", {})

    def wait_event(self, method, session, seconds):
        """True once the event arrived for this session, False after seconds."""
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            if any(e.get("method") == method and e.get("sessionId") == session for e in self.events):
                return True
            self.pump(end - time.monotonic())
        return False


def remote_value(obj):
    """A console argument or exception object as short text."""
    if "value" in obj:
        return str(obj["value"])
    return obj.get("description") or obj.get("type", "?")


def collect_problems(events, session):
    """Problems and request count from the protocol events of one page's session."""
    problems, urls, finished = [], {}, 0
    for e in events:
        if e.get("sessionId") != session:
            continue
        method, p = e.get("method"), e.get("params", {})
        if method == "Network.requestWillBeSent":
            url = p["request"]["url"]
            urls[p["requestId"]] = url
            if not url.startswith(("file:", "data:")):
                problems.append(f"[external] the page requests {url} (reports must be self-contained)")
        elif method == "Network.loadingFinished":
            finished += 1
        elif method == "Network.loadingFailed":
            reason = p.get("blockedReason") or p.get("errorText") or "failed"
            problems.append(f"[load] {urls.get(p['requestId'], '?')[:160]}: {reason}")
        elif method == "Network.responseReceived":
            status = p["response"].get("status", 0)
            if status >= 400:
                problems.append(f"[load] {p['response']['url'][:160]}: HTTP status {status}")
        elif method == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            text = " ".join(remote_value(a) for a in p.get("args", []))
            problems.append(f"[console] console.{p['type']}: {text}")
        elif method == "Log.entryAdded" and p["entry"].get("level") == "error":
            entry = p["entry"]
            where = f" ({entry['url']})" if entry.get("url") else ""
            problems.append(f"[console] {entry.get('source', 'log')} error: {entry.get('text', '')}{where}")
        elif method == "Runtime.exceptionThrown":
            d = p.get("exceptionDetails", {})
            text = remote_value(d["exception"]) if "exception" in d else d.get("text", "")
            problems.append(f"[exception] uncaught at line {d.get('lineNumber', 0) + 1}: {text.splitlines()[0]}")
        elif method == "Page.javascriptDialogOpening":
            problems.append(f"[dialog] {p.get('type')}: {p.get('message')}")
    return problems, finished


def check_page(browser, page, shot_path):
    """Opens one page in a new tab; returns its problems and prints its summary line."""
    url = page.resolve().as_uri()
    target = browser.call("Target.createTarget", {"url": "about:blank"})["targetId"]
    session = browser.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
    for domain in ("Runtime", "Log", "Network", "Page"):
        browser.call(f"{domain}.enable", {}, session)
    browser.call("Emulation.setDeviceMetricsOverride", {"width": VIEWPORT_WIDTH, "height": VIEWPORT_HEIGHT,
                                                        "deviceScaleFactor": 1, "mobile": False}, session)
    problems = []
    nav = browser.call("Page.navigate", {"url": url}, session)
    if nav.get("errorText"):
        problems.append(f"[load] {url}: {nav['errorText']}")
    elif not browser.wait_event("Page.loadEventFired", session, 30):
        problems.append("[load] no load event within 30 s")
    end = time.monotonic() + SETTLE_SECONDS
    while time.monotonic() < end:
        browser.pump(end - time.monotonic())

    state = browser.call("Runtime.evaluate", {"expression": PAGE_STATE_JS, "returnByValue": True}, session)
    state = state.get("result", {}).get("value") or {}
    if not state.get("title"):
        problems.append("[content] empty or missing <title>")
    if not state.get("text"):
        problems.append("[content] no body text")
    images = state.get("images", [])
    for im in images:
        if not im["complete"] or im["width"] == 0:
            problems.append(f"[image] not displayed: <img alt=\"{im['alt']}\" src=\"{im['src']}\">")

    size = browser.call("Page.getLayoutMetrics", {}, session)["cssContentSize"]
    width = max(VIEWPORT_WIDTH, math.ceil(size["width"]))
    height = min(MAX_SHOT_HEIGHT, max(VIEWPORT_HEIGHT, math.ceil(size["height"])))
    shot = browser.call("Page.captureScreenshot", {
        "format": "png", "captureBeyondViewport": True,
        "clip": {"x": 0, "y": 0, "width": width, "height": height, "scale": 1}}, session)
    shot_path.write_bytes(base64.b64decode(shot["data"]))
    browser.call("Target.closeTarget", {"targetId": target})

    found, loaded = collect_problems(browser.events, session)
    problems = found + problems
    cut = f", cut from {math.ceil(size['height'])} px" if height < size["height"] else ""
    print(f"{page}: {'ok' if not problems else 'FAILED'}: {loaded} resources loaded, {len(images)} images, "
          f"{state.get('tables', 0)} tables, title \"{state.get('title', '')}\", {len(problems)} problems; "
          f"screenshot {shot_path} ({width}x{height}{cut})")
    for p in problems:
        print(f"  problem: {p}")
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("pages", nargs="+", type=pathlib.Path, help="local HTML files")
    ap.add_argument("--chromium", default="/usr/bin/chromium")
    ap.add_argument("--screenshot-dir", type=pathlib.Path, default=pathlib.Path("."),
                    help="one PNG per page, named after the page (default: the current folder)")
    ap.add_argument("--timeout", type=float, default=60, help="hard limit for the whole run, seconds")
    args = ap.parse_args()
    for page in args.pages:
        if not page.is_file():
            ap.error(f"{page}: no such file")
    args.screenshot_dir.mkdir(parents=True, exist_ok=True)
    # A SIGTERM (ctest's timeout) unwinds through the finally blocks that kill Chromium.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(2))

    deadline = time.monotonic() + args.timeout
    failed, used, page = 0, set(), None
    try:
        with Browser(args.chromium, deadline) as browser:
            for page in args.pages:
                name = page.stem  # on a clash, prefixed with the page's folder, then numbered
                if name in used:
                    name = f"{page.resolve().parent.name}-{page.stem}"
                base, n = name, 1
                while name in used:
                    n += 1
                    name = f"{base}-{n}"
                used.add(name)
                if check_page(browser, page, args.screenshot_dir / f"{name}.png"):
                    failed += 1
    except HarnessError as e:
        print(f"open_page: {page or 'start-up'}: {e}", file=sys.stderr)
        return 2
    print(f"open_page: {len(args.pages)} pages, {failed} with problems")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
