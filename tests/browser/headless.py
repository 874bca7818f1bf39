"""A page opened in a real headless browser (Debian's chromium), for tests of ridersim's HTML pages.

Chromium is driven through the DevTools protocol over a pipe (--remote-debugging-pipe: requests on
file descriptor 3, answers and events on 4, each a JSON text ended by a NUL byte), so that no port is
opened and nothing but the standard library is needed. Everything the page reports is collected: script
exceptions, console errors, failed resource loads.

    with Browser() as browser:
        page = browser.open("/path/to/report.html")
        assert not page.problems()
        title = page.evaluate("document.title")
        page.screenshot("shot.png")

WebGL without a GPU: chromium's software renderer SwiftShader through ANGLE (--use-angle=swiftshader
--enable-unsafe-swiftshader); see src/report/README.md for what was tried.
"""

import base64
import fcntl
import json
import os
import select
import shutil
import subprocess
import tempfile
import time

CHROMIUM_CANDIDATES = ("chromium", "chromium-browser", "google-chrome")

# Flags: no sandbox (tests may run as root, in a container), software WebGL, nothing from the network.
CHROMIUM_FLAGS = (
    "--headless=new",
    "--no-sandbox",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--ignore-gpu-blocklist",
    "--no-first-run",
    "--no-default-browser-check",
    "--disable-extensions",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--mute-audio",
    "--hide-scrollbars",
    "--allow-file-access-from-files",
)


class BrowserError(RuntimeError):
    pass


def find_chromium():
    """The chromium executable, or None."""
    for name in CHROMIUM_CANDIDATES:
        path = shutil.which(name)
        if path:
            return path
    return None


class Browser:
    """One headless chromium, closed on leaving the `with` block."""

    def __init__(self, executable=None, timeout=60.0, width=1280, height=900):
        self.executable = executable or find_chromium()
        if not self.executable:
            raise BrowserError("no chromium on PATH (Debian: apt install chromium)")
        self.timeout = timeout
        self.size = (width, height)
        self._next_id = 0
        self._buffer = b""
        self._events = []  # (sessionId, method, params), in arrival order
        self._profile = tempfile.mkdtemp(prefix="ridersim-chromium-")
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()

        def give_pipe_fds():  # in the child: the pipe ends at the descriptors chromium expects
            high_r = fcntl.fcntl(to_browser_r, fcntl.F_DUPFD, 10)  # out of the way of 3 and 4 first
            high_w = fcntl.fcntl(from_browser_w, fcntl.F_DUPFD, 10)
            os.dup2(high_r, 3)
            os.dup2(high_w, 4)

        self._process = subprocess.Popen(
            [self.executable, *CHROMIUM_FLAGS, "--remote-debugging-pipe", f"--user-data-dir={self._profile}",
             f"--window-size={width},{height}", "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
            pass_fds=(3, 4), preexec_fn=give_pipe_fds)  # kept open: the child closes the rest after preexec_fn
        os.close(to_browser_r)
        os.close(from_browser_w)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        if self._process.poll() is None:
            try:
                self.send("Browser.close", timeout=10)
            except BrowserError:
                pass
            try:
                self._process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self._process.kill()
                self._process.wait()
        for fd in (self._to_browser, self._from_browser):
            try:
                os.close(fd)
            except OSError:
                pass
        if self._process.stderr:
            self._process.stderr.close()
        shutil.rmtree(self._profile, ignore_errors=True)

    # -- the protocol ------------------------------------------------------------------------------
    def send(self, method, params=None, session=None, timeout=None):
        """Sends one command and returns its result; raises BrowserError for an error answer."""
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + (timeout or self.timeout)
        while True:
            answer = self._read(deadline, f"the answer to {method}")
            if answer.get("id") == self._next_id:
                if "error" in answer:
                    raise BrowserError(f"{method}: {answer['error'].get('message')}")
                return answer.get("result", {})
            if "method" in answer:
                self._events.append((answer.get("sessionId"), answer["method"], answer.get("params", {})))

    def wait_for(self, method, session=None, timeout=None):
        """The first event `method` (of `session`) not yet waited for."""
        deadline = time.monotonic() + (timeout or self.timeout)
        while True:
            for i, (s, m, params) in enumerate(self._events):
                if m == method and (session is None or s == session):
                    del self._events[i]
                    return params
            answer = self._read(deadline, f"the event {method}")
            if "method" in answer:
                self._events.append((answer.get("sessionId"), answer["method"], answer.get("params", {})))

    def events(self, session):
        return [(m, p) for s, m, p in self._events if s == session]

    def _read(self, deadline, what):
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise BrowserError(f"chromium gave no {what} within the time limit")
            ready, _, _ = select.select([self._from_browser], [], [], left)
            if not ready:
                continue
            chunk = os.read(self._from_browser, 1 << 20)
            if not chunk:
                raise BrowserError(f"chromium exited before {what}: {self._stderr_tail()}")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def _stderr_tail(self):
        try:
            self._process.wait(timeout=5)
            return self._process.stderr.read().decode(errors="replace")[-2000:]
        except Exception:  # noqa: BLE001 - only for a message
            return "(no output)"

    # -- pages -------------------------------------------------------------------------------------
    def open(self, path_or_url, settle=0.5):
        """A new tab showing `path_or_url` (a file path or a URL), once its load event has fired."""
        url = path_or_url if "://" in path_or_url else "file://" + os.path.abspath(path_or_url)
        target = self.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        page = Page(self, session)
        for domain in ("Page", "Runtime", "Log", "Network"):
            self.send(f"{domain}.enable", session=session)
        width, height = self.size
        self.send("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False}, session=session)
        self.send("Page.navigate", {"url": url}, session=session)
        self.wait_for("Page.loadEventFired", session=session)
        time.sleep(settle)
        return page


class Page:
    """One tab: evaluate script, take screenshots, list what went wrong."""

    def __init__(self, browser, session):
        self.browser = browser
        self.session = session

    def evaluate(self, expression, timeout=None):
        """The value of the JavaScript `expression` (awaited if a promise), as JSON gives it."""
        result = self.browser.send("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                                        "awaitPromise": True}, session=self.session, timeout=timeout)
        if "exceptionDetails" in result:
            details = result["exceptionDetails"]
            raise BrowserError(f"{expression!r} threw: {details.get('exception', {}).get('description') or details.get('text')}")
        return result["result"].get("value")

    def screenshot(self, path, full_page=True):
        """Writes a PNG of the page (all of it, with `full_page`) and returns its size in bytes."""
        params = {"format": "png", "captureBeyondViewport": full_page}
        if full_page:
            width, height = self.evaluate("[document.documentElement.scrollWidth, document.documentElement.scrollHeight]")
            params["clip"] = {"x": 0, "y": 0, "width": width, "height": min(height, 16384), "scale": 1}
        data = base64.b64decode(self.browser.send("Page.captureScreenshot", params, session=self.session)["data"])
        with open(path, "wb") as out:
            out.write(data)
        return len(data)

    def problems(self):
        """What the page reported as going wrong, one line each: uncaught exceptions, console errors,
        log errors and failed loads."""
        self.evaluate("0")  # a round trip: every event sent before it has arrived
        out = []
        for method, p in self.browser.events(self.session):
            if method == "Runtime.exceptionThrown":
                d = p["exceptionDetails"]
                out.append("exception: " + (d.get("exception", {}).get("description") or d.get("text", "")))
            elif method == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append("console error: " + " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", [])))
            elif method == "Log.entryAdded" and p["entry"].get("level") == "error":
                out.append("log error: " + p["entry"].get("text", "") + " " + p["entry"].get("url", ""))
            elif method == "Network.loadingFailed" and not p.get("canceled"):
                out.append("failed load: " + p.get("errorText", "") + " (request " + p.get("requestId", "") + ")")
        return out

    def console_warnings(self):
        """Console warnings (reported, not failures: three.js warns about things the page does not use)."""
        return [" ".join(str(a.get("value", "")) for a in p.get("args", []))
                for m, p in self.browser.events(self.session)
                if m == "Runtime.consoleAPICalled" and p.get("type") == "warning"]


class Checks:
    """A browser test's checks: each printed as it is made ("ok" or "FAIL"), the failures kept."""

    def __init__(self):
        self.failures = []

    def check(self, ok, what):
        print(("ok    " if ok else "FAIL  ") + what, flush=True)
        if not ok:
            self.failures.append(what)
        return ok


def check_images_embedded(page, checks, where, at_least):
    """Every <img> of the page is shown (complete, naturalWidth > 0) and embedded as a PNG data: URI,
    so that the page alone, mailed or copied, keeps its pictures; there are at least `at_least`."""
    images = page.evaluate("Array.from(document.images).map(i => [i.complete && i.naturalWidth > 0, i.src.slice(0, 22)])")
    checks.check(len(images) >= at_least and all(ok for ok, _ in images),
                 f"{where}: all {len(images)} images are shown (complete, naturalWidth > 0)")
    checks.check(all(src.startswith("data:image/png;base64") for _, src in images), f"{where}: every image is embedded")
