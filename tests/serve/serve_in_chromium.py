#!/usr/bin/env python3
"""erl2d serve's pages in headless Chromium, beside a run that is still running.

    serve_in_chromium.py SOURCE_DIR ERL2D OUT_DIR

Starts `erl2d run configs/smoke.toml` with 600 generations (it writes one every ~0.1 s), a
finished smoke run beside it, and `erl2d serve` over both on a free port; then drives Debian's
chromium through the DevTools protocol on a pipe (--remote-debugging-pipe: no port, no network):
the runs page and the running trial's page render (their text is read back from the DOM), a new
generation appears on the trial page without a reload (the page's own script, through the event
stream), the finished trial's replay is computed and shown as bit-identical to its record, and
the comparison page renders. Screenshots of each go to OUT_DIR (named in the output).
Exit 0 when all hold, 1 when one fails, 3 (ctest's skip) without chromium.
"""
import base64
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time


class Browser:
    """Headless Chromium with its DevTools protocol on fds 3 (commands) and 4 (answers)."""

    def __init__(self, binary, profile):
        to_r, self._to = os.pipe()
        self._from, from_w = os.pipe()
        os.set_inheritable(to_r, True)
        os.set_inheritable(from_w, True)
        flags = ["--headless", "--disable-gpu", "--hide-scrollbars", "--no-first-run", "--no-default-browser-check",
                 "--disable-dev-shm-usage", "--remote-debugging-pipe", f"--user-data-dir={profile}", "about:blank"]
        if os.getuid() == 0:
            flags.append("--no-sandbox")  # Chromium refuses to run as root with its sandbox

        def fds():
            os.dup2(to_r, 3)
            os.dup2(from_w, 4)

        self.proc = subprocess.Popen([binary] + flags, preexec_fn=fds, close_fds=False,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_r)
        os.close(from_w)
        self._buf = b""
        self._id = 0
        self.events = []
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        self.call("Page.enable", session=True)
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": 1400, "height": 1000, "deviceScaleFactor": 1, "mobile": False}, session=True)

    def _read(self, timeout):
        end = time.time() + timeout
        while b"\0" not in self._buf:
            if time.time() > end:
                raise TimeoutError("chromium did not answer")
            chunk = os.read(self._from, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium closed its pipe")
            self._buf += chunk
        msg, self._buf = self._buf.split(b"\0", 1)
        return json.loads(msg)

    def call(self, method, params=None, session=False, timeout=60):
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = self.session
        os.write(self._to, json.dumps(msg).encode() + b"\0")
        while True:
            m = self._read(timeout)
            if m.get("id") == self._id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m.get("result", {})
            self.events.append(m)

    def open(self, url):
        self.events.clear()
        self.call("Page.navigate", {"url": url}, session=True)
        end = time.time() + 30
        while not any(e.get("method") == "Page.loadEventFired" for e in self.events):
            if time.time() > end:
                raise TimeoutError(f"{url} did not load")
            self.call("Runtime.evaluate", {"expression": "1"}, session=True)  # collects events meanwhile
            time.sleep(0.05)

    def js(self, expression):
        r = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True}, session=True)
        return r.get("result", {}).get("value")

    def screenshot(self, path, element=None):
        """The whole page (the viewport made as tall as the document), or the element matching the
        CSS selector `element`."""
        height = min(int(self.js("document.documentElement.scrollHeight") or 1000), 12000)
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": 1400, "height": max(height, 400), "deviceScaleFactor": 1, "mobile": False}, session=True)
        time.sleep(0.3)
        params = {"format": "png"}
        if element:
            box = self.js(f"(function(){{const r = document.querySelector({json.dumps(element)}).getBoundingClientRect();"
                          "return [r.left, r.top + window.scrollY, r.width, r.height];})()")
            params["clip"] = {"x": box[0], "y": box[1], "width": max(box[2], 1), "height": max(box[3], 1), "scale": 1}
        data = self.call("Page.captureScreenshot", params, session=True)
        with open(path, "wb") as f:
            f.write(base64.b64decode(data["data"]))
        return os.path.getsize(path)

    def close(self):
        try:
            self.call("Browser.close", timeout=5)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()


def main():
    source, cli, out = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
    binary = shutil.which("chromium") or shutil.which("chromium-browser")
    if not binary:
        print("serve_in_chromium: chromium not found (apt-get install chromium); skipped")
        return 3
    os.makedirs(out, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="erl2d_serve_chromium_")
    failures = []

    def check(ok, what):
        print(("ok    " if ok else "FAIL  ") + what)
        if not ok:
            failures.append(what)

    done = subprocess.run([cli, "run", "configs/smoke.toml", "--trials", "0", "--out", f"{tmp}/done"], cwd=source,
                          stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    check(done.returncode == 0, "a finished smoke run to replay from")
    run = subprocess.Popen([cli, "run", "configs/smoke.toml", "--trials", "0", "--set", "experiment.generations=600",
                            "--out", f"{tmp}/live"], cwd=source, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    serve = browser = None
    try:
        end = time.time() + 60
        while not os.path.exists(f"{tmp}/live/trial_00/liveness.json") and time.time() < end:
            time.sleep(0.1)
        serve = subprocess.Popen([cli, "serve", f"{tmp}/live", f"{tmp}/done", "--port", "0"], cwd=tmp,
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        url = re.search(r"http://127\.0\.0\.1:\d+/", serve.stdout.readline()).group(0)
        print(f"serving {url}")
        browser = Browser(binary, f"{tmp}/profile")

        def take(name, element=None):
            """A screenshot, taken again while it is nearly empty (a loaded machine paints late)."""
            path, size, end = os.path.join(out, name), 0, time.time() + 20
            while size <= 20000 and time.time() < end:
                size = browser.screenshot(path, element)
                if size <= 20000:
                    time.sleep(0.5)
            return path, size

        browser.open(url)
        time.sleep(0.5)
        text = browser.js("document.body.innerText") or ""
        check("running" in text and "complete" in text, "the runs page shows the running and the complete trial")
        shot, size = take("overview.png")
        check(size > 20000, f"screenshot {shot} ({size} bytes)")

        browser.open(url + "trial/0/0")
        browser.js("window.erl2dLoaded = 1")  # a reload would clear it
        first = int(browser.js("document.getElementById('generations-done').textContent"))
        shot, size = take("trial-live-first.png")
        check(size > 20000, f"screenshot {shot} (generation {first}, {size} bytes)")
        end, later, seen_at = time.time() + 5, first, None
        start = time.time()
        while time.time() < end:
            later = int(browser.js("document.getElementById('generations-done').textContent"))
            if later > first:
                seen_at = time.time() - start
                break
            time.sleep(0.1)
        check(seen_at is not None and seen_at <= 2.0,
              f"a new generation on the page without a reload: {first} -> {later} after "
              f"{'-' if seen_at is None else f'{seen_at:.2f}'} s")
        check(browser.js("window.erl2dLoaded") == 1, "the page was not reloaded")
        badge = browser.js("document.getElementById('live-state').textContent")
        check(badge == "live", f"the page's event stream is open ({badge!r})")
        time.sleep(1)
        shot, size = take("trial-live-later.png")
        check(size > 20000, f"screenshot {shot} ({size} bytes)")

        browser.open(url + "trial/1/0")
        browser.js("document.querySelector('[data-replay$=\"/replay/2.svg\"]').click()")
        end, replay = time.time() + 60, ""
        while time.time() < end and "bit-identical" not in replay and "no replay" not in replay:
            time.sleep(0.25)
            replay = browser.js("document.getElementById('replay').innerText") or ""
        check("bit-identical to the trial's record" in replay, f"the replay of generation 2: {replay[:160]!r}")
        end = time.time() + 20
        while time.time() < end and not browser.js(
                "(function(){const i = document.querySelector('#replay img'); return !!i && i.complete && i.naturalWidth > 0;})()"):
            time.sleep(0.1)
        time.sleep(0.5)
        shot, size = take("replay.png", "#replay")
        check(size > 20000, f"screenshot {shot} (the replay alone, {size} bytes)")

        browser.open(url + "compare")
        time.sleep(0.5)
        text = browser.js("document.body.innerText") or ""
        check("Table 2.1" in text and "erl" in text, "the comparison page shows Table 2.1")
        shot, size = take("compare.png")
        check(size > 20000, f"screenshot {shot} ({size} bytes)")
    finally:
        if browser:
            browser.close()
        for p in (serve, run):
            if p and p.poll() is None:
                p.terminate()
                try:
                    p.wait(timeout=20)
                except subprocess.TimeoutExpired:
                    p.kill()
        shutil.rmtree(tmp, ignore_errors=True)
    print("FAILED: " + "; ".join(failures) if failures else "serve_in_chromium: all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
