#!/usr/bin/env python3
"""The soak's driver (scripts/soak.sh sets up the display, the work folder and the executables): runs the editor on
documents of every kind and on the tour and feeds it random X input with xdotool for a given time: clicks, drags,
double-clicks, the wheel, box selections, every shortcut of src/app/editor/shortcuts.cpp, text typed into text fields
and dialogs at machine speed, the menus, dialogs opened and cancelled, undo/redo storms, window resizes; every few
minutes a SIGKILL and an immediate restart, which must offer the recovery copy, and whose recovered document (saved
with Ctrl+S) must be the one of the copy's last write. Fails when the editor dies, a sanitizer reports, a saved
document does not load (`splinelab measure`), or a recovery is not offered or not the last write.

Usage: soak.py EDITOR SPLINELAB WORK SECONDS SEED
"""
import json
import os
import random
import signal
import subprocess
import sys
import time

EDITOR, SPLINELAB, WORK, SECONDS, SEED = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), int(sys.argv[5])
rng = random.Random(SEED)
REPORT = os.environ["SPLINELAB_TEST_REPORT"]
RECOVERY = os.path.join(os.environ["XDG_STATE_HOME"], "splinelab", "recovery")
LOG = os.path.join(WORK, "editor.log")
DOCS = os.path.join(WORK, "docs")
DIALOG_RECOVER = 5  # EditorDialog::Recover in the layout report
SANITIZER_MARKS = ("AddressSanitizer", "LeakSanitizer", "UndefinedBehaviorSanitizer", "runtime error:", "Assertion", "assertion")

stats = {"events": 0, "kills": 0, "recoveries": 0, "sessions": 0, "saves checked": 0, "resizes": 0}
start_time = time.time()


class SoakFailure(Exception):
    pass


def fail(what):
    raise SoakFailure(what)


# ---------------------------------------------------------------------------------------------------------
# Documents of every kind
# ---------------------------------------------------------------------------------------------------------

def documents():
    os.makedirs(DOCS, exist_ok=True)
    view = {"min": [0, 0], "max": [16, 10]}
    curves = {
        "bezier": {"kind": "bezier", "points": [[1, 1], [3, 8], [6, 9], [8, 2]]},
        "bezier-spline": {"kind": "bezier-spline", "points": [[1, 2], [2, 6], [4, 7], [6, 5], [8, 3], [10, 4], [12, 8]],
                          "joint_modes": ["corner", "smooth", "auto"]},
        "hermite": {"kind": "hermite", "points": [[2, 2], [6, 8], [10, 3], [14, 7]]},
        "quadratic": {"kind": "quadratic", "points": [[2, 2], [8, 9], [14, 2]]},
        "parabola": {"kind": "parabola", "points": [[2, 7], [8, 2], [14, 6]]},
        "polynomial": {"kind": "polynomial", "points": [[1, 2], [4, 7], [8, 4], [12, 8], [15, 3]]},
        "bspline": {"kind": "bspline", "degree": 3, "points": [[1, 1], [3, 8], [6, 2], [9, 9], [12, 3], [15, 7]],
                    "weights": [1, 2, 0.5, 1, 1.5, 1]},
        "natural-cubic": {"kind": "natural-cubic", "points": [[1, 5], [5, 9], [9, 2], [14, 6]]},
        "catmull-rom": {"kind": "catmull-rom", "alpha": 0.5, "closed": True, "points": [[3, 3], [8, 9], [13, 3], [8, 1]]},
    }
    paths = []
    for name, curve in curves.items():
        path = os.path.join(DOCS, name + ".json")
        with open(path, "w") as f:
            json.dump({"splinelab": 1, "view": view, "curves": [dict(curve, name=name)]}, f)
        paths.append(path)
    path = os.path.join(DOCS, "every-kind.json")
    with open(path, "w") as f:
        json.dump({"splinelab": 1, "curves": [dict(c, name=n) for n, c in curves.items()]}, f)
    paths.append(path)
    return paths


# ---------------------------------------------------------------------------------------------------------
# The editor and its window
# ---------------------------------------------------------------------------------------------------------

def xdo(*args, check=False):
    stats["events"] += 1
    r = subprocess.run(["xdotool", *[str(a) for a in args]], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    if check and r.returncode != 0:
        fail("xdotool " + " ".join(str(a) for a in args) + " failed")
    return r.stdout.strip()


def layout():
    try:
        with open(REPORT) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def editor_env():
    env = dict(os.environ)
    preload = os.environ.get("GL_PRELOAD", "")  # "LD_PRELOAD=<asan runtime> <GL driver>" (e2e_gl_preload)
    if preload.startswith("LD_PRELOAD="):
        env["LD_PRELOAD"] = preload[len("LD_PRELOAD="):]
    return env


class Editor:
    def __init__(self, doc):
        self.doc = doc  # None: the tour
        self.proc = None
        self.wid = None

    def start(self):
        if os.path.exists(REPORT):
            os.remove(REPORT)
        args = [EDITOR] + ([self.doc] if self.doc else []) + ["--window", "%dx%d" % (rng.choice([900, 1280, 1600]), rng.choice([600, 720, 1000]))]
        with open(LOG, "a") as log:
            log.write("=== %s\n" % " ".join(args))
            log.flush()
            self.proc = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT, env=editor_env(), cwd=WORK)
        deadline = time.time() + 30
        self.wid = None
        while time.time() < deadline and not self.wid:
            self.alive_or_fail("starting")
            out = subprocess.run(["xdotool", "search", "--pid", str(self.proc.pid)], stdout=subprocess.PIPE,
                                 stderr=subprocess.DEVNULL, text=True).stdout.split()
            named = [w for w in out if "splinelab" in subprocess.run(["xdotool", "getwindowname", w], stdout=subprocess.PIPE,
                                                                     stderr=subprocess.DEVNULL, text=True).stdout]
            if named and layout():
                self.wid = named[-1]
            else:
                time.sleep(0.1)
        if not self.wid:
            fail("the editor's window did not appear")
        stats["sessions"] += 1
        self.move(*self.canvas_point())

    def alive_or_fail(self, when):
        code = self.proc.poll()
        if code is not None:
            fail("the editor died (%s) while %s" % ("signal %d" % -code if code < 0 else "exit status %d" % code, when))

    def rects(self):
        r = layout()
        if not r:
            return None
        return r

    def canvas_point(self):
        r = self.rects()
        if not r:
            return 100, 100
        x0, y0, x1, y1 = r["canvas"]
        return rng.uniform(x0 + 2, max(x0 + 3, x1 - 2)), rng.uniform(y0 + 2, max(y0 + 3, y1 - 2))

    def marker_point(self):
        r = self.rects()
        if not r or not r["markers"]:
            return self.canvas_point()
        m = rng.choice(r["markers"])
        return m[3] + rng.uniform(-2, 2), m[4] + rng.uniform(-2, 2)

    def rect_point(self, name):
        r = self.rects()
        if not r or name not in r:
            return self.canvas_point()
        x0, y0, x1, y1 = r[name]
        if x1 - x0 < 2 or y1 - y0 < 2:
            return self.canvas_point()
        return rng.uniform(x0 + 1, x1 - 1), rng.uniform(y0 + 1, y1 - 1)

    def move(self, x, y):
        xdo("mousemove", "--window", self.wid, int(x), int(y))

    def title(self):
        return subprocess.run(["xdotool", "getwindowname", self.wid], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                              text=True).stdout.strip()

    def kill(self):
        self.proc.send_signal(signal.SIGKILL)
        stats["kills"] += 1

    def reap(self):
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            fail("a killed editor did not go")


# ---------------------------------------------------------------------------------------------------------
# Random input
# ---------------------------------------------------------------------------------------------------------

SHORTCUT_KEYS = ["Delete", "BackSpace", "Left", "Right", "Up", "Down", "shift+Left", "shift+Up", "ctrl+a", "shift+c",
                 "shift+s", "shift+y", "shift+a", "Escape", "f", "Home", "plus", "minus", "Tab", "p", "Prior", "Next",
                 "ctrl+z", "ctrl+shift+z", "ctrl+y", "ctrl+s", "F1", "question"]
DIALOG_KEYS = ["ctrl+o", "ctrl+shift+s", "ctrl+e"]  # each opens a dialog (or the unsaved-changes question): cancelled
TEXTS = ["Arch", "MiXeD CaSe 123", "A", "x", "500", "-1.5e3", "0.25", "Name With Spaces", "QwErTy", "nan", "1e308",
         "P3P3", "ABC def GHI", "{\"quote\"}"]


def random_text():
    if rng.random() < 0.3:
        return "".join(rng.choice("abcXYZ019 .-+eE") for _ in range(rng.randint(1, 24)))
    return rng.choice(TEXTS)


def drag(ed, frm, to, button=1, mods=()):
    ed.move(*frm)
    for m in mods:
        xdo("keydown", m)
    xdo("mousedown", button)
    steps = rng.randint(1, 6)
    for i in range(1, steps + 1):
        ed.move(frm[0] + (to[0] - frm[0]) * i / steps, frm[1] + (to[1] - frm[1]) * i / steps)
    xdo("mouseup", button)
    for m in reversed(mods):
        xdo("keyup", m)


def click(ed, at, repeat=1, button=1):
    ed.move(*at)
    xdo("click", "--repeat", repeat, "--delay", rng.choice([10, 30, 80]), button)


def random_action(ed):
    a = rng.random()
    if a < 0.14:  # a drag of a point, a handle, the curve or the canvas (Ctrl snaps, Alt weighs, Shift adds)
        frm = ed.marker_point() if rng.random() < 0.7 else ed.canvas_point()
        to = (frm[0] + rng.uniform(-120, 120), frm[1] + rng.uniform(-120, 120))
        drag(ed, frm, to, mods=rng.choice([(), (), ("ctrl",), ("alt",), ("shift",)]))
    elif a < 0.22:  # a box selection from empty canvas
        drag(ed, ed.canvas_point(), ed.canvas_point(), mods=rng.choice([(), ("shift",)]))
    elif a < 0.32:
        click(ed, ed.marker_point() if rng.random() < 0.5 else ed.canvas_point())
    elif a < 0.38:  # a double-click: insert on a curve, append on empty canvas
        click(ed, ed.marker_point() if rng.random() < 0.3 else ed.canvas_point(), repeat=2)
    elif a < 0.43:  # the wheel
        ed.move(*ed.canvas_point())
        xdo("click", "--repeat", rng.randint(1, 5), "--delay", 5, rng.choice([4, 5]))
    elif a < 0.46:  # a pan (middle drag)
        drag(ed, ed.canvas_point(), ed.canvas_point(), button=2)
    elif a < 0.52:  # a right-click (the joint menu), then maybe a choice or Escape
        click(ed, ed.marker_point(), button=3)
        if rng.random() < 0.5:
            click(ed, ed.canvas_point())
        else:
            xdo("key", "Escape")
    elif a < 0.66:  # a shortcut, with the pointer on the canvas so the window has the keys
        ed.move(*ed.canvas_point())
        xdo("key", "--delay", 5, rng.choice(SHORTCUT_KEYS))
    elif a < 0.76:  # a text field of the sidebar clicked, text typed at machine speed, then Enter, Tab or Escape
        click(ed, ed.rect_point("sidebar"), repeat=rng.choice([1, 1, 2]))
        xdo("type", "--delay", rng.choice([1, 5, 10, 30]), random_text())
        xdo("key", rng.choice(["Return", "Tab", "Escape", "ctrl+a", "End", "BackSpace"]))
    elif a < 0.80:  # a dialog opened, typed into, cancelled
        ed.move(*ed.canvas_point())
        xdo("key", rng.choice(DIALOG_KEYS))
        time.sleep(0.15)
        if rng.random() < 0.6:
            xdo("type", "--delay", rng.choice([1, 10, 30]), random_text())
        xdo("key", "Escape")
        time.sleep(0.05)
        xdo("key", "Escape")
    elif a < 0.86:  # a menu opened, looked through, closed
        click(ed, ed.rect_point("menu"))
        for _ in range(rng.randint(0, 3)):
            x, y = ed.rect_point("menu")
            ed.move(x + rng.uniform(-20, 60), y + rng.uniform(10, 200))
        xdo("key", "Escape")
    elif a < 0.91:  # an undo / redo storm
        ed.move(*ed.canvas_point())
        xdo("key", "--delay", 1, *[rng.choice(["ctrl+z", "ctrl+y", "ctrl+shift+z"]) for _ in range(rng.randint(5, 40))])
    elif a < 0.94:  # a resize
        xdo("windowsize", ed.wid, rng.randint(300, 1600), rng.randint(200, 1000))
        stats["resizes"] += 1
        time.sleep(0.1)
    else:  # a save: the file must load
        ed.move(*ed.canvas_point())
        xdo("key", "ctrl+s")
        time.sleep(0.3)
        xdo("key", "Escape")  # an untitled tour stop asks for a path: cancelled
        if ed.doc:
            check_loads(ed.doc)


# ---------------------------------------------------------------------------------------------------------
# The checks
# ---------------------------------------------------------------------------------------------------------

def check_loads(path):
    r = subprocess.run([SPLINELAB, "measure", path], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        fail("the saved %s does not load: %s" % (path, r.stderr.strip()))
    stats["saves checked"] += 1


log_checked = 0


def check_log():
    global log_checked
    with open(LOG, errors="replace") as f:
        f.seek(log_checked)
        text = f.read()
        log_checked = f.tell()
    for mark in SANITIZER_MARKS:
        if mark in text:
            fail("the editor's log reports: " + next(l for l in text.splitlines() if mark in l))


def recovery_copies():
    try:
        return sorted(os.path.join(RECOVERY, f) for f in os.listdir(RECOVERY) if f.endswith(".json"))
    except OSError:
        return []


def copy_for(doc):
    """The recovery copy of doc (its header names the document), as (file, the document's bytes)."""
    for f in recovery_copies():
        with open(f, "rb") as fh:
            text = fh.read()
        head, _, body = text.partition(b"\n")
        try:
            if os.path.samefile(json.loads(head)["document"], doc):
                return f, body
        except (OSError, ValueError, KeyError):
            continue
    return None, None


def wait_for(what, predicate, ed, seconds=15):
    deadline = time.time() + seconds
    while time.time() < deadline:
        ed.alive_or_fail(what)
        if predicate():
            return True
        time.sleep(0.1)
    return False


def kill_and_recover(ed):
    """SIGKILL, an immediate restart: the copy of the last write must be offered; Enter takes it, Ctrl+S saves it, and
    the saved file is exactly the copy's document."""
    dirty = "*" in ed.title()
    ed.kill()
    time.sleep(0.05)  # dead, perhaps not yet reaped: the restart must not take it for a live editor
    file, expected = copy_for(ed.doc)
    if dirty and expected is None:
        fail("%s had unsaved changes for over a second, and no recovery copy" % ed.doc)
    for other in recovery_copies():  # another document's copy (a tour stop, an untitled one) is not this check's
        if other != file:
            os.remove(other)
    killed = ed.proc
    ed.start()
    killed.wait(timeout=10)
    if expected is None:
        return
    if not wait_for("offering the recovery", lambda: (layout() or {}).get("dialog") == DIALOG_RECOVER, ed):
        fail("a SIGKILL and a restart: the recovery copy %s was not offered" % file)
    ed.move(*ed.canvas_point())
    xdo("key", "Return")
    if not wait_for("recovering", lambda: "*" in ed.title(), ed):
        fail("Enter in the recovery dialog did not recover (title %r)" % ed.title())
    xdo("key", "ctrl+s")
    if not wait_for("saving the recovered document", lambda: "*" not in ed.title(), ed):
        fail("Ctrl+S after recovering did not save (title %r)" % ed.title())
    with open(ed.doc, "rb") as f:
        saved = f.read()
    if saved != expected:
        fail("the recovered and saved %s is not the document of the last recovery write" % ed.doc)
    check_loads(ed.doc)
    stats["recoveries"] += 1


def end_session(ed):
    """The tour, or a document's session ends: a SIGKILL, its copies dropped (the tour's recovery is another test's)."""
    ed.kill()
    ed.reap()
    for f in recovery_copies():
        os.remove(f)


def main():
    docs = documents()
    sessions = docs + [None]  # None: the tour
    rng.shuffle(sessions)
    kill_every = min(180.0, max(25.0, SECONDS / 4))
    ed = None
    failure = None
    try:
        index = 0
        while time.time() - start_time < SECONDS:
            ed = Editor(sessions[index % len(sessions)])
            index += 1
            ed.start()
            session_end = time.time() + kill_every
            while time.time() < min(session_end, start_time + SECONDS):
                random_action(ed)
                ed.alive_or_fail("taking input")
                check_log()
            for _ in range(5):  # an edit to recover: a point dragged (a drag on a marker moves it, unless refused)
                if not ed.doc or "*" in ed.title():
                    break
                xdo("key", "Escape")
                frm = ed.marker_point()
                drag(ed, frm, (frm[0] + rng.uniform(-60, 60), frm[1] + rng.uniform(-60, 60)))
                time.sleep(0.2)
            if ed.doc and "*" in ed.title():
                time.sleep(1.6)  # past the recovery throttle: the copy holds the last edit
            if ed.doc:
                kill_and_recover(ed)
                check_log()
            end_session(ed)
            ed = None
        for d in docs:
            check_loads(d)
    except SoakFailure as e:
        failure = str(e)
    finally:
        if ed and ed.proc and ed.proc.poll() is None:
            ed.proc.kill()
            ed.proc.wait()
    minutes = (time.time() - start_time) / 60
    print("soak: %d events, %d kills, %d recoveries checked, %d saves checked, %d sessions, %d resizes, %.1f minutes"
          % (stats["events"], stats["kills"], stats["recoveries"], stats["saves checked"], stats["sessions"],
             stats["resizes"], minutes))
    if failure:
        print("FAIL: " + failure)
        try:
            with open(LOG, errors="replace") as f:
                print("--- the editor's log, last lines\n" + "".join(f.readlines()[-40:]))
        except OSError:
            pass
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
