"""An X display for the viewer's tests: a private Xvfb, the viewer on it, input through xdotool
and screenshots of the whole screen by X itself (xwd -root, read with ffmpeg), never the
viewer's own framebuffer.

    with XDisplay() as x:
        viewer = x.start_viewer(["--width", "640", "--height", "360"])
        viewer.wait_for("window ")
        shot = x.screenshot()          # numpy (height, width, 3) uint8, RGB
        x.key("space")
        viewer.close()                 # Escape, then its exit status
"""

import colorsys
import os
import re
import subprocess
import tempfile
import threading
import time

import numpy as np

BINARY = os.path.join(os.environ.get("FORMATION_BINARY_DIR", "build"), "formation")
SOURCE = os.environ.get("FORMATION_SOURCE_DIR", ".")


class XDisplay:
    """A private Xvfb on a free display number (Xvfb -displayfd picks it)."""

    def __init__(self, width=1024, height=640):
        self.size = (width, height)
        self.process = None
        self.display = None

    def __enter__(self):
        read, write = os.pipe()
        self.process = subprocess.Popen(
            ["Xvfb", "-displayfd", str(write), "-screen", "0",
             f"{self.size[0]}x{self.size[1]}x24", "-nolisten", "tcp", "-noreset"],
            pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write)
        number = b""
        deadline = time.time() + 20
        while not number.endswith(b"\n") and time.time() < deadline:
            chunk = os.read(read, 16)
            if not chunk:
                break
            number += chunk
        os.close(read)
        if not number.strip():
            self.process.kill()
            raise RuntimeError("Xvfb did not start")
        self.display = ":" + number.decode().strip()
        return self

    def __exit__(self, *exc):
        self.process.terminate()
        self.process.wait(timeout=10)

    def env(self):
        env = dict(os.environ)
        env["DISPLAY"] = self.display
        return env

    def xdotool(self, *args):
        subprocess.run(["xdotool", *map(str, args)], env=self.env(), check=True,
                       stdout=subprocess.DEVNULL)

    def key(self, *names):
        self.xdotool("key", "--delay", "60", *names)

    def screenshot(self, path=None):
        """The whole screen as X has it (xwd -root), as an RGB array."""
        with tempfile.TemporaryDirectory() as tmp:
            xwd = os.path.join(tmp, "root.xwd")
            with open(xwd, "wb") as out:
                subprocess.run(["xwd", "-root", "-silent"], env=self.env(), stdout=out, check=True)
            raw = subprocess.run(["ffmpeg", "-v", "error", "-i", xwd, "-f", "rawvideo",
                                  "-pix_fmt", "rgb24", "-"], stdout=subprocess.PIPE,
                                 check=True).stdout
            if path:
                subprocess.run(["ffmpeg", "-v", "error", "-y", "-i", xwd, path], check=True)
        width, height = self.size
        return np.frombuffer(raw, np.uint8).reshape(height, width, 3)

    def start_viewer(self, args, env=None):
        return Viewer(self, args, env)


class Viewer:
    """build/formation view on a display; its stdout lines ("view: ...") are collected as they
    come."""

    def __init__(self, x, args, env=None):
        self.x = x
        self.process = subprocess.Popen([BINARY, "view", *args], cwd=SOURCE,
                                        env=env or x.env(), stdout=subprocess.PIPE,
                                        stderr=subprocess.PIPE, text=True)
        self.lines = []
        self.stderr = ""
        self._lock = threading.Lock()
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self):
        for line in self.process.stdout:
            with self._lock:
                self.lines.append(line.rstrip("\n"))

    def wait_for(self, pattern, timeout=60):
        """The first stdout line matching `pattern` (a regex), waiting for it."""
        deadline = time.time() + timeout
        regex = re.compile(pattern)
        while time.time() < deadline:
            with self._lock:
                for line in self.lines:
                    if regex.search(line):
                        return line
            if self.process.poll() is not None:
                self._reader.join(timeout=5)
                with self._lock:
                    found = [l for l in self.lines if regex.search(l)]
                if found:
                    return found[0]
                raise AssertionError(f"the viewer exited {self.process.returncode} before "
                                     f"'{pattern}': {self.lines} {self.process.stderr.read()}")
            time.sleep(0.05)
        raise AssertionError(f"no '{pattern}' in {timeout} s: {self.lines}")

    def window(self):
        """(x, y, width, height) of the viewer's window on the screen."""
        out = subprocess.run(["xdotool", "search", "--sync", "--name", "formation view",
                              "getwindowgeometry", "--shell"], env=self.x.env(), check=True,
                             stdout=subprocess.PIPE, text=True).stdout
        fields = dict(line.split("=", 1) for line in out.split() if "=" in line)
        return tuple(int(fields[k]) for k in ("X", "Y", "WIDTH", "HEIGHT"))

    def close(self, timeout=60):
        """Escape, then the exit status."""
        if self.process.poll() is None:
            self.x.key("Escape")
        try:
            status = self.process.wait(timeout=timeout)
        finally:
            if self.process.poll() is None:
                self.process.kill()
        self._reader.join(timeout=5)
        self.stderr = self.process.stderr.read()
        return status


def hue_mask(image, hue, tolerance=12, saturation=0.45, value=0.3):
    """Pixels whose hue is within `tolerance` degrees of `hue` and that are saturated and bright
    enough not to be the grey-green ground."""
    rgb = image.astype(np.float64) / 255
    top, bottom = rgb.max(axis=2), rgb.min(axis=2)
    delta = top - bottom
    s = np.where(top > 0, delta / np.maximum(top, 1e-9), 0)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    safe = np.maximum(delta, 1e-9)
    h = np.where(top == r, ((g - b) / safe) % 6, np.where(top == g, (b - r) / safe + 2,
                                                           (r - g) / safe + 4)) * 60
    distance = np.abs((h - hue + 180) % 360 - 180)
    return (distance <= tolerance) & (s >= saturation) & (top >= value)


def rgb_hue(rgb):
    """The hue [degrees] of an (r, g, b) in [0, 1]."""
    return colorsys.rgb_to_hsv(*rgb)[0] * 360
