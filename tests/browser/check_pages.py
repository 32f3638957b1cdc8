#!/usr/bin/env python3
"""Loads btcheck's pictures in headless Chromium and checks that they render without errors.

The ctest test `browser_pictures` (docs/pictures.md): `btcheck score --html` of
fixtures/score/clean.json and `btcheck simulate --svg` of the door's jam counterexample are
loaded in Chromium (Debian's `chromium`), driven over the DevTools protocol on a pipe
(--remote-debugging-pipe: no port, no WebSocket library). A page fails when the browser reports
a console message of level warning or error, an exception, a log entry of level error (a
resource that failed to load is one) or a failed request, when the SVG does not parse, or when
its screenshot lacks the colours the page must show. A control page with an error in each of
those ways must fail, so that a detector that broke cannot pass everything.

Exit 0: all good; 1: a page failed; 77: Chromium is missing (ctest counts the test as skipped,
visibly). Usage: check_pages.py BTCHECK_BINARY SOURCE_DIR [SCREENSHOT_DIR]
"""

import base64
import fcntl
import json
import os
import select
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

TIMEOUT_S = 20.0


class Browser:
    """Chromium with the DevTools protocol on file descriptors 3 (commands) and 4 (replies)."""

    def __init__(self, chromium, profile):
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()
        # The child gets them as fds 3 and 4.
        # Moved above 10 first, so that placing one cannot overwrite the other.
        def place_fds():
            high_r = fcntl.fcntl(to_browser_r, fcntl.F_DUPFD, 10)
            high_w = fcntl.fcntl(from_browser_w, fcntl.F_DUPFD, 10)
            os.dup2(high_r, 3)
            os.dup2(high_w, 4)

        self.process = subprocess.Popen(
            [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--remote-debugging-pipe",
             "--user-data-dir=" + profile, "--no-first-run", "--hide-scrollbars",
             "--host-resolver-rules=MAP * ~NOTFOUND", "--window-size=1280,1600", "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            preexec_fn=place_fds, pass_fds=(3, 4))
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def send(self, method, params=None, session=None):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        return self.next_id

    def receive(self, deadline):
        while b"\0" not in self.buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError("Chromium did not answer in time")
            ready, _, _ = select.select([self.from_browser], [], [], left)
            if ready:
                chunk = os.read(self.from_browser, 1 << 20)
                if not chunk:
                    raise RuntimeError("Chromium closed the DevTools pipe")
                self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, session=None, deadline=None):
        deadline = deadline or time.monotonic() + TIMEOUT_S
        wanted = self.send(method, params, session)
        while True:
            message = self.receive(deadline)
            if message.get("id") == wanted:
                if "error" in message:
                    raise RuntimeError(f"{method}: {message['error']}")
                return message.get("result", {})
            if "method" in message:
                self.events.append(message)

    def wait_for(self, method, deadline):
        while True:
            for i, event in enumerate(self.events):
                if event["method"] == method:
                    return self.events.pop(i)
            self.events.append(self.receive(deadline))

    def close(self):
        try:
            self.send("Browser.close")
            self.process.wait(timeout=5)
        except Exception:
            self.process.kill()
            self.process.wait()
        os.close(self.to_browser)
        os.close(self.from_browser)


def problems_of(events):
    """The errors among the DevTools events of a page load."""
    out = []
    for event in events:
        method, params = event["method"], event.get("params", {})
        if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "warning",
                                                                          "assert"):
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in params["args"])
            out.append(f"console.{params['type']}: {text}")
        elif method == "Runtime.exceptionThrown":
            out.append("exception: " + params["exceptionDetails"].get("text", ""))
        elif method == "Log.entryAdded" and params["entry"]["level"] in ("error", "warning"):
            out.append(f"log {params['entry']['level']}: {params['entry']['text']}")
        elif method == "Network.loadingFailed":
            out.append("request failed: " + params.get("errorText", ""))
    return out


def load(browser, url):
    """Loads `url` in a new tab; returns (problems, screenshot PNG bytes, parse-error flag)."""
    deadline = time.monotonic() + TIMEOUT_S
    target = browser.call("Target.createTarget", {"url": "about:blank"}, deadline=deadline)
    session = browser.call("Target.attachToTarget", {"targetId": target["targetId"],
                                                     "flatten": True},
                           deadline=deadline)["sessionId"]
    for domain in ("Runtime", "Log", "Network", "Page"):
        browser.call(domain + ".enable", session=session, deadline=deadline)
    browser.events.clear()
    browser.call("Page.navigate", {"url": url}, session=session, deadline=deadline)
    browser.wait_for("Page.loadEventFired", deadline)
    # Late messages (a console call after load) arrive within a moment.
    browser.call("Runtime.evaluate", {"expression": "1"}, session=session, deadline=deadline)
    parse_error = browser.call(
        "Runtime.evaluate",
        {"expression": "document.getElementsByTagName('parsererror').length > 0 || "
                       "document.documentElement === null", "returnByValue": True},
        session=session, deadline=deadline)["result"]["value"]
    shot = browser.call("Page.captureScreenshot", {"format": "png", "captureBeyondViewport": False},
                        session=session, deadline=deadline)
    problems = problems_of(browser.events)
    browser.call("Target.closeTarget", {"targetId": target["targetId"]}, deadline=deadline)
    return problems, base64.b64decode(shot["data"]), parse_error


def png_colours(png):
    """The set of RGB colours of a PNG (8-bit RGB or RGBA, as Chromium writes them)."""
    assert png[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width, height, channels = 8, b"", 0, 0, 0
    while pos < len(png):
        length, kind = struct.unpack(">I4s", png[pos:pos + 8])
        data = png[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour_type = struct.unpack(">IIBB", data[:10])
            assert depth == 8 and colour_type in (2, 6), "unexpected PNG format"
            channels = 3 if colour_type == 2 else 4
        elif kind == b"IDAT":
            idat += data
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    previous = bytearray(stride)
    colours = set()
    for y in range(height):
        filter_type = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - channels] if x >= channels else 0
            b = previous[x]
            c = previous[x - channels] if x >= channels else 0
            if filter_type == 1:
                line[x] = (line[x] + a) & 0xFF
            elif filter_type == 2:
                line[x] = (line[x] + b) & 0xFF
            elif filter_type == 3:
                line[x] = (line[x] + (a + b) // 2) & 0xFF
            elif filter_type == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 0xFF
        for x in range(0, stride, channels):
            colours.add(bytes(line[x:x + 3]))
        previous = line
    return colours


def rgb(hex_colour):
    return bytes.fromhex(hex_colour.lstrip("#"))


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    btcheck, source = sys.argv[1], sys.argv[2]
    shots = sys.argv[3] if len(sys.argv) > 3 else None
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        print("SKIPPED: chromium is not installed (apt-get install chromium); the pictures were "
              "not checked in a browser")
        return 77
    started = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="btcheck-browser-") as work:
        report = os.path.join(work, "report.html")
        picture = os.path.join(work, "counterexample.svg")
        door = os.path.join(source, "fixtures", "sim", "door")
        subprocess.run([btcheck, "score", os.path.join(source, "fixtures", "score", "clean.json"),
                        "--no-time", "-q", "--summary", "none", "--html", report],
                       check=True, cwd=source)
        result = subprocess.run([btcheck, "simulate", os.path.join(door, "jam_unhandled.xml"),
                                 "-d", os.path.join(door, "domain.json"), "-t",
                                 os.path.join(door, "task.json"), "--svg", picture],
                                cwd=source, stdout=subprocess.DEVNULL)
        assert result.returncode == 1, "the jam counterexample is bad_logic (exit 1)"
        control = os.path.join(work, "control.html")
        with open(control, "w") as out:
            out.write("<!DOCTYPE html><html><body><img src=\"missing.png\">"
                      "<img src=\"https://example.com/x.png\">"
                      "<script>console.error('control'); undefined_call();</script>"
                      "</body></html>")
        broken_svg = os.path.join(work, "broken.svg")
        with open(broken_svg, "w") as out:
            out.write("<svg xmlns=\"http://www.w3.org/2000/svg\"><text>&foo;</text></svg>")

        # The page, the colours its screenshot must show (verdict good's green; the failing
        # node's red border and a SUCCESS fill in the picture).
        pages = [(report, ["#2e9e44"]), (picture, ["#c00000", "#9be39b"])]
        failures = []
        browser = Browser(chromium, os.path.join(work, "profile"))
        try:
            for path, colours in pages:
                problems, png, parse_error = load(browser, "file://" + path)
                if parse_error:
                    problems.append("the document did not parse")
                found = png_colours(png)
                for colour in colours:
                    if rgb(colour) not in found:
                        problems.append(f"the screenshot has no {colour}: not drawn")
                if shots:
                    os.makedirs(shots, exist_ok=True)
                    name = os.path.splitext(os.path.basename(path))[0] + ".png"
                    with open(os.path.join(shots, name), "wb") as out:
                        out.write(png)
                status = "ok" if not problems else "FAILED"
                print(f"{status}: {os.path.basename(path)}: {len(png)} bytes of screenshot, "
                      f"{len(found)} colours")
                for problem in problems:
                    print("  " + problem)
                if problems:
                    failures.append(path)
            # The controls must fail, each in its own way.
            control_problems, _, _ = load(browser, "file://" + control)
            wanted = ["console.error: control", "exception:", "request failed:"]
            for want in wanted:
                if not any(p.startswith(want) for p in control_problems):
                    print(f"FAILED: the control page's `{want}` was not detected: "
                          f"{control_problems}")
                    failures.append(control)
            _, _, parse_error = load(browser, "file://" + broken_svg)
            if not parse_error:
                print("FAILED: the broken SVG's parse error was not detected")
                failures.append(broken_svg)
            else:
                print(f"ok: the control pages fail as they must ({len(control_problems)} problems, "
                      "a parse error)")
        finally:
            browser.close()
    print(f"{time.monotonic() - started:.1f} s")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
