"""`formation view` under Xvfb (issue 26): the window, its keys and its mouse, as a user drives it.

Input goes through xdotool and the pictures are X's own (xwd -root, tests/view/xsession.py), not
the viewer's framebuffer; the flight is judged by what the viewer writes (its telemetry, its
summary, its video) and by the lines it prints ("view: paused at t = ..."). Each check has a twin
that shows it can fail. CTest runs each test on its own display (tests/CMakeLists.txt).
"""

import glob
import json
import math
import os
import re
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import xsession  # noqa: E402

SMALL = ["--width", "640", "--height", "360"]


def run(args, tmp):
    """build/formation ARGS with outputs in tmp; its summary."""
    subprocess.run([xsession.BINARY, *args, "--telemetry", f"{tmp}/run.csv",
                    "--summary", f"{tmp}/run.json"], cwd=xsession.SOURCE, check=True,
                   stdout=subprocess.DEVNULL)
    return json.load(open(f"{tmp}/run.json"))


def window_pixels(x, viewer, path=None):
    left, top, width, height = viewer.window()
    return x.screenshot(path)[top:top + height, left:left + width]


def until(x, viewer, condition, timeout=20, every=0.25):
    """The first window picture for which condition(picture) holds, polling X (the machine may
    be loaded: a frame can take a while); None after `timeout` seconds."""
    deadline = time.time() + timeout
    while time.time() < deadline:
        shot = window_pixels(x, viewer)
        if condition(shot):
            return shot
        time.sleep(every)
    return None


def settled(x, viewer, timeout=20):
    """The window once two pictures 0.3 s apart are the same (what the window shows after a key
    has taken effect, when nothing moves)."""
    last = window_pixels(x, viewer)
    deadline = time.time() + timeout
    while time.time() < deadline:
        time.sleep(0.3)
        shot = window_pixels(x, viewer)
        if np.array_equal(shot, last):
            return shot
        last = shot
    raise AssertionError("the window never held still")


# --- the picture ---

def shows_the_drones(image, colours, min_pixels=20):
    """A rendered picture (many colours, not flat) in which every drone's colour appears."""
    flat = image.reshape(-1, 3)
    distinct = len(np.unique(flat[::7], axis=0))
    if distinct < 200 or flat.std() < 10:
        return False
    return all(xsession.hue_mask(image, xsession.rgb_hue(c)).sum() >= min_pixels for c in colours)


def test_the_window_shows_the_drones(tmp_path):
    with xsession.XDisplay() as x:
        for fleet in ("models/pentagon5.xml", "models/pentagon5_lossy.xml"):
            colours = run(["run", "--model", fleet, "--duration", "0.1"], tmp_path)["colours"]
            viewer = x.start_viewer(["--model", fleet, *SMALL])
            viewer.wait_for("^view: window ")
            shot = until(x, viewer, lambda s: shows_the_drones(s, colours))
            x.screenshot(str(tmp_path / (os.path.basename(fleet) + ".png")))
            assert viewer.close() == 0, viewer.stderr
            assert shot is not None, f"{fleet}: the drones' colours never came on screen"
            assert shot.shape == (360, 640, 3)


def test_a_screen_without_the_viewer_fails_the_drone_check(tmp_path):
    """The twin: the same check on X's screen before any window is open."""
    colours = run(["run", "--duration", "0.1"], tmp_path)["colours"]
    with xsession.XDisplay() as x:
        blank = x.screenshot()[:360, :640]
    assert not shows_the_drones(blank, colours)


# --- pause ---

def test_pause_stops_simulated_time_and_a_second_press_resumes_it(tmp_path):
    with xsession.XDisplay() as x:
        viewer = x.start_viewer([*SMALL, "--telemetry", f"{tmp_path}/view.csv"])
        viewer.wait_for("^view: window ")
        first = window_pixels(x, viewer)
        # The twin of the check below: running, the picture changes (the HUD's clock, the fleet).
        running = until(x, viewer, lambda s: not np.array_equal(s, first), timeout=10)
        x.key("space")
        paused_at = float(re.search(r"paused at t = ([0-9.]+)",
                                    viewer.wait_for("^view: paused at")).group(1))
        held = settled(x, viewer)
        time.sleep(1.0)
        later = window_pixels(x, viewer)
        x.key("space")
        resumed_at = float(re.search(r"resumed at t = ([0-9.]+)",
                                     viewer.wait_for("^view: resumed at")).group(1))
        after = until(x, viewer, lambda s: not np.array_equal(s, later), timeout=10)
        time.sleep(0.5)
        assert viewer.close() == 0, viewer.stderr
    assert running is not None, "the picture did not change running"
    # Paused, nothing moves on the screen for a second (the HUD's time included; at real time the
    # clock and the fleet move between any two frames) and simulated time stood still.
    assert np.array_equal(held, later), "the picture changed while paused"
    assert resumed_at == paused_at
    assert after is not None, "the picture did not change once resumed"
    # The flight went on after the pause, without a jump: rows every 10 ms throughout.
    t = np.loadtxt(f"{tmp_path}/view.csv", delimiter=",", skiprows=1, usecols=0)
    assert t[-1] > resumed_at
    assert np.allclose(np.diff(t), 0.01)


# --- push ---

def drone_on_screen(x, viewer, colour):
    """The window point at the centre of the pixels of a drone's colour."""
    left, top, _, _ = viewer.window()
    ys, xs = np.nonzero(xsession.hue_mask(window_pixels(x, viewer), xsession.rgb_hue(colour)))
    assert len(xs) > 20, "the drone is not on screen"
    return left + int(np.median(xs)), top + int(np.median(ys))


def push_session(tmp_path, select, name):
    """The pentagon flown fast to 40 s, where it has formed; d1 double-clicked (if `select`),
    then dragged with ctrl for a second at real speed; then fast to 80 s. Its telemetry, summary
    and printed lines."""
    colours = run(["run", "--duration", "0.1"], tmp_path)["colours"]
    csv, summary = f"{tmp_path}/{name}.csv", f"{tmp_path}/{name}.json"
    with xsession.XDisplay() as x:
        viewer = x.start_viewer([*SMALL, "--speed", "max", "--pause-at", "40", "--duration", "80",
                                 "--telemetry", csv, "--summary", summary])
        viewer.wait_for("^view: paused at")
        settled(x, viewer)
        px, py = drone_on_screen(x, viewer, colours[0])
        x.xdotool("mousemove", px, py)
        time.sleep(0.2)
        if select:
            # A loaded machine can hold the viewer between the clicks past a double-click's
            # 0.35 s; a user would click again.
            for attempt in range(4):
                x.xdotool("click", "--repeat", "2", "--delay", "100", "1")
                try:
                    viewer.wait_for("^view: selected d1", timeout=4)
                    break
                except AssertionError:
                    if attempt == 3:
                        raise
        x.key("1", "space")
        viewer.wait_for("^view: resumed")
        x.xdotool("keydown", "ctrl")
        x.xdotool("mousedown", "1")
        for _ in range(10):
            x.xdotool("mousemove_relative", "--", "8", "4")
            time.sleep(0.1)
        time.sleep(0.5)
        x.screenshot(str(tmp_path / f"{name}_pushing.png"))
        x.xdotool("mouseup", "1")
        x.xdotool("keyup", "ctrl")
        time.sleep(0.5)
        x.screenshot(str(tmp_path / f"{name}_returning.png"))
        x.key("f")
        viewer.wait_for("^view: flight ended")
        assert viewer.close() == 0, viewer.stderr
    return (np.genfromtxt(csv, delimiter=",", names=True), json.load(open(summary)),
            viewer.lines)


def formation_error(rows, offsets):
    """metrics.h's formation error of every row: max_i |(xi_i - Delta_i) - mean_j (xi_j - Delta_j)|."""
    n = len(offsets)
    relative = np.stack([np.stack([rows[f"d{i + 1}_x"] - offsets[i][0],
                                   rows[f"d{i + 1}_y"] - offsets[i][1]], axis=1)
                         for i in range(n)], axis=1)
    centre = relative.mean(axis=1, keepdims=True)
    return np.linalg.norm(relative - centre, axis=2).max(axis=1)


def moved_away(rows, untouched, drone="d1", metres=3.0):
    """The drone left the path an untouched flight gives it by more than `metres`, having
    followed it exactly until then."""
    gap = np.hypot(rows[f"{drone}_x"] - untouched[f"{drone}_x"],
                   rows[f"{drone}_y"] - untouched[f"{drone}_y"])
    first = np.argmax(gap > 0) if (gap > 0).any() else len(gap)
    return gap.max() > metres and first > 0


def recovered(rows, offsets, since_t, below=1.0):
    """After t = since_t, the formation error went above `below` and came back under it, staying
    under for the last 10 s."""
    error = formation_error(rows, offsets)
    after = rows["t"] >= since_t
    last = rows["t"] >= rows["t"][-1] - 10
    return error[after].max() > below and error[last].max() < below


def test_a_ctrl_drag_pushes_the_drone_away_and_the_formation_recovers(tmp_path):
    rows, summary, lines = push_session(tmp_path, select=True, name="pushed")
    run(["run", "--duration", "80"], tmp_path)
    untouched = np.genfromtxt(f"{tmp_path}/run.csv", delimiter=",", names=True)
    assert len(rows) == len(untouched) == 8001
    # The push is in the telemetry: a force on d1 alone, after the pause at 40 s.
    force = np.hypot(rows["d1_push_x"], rows["d1_push_y"])
    pushing = rows["t"][force > 0]
    assert len(pushing) > 50 and pushing[0] >= 40, lines
    for other in ("d2", "d3", "d4", "d5"):
        assert not np.any(rows[f"{other}_push_x"]) and not np.any(rows[f"{other}_push_y"])
    # It moved d1 away from where the untouched flight has it (which it followed bit for bit
    # until the push), and the formation then came back below 1 m.
    assert moved_away(rows, untouched)
    assert recovered(rows, summary["offsets"], since_t=pushing[0])
    assert summary["converged"] and summary["final"]["formation_error_m"] < 1
    # The twin of the recovery check: two seconds after the push ends, it has not recovered.
    cut = rows[rows["t"] <= pushing[-1] + 2]
    assert not recovered(cut, summary["offsets"], since_t=pushing[0])


def test_a_ctrl_drag_without_a_selection_pushes_nothing(tmp_path):
    """The twin of the push: the same drag with no drone selected leaves the flight untouched,
    and the moved-away check fails on it."""
    rows, _, _ = push_session(tmp_path, select=False, name="unselected")
    run(["run", "--duration", "80"], tmp_path)
    untouched = np.genfromtxt(f"{tmp_path}/run.csv", delimiter=",", names=True)
    assert not np.any(rows["d1_push_x"])
    assert not moved_away(rows, untouched)


# --- record ---

def frames_of(video):
    out = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames",
                          "-show_entries", "stream=codec_name,width,height,nb_read_frames",
                          "-of", "json", video], stdout=subprocess.PIPE, check=True, text=True)
    return json.loads(out.stdout)["streams"][0]


def record_session(tmp_path, name, extra):
    video = f"{tmp_path}/{name}.mp4"
    with xsession.XDisplay() as x:
        viewer = x.start_viewer(["--width", "320", "--height", "240", "--record", video,
                                 "--fps", "10", "--duration", "3", "--speed", "max", *extra])
        viewer.wait_for("^view: (flight ended|paused at)")
        # Until the window closes the video is a hidden temporary file beside its name.
        assert not os.path.exists(video)
        assert glob.glob(f"{tmp_path}/.{name}.mp4.part-*")
        assert viewer.close() == 0, viewer.stderr
    assert not glob.glob(f"{tmp_path}/.{name}.mp4.part-*")
    return frames_of(video)


def test_record_writes_an_mp4_of_one_frame_per_simulated_frame_time(tmp_path):
    stream = record_session(tmp_path, "view", [])
    assert stream["codec_name"] == "h264"
    assert (stream["width"], stream["height"]) == (320, 240)
    assert int(stream["nb_read_frames"]) == 30  # FrameCount(3 s, 10 fps), as render makes
    # What it recorded is the window: the drones are in its last frame.
    colours = run(["run", "--duration", "0.1"], tmp_path)["colours"]
    frame = subprocess.run(["ffmpeg", "-v", "error", "-sseof", "-0.2", "-i",
                            f"{tmp_path}/view.mp4", "-frames:v", "1", "-f", "rawvideo",
                            "-pix_fmt", "rgb24", "-"], stdout=subprocess.PIPE, check=True).stdout
    assert shows_the_drones(np.frombuffer(frame, np.uint8).reshape(240, 320, 3), colours,
                            min_pixels=5)


def test_a_recording_closed_early_has_fewer_frames(tmp_path):
    """The twin: closed at t = 1 s of the 3 s flight, the video is whole but has 11 frames, and
    the frame count check fails on it."""
    stream = record_session(tmp_path, "early", ["--pause-at", "1"])
    assert int(stream["nb_read_frames"]) != 30
    assert 10 <= int(stream["nb_read_frames"]) <= 11


# --- no display ---

def test_without_a_display_it_exits_2_naming_the_problem(tmp_path):
    for env in ({k: v for k, v in os.environ.items() if k != "DISPLAY"},
                {**os.environ, "DISPLAY": ":9173"}):
        result = subprocess.run([xsession.BINARY, "view", "--telemetry", f"{tmp_path}/v.csv"],
                                cwd=xsession.SOURCE, env=env, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, timeout=60)
        assert result.returncode == 2, result.stderr
        assert "DISPLAY" in result.stderr and "xvfb-run" in result.stderr, result.stderr
        assert not os.path.exists(f"{tmp_path}/v.csv")  # nothing written
    # The twin: with a display the same command opens its window and writes its telemetry.
    with xsession.XDisplay() as x:
        viewer = x.start_viewer(["--telemetry", f"{tmp_path}/v.csv", *SMALL])
        viewer.wait_for("^view: window ")
        assert viewer.close() == 0, viewer.stderr
    assert os.path.exists(f"{tmp_path}/v.csv")
