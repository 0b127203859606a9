"""Loads a report page in headless Chromium and checks it as a reader's browser shows it.

    python3 tests/apps/report_check.py DIR/report.html IMAGES [SCREENSHOT.png]

Chromium is driven over the DevTools protocol on a pipe (--remote-debugging-pipe: fd 3 in,
fd 4 out, NUL-terminated JSON), so only the standard library is needed. Checks: the page
loads with no console message of level error or warning, no uncaught exception and no
failed request; it holds IMAGES images, each decoded (complete, with a width); every link
to a file leads to a file that exists. Optionally saves a screenshot of the top of the page
(its first 2,400 CSS pixels, at half scale). Prints what it found; exits 1 naming the
first problem.
"""
import base64
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import urllib.parse

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--hide-scrollbars", "--window-size=1200,900", "--remote-debugging-pipe"]


def fail(message):
    print(f"report_check: {message}")
    sys.exit(1)


class Browser:
    def __init__(self, profile):
        to_chrome_r, self._to_chrome = os.pipe()
        self._from_chrome, from_chrome_w = os.pipe()

        def pipes_on_3_and_4():
            a, b = os.dup(to_chrome_r), os.dup(from_chrome_w)   # out of the way of 3 and 4 first
            os.dup2(a, 3)
            os.dup2(b, 4)

        self.process = subprocess.Popen(["chromium", *FLAGS, f"--user-data-dir={profile}", "about:blank"],
                                        preexec_fn=pipes_on_3_and_4, close_fds=False,
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        self._buffer = b""
        self._id = 0
        self.events = []

    def _receive(self):
        while b"\0" not in self._buffer:
            chunk = os.read(self._from_chrome, 1 << 16)
            if not chunk:
                fail("Chromium closed the DevTools pipe")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, session=None):
        self._id += 1
        message = {"id": self._id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self._to_chrome, json.dumps(message).encode() + b"\0")
        while True:
            reply = self._receive()
            if reply.get("id") == self._id:
                if "error" in reply:
                    fail(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_for(self, method):
        while not any(e.get("method") == method for e in self.events):
            self.events.append(self._receive())

    def close(self):
        try:
            self.call("Browser.close")
        finally:
            self.process.wait(timeout=60)


def evaluate(browser, session, expression):
    result = browser.call("Runtime.evaluate", {"expression": expression, "returnByValue": True}, session)
    return result["result"]["value"]


def main(page, images_expected, screenshot=None):
    page = pathlib.Path(page).resolve()
    with tempfile.TemporaryDirectory() as profile:
        browser = Browser(profile)
        try:
            target = browser.call("Target.createTarget", {"url": "about:blank"})["targetId"]
            session = browser.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
            for domain in ("Page", "Runtime", "Log", "Network"):
                browser.call(f"{domain}.enable", session=session)
            browser.call("Page.navigate", {"url": page.as_uri()}, session)
            browser.wait_for("Page.loadEventFired")
            images = evaluate(browser, session,
                              "[...document.images].map(i => [i.alt, i.complete, i.naturalWidth, i.naturalHeight])")
            hrefs = evaluate(browser, session, "[...document.links].map(a => a.href)")
            title = evaluate(browser, session, "document.title")
            if screenshot:
                size = browser.call("Page.getLayoutMetrics", session=session)["cssContentSize"]
                clip = {"x": 0, "y": 0, "width": size["width"], "height": min(size["height"], 2400), "scale": 0.5}
                shot = browser.call("Page.captureScreenshot",
                                    {"format": "png", "captureBeyondViewport": True, "clip": clip}, session)
                pathlib.Path(screenshot).write_bytes(base64.b64decode(shot["data"]))
        finally:
            browser.close()
    for e in browser.events:
        method, params = e.get("method"), e.get("params", {})
        if method == "Runtime.exceptionThrown":
            fail(f"uncaught exception: {params['exceptionDetails'].get('text')}")
        if method == "Runtime.consoleAPICalled" and params["type"] in ("error", "warning", "assert"):
            fail(f"console {params['type']}: {params['args']}")
        if method == "Log.entryAdded" and params["entry"]["level"] in ("error", "warning"):
            fail(f"console {params['entry']['level']}: {params['entry']['text']}")
        if method == "Network.loadingFailed":
            fail(f"a request failed: {params['errorText']}")
    if len(images) != images_expected:
        fail(f"{len(images)} images on the page, expected {images_expected}")
    for alt, complete, width, height in images:
        if not complete or width == 0 or height == 0:
            fail(f"image '{alt}' did not load ({width} x {height})")
    files = [h for h in hrefs if h.startswith("file:")]
    for href in files:
        path = pathlib.Path(urllib.parse.unquote(urllib.parse.urlparse(href).path))
        if not path.is_file() and str(path) != str(page):
            fail(f"link to a missing file: {path}")
    print(f"report_check: '{title}' loaded with no console error; {len(images)} images decoded; "
          f"{len(files)} file links, all present")


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        fail("usage: report_check.py PAGE.html IMAGES [SCREENSHOT.png]")
    main(sys.argv[1], int(sys.argv[2]), *sys.argv[3:])
