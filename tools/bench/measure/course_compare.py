#!/usr/bin/env python3
"""Side-by-side frame times: the course's OpenGL TP3 program against our tp3, same states.

Run through course_compare.sh (it builds the shim and starts the Xvfb both windows share):
    course_compare.py --shim SHIM.so COURSE_BIN TP3 [--sizes 900x600,1800x1200] [--repeat 3]
                      [--frames 40] [--states FILE] [--raw FILE.tsv] [--shots DIR]

For every repeat, size and state, it runs the course program, then ours (interleaved, so both
share the machine's slow spells), each a process of its own in the state:
  course: LD_PRELOAD=SHIM (course_shim.c) sets the window size, pushes the state's keys into
          SDL's queue after the first frame, logs every SDL_GL_SwapWindow return and quits
          after --frames frames; Mesa's GL on llvmpipe (LIBGL_ALWAYS_SOFTWARE=1
          GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=2 vblank_mode=0), run in its own folder
          (it reads its shaders and textures relative to the working directory).
  ours:   tp3 --size WxH --keys KEYS --frames N --frame-log F (keys applied before the first
          frame), lavapipe (VK_DRIVER_FILES=lvp, LP_NUM_THREADS=2); the shim too, only to log
          when glfwCreateWindow returned, the origin of the frame log's present_ms.
Figure per run: the median present interval of frames 10..N (as /tmp/m/states.sh), per cell
the median of the runs, with their min-max. First frame: ms from just before exec to the
first present (course: SDL_GL_SwapWindow of frame 1, drawn in the default state as its keys
come after it; ours: window-open + the frame log's present_ms of frame 1, in the run's state).
One warm-up run of each program first (discarded), so both find their shader caches warm.
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

STATES = [  # name, keys (the same meaning in both programs; "" = none)
    ("default", ""),
    ("teapot die persp", "m m m t p"),
    ("teapot transp chk persp", "m m m t t o o p"),
    ("teapot wire", "m m m g"),
    ("teapot die wire persp", "m m m t g p"),
    ("teapot transp chk wire persp", "m m m t t o o g p"),
    ("cube transp chk persp", "t t o o p"),
    ("torus transp die", "m t o o"),
]


def now_ns():
    return time.clock_gettime_ns(time.CLOCK_MONOTONIC)


def median_interval(presents, first=10):
    p = presents[first - 1:]
    iv = [b - a for a, b in zip(p, p[1:])]
    return statistics.median(iv) if iv else float("nan")


def read_shim(path):
    win, frames = None, []
    try:
        for line in open(path):
            f = line.rstrip("\n").split("\t")
            if f[0] == "window":
                win = float(f[1])
            elif f[0] == "frame":
                frames.append((int(f[1]), float(f[2]), float(f[3])))
    except OSError:
        pass
    return win, frames


def cold_env(tmp):
    """Empty Mesa shader cache and XDG cache (ours' pipeline cache: $XDG_CACHE_HOME/tp3)."""
    d = tempfile.mkdtemp(prefix="cold.", dir=tmp)
    return {"MESA_SHADER_CACHE_DIR": d, "XDG_CACHE_HOME": d}


def run_course(a, size, keys, tmp, shot=None, extra=None):
    log = os.path.join(tmp, "course.tsv")
    if os.path.exists(log):
        os.remove(log)
    env = dict(os.environ, LIBGL_ALWAYS_SOFTWARE="1", GALLIUM_DRIVER="llvmpipe",
               LP_NUM_THREADS="2", vblank_mode="0", SDL_VIDEODRIVER="x11",
               LD_PRELOAD=a.shim, SHIM_LOG=log, SHIM_SIZE=size, SHIM_KEYS=keys or "-",
               SHIM_FRAMES=str(a.frames))
    env.pop("SHIM_SHOT", None)
    env.update(extra or {})
    if shot:
        env["SHIM_SHOT"] = shot
    exe = os.path.abspath(a.course)
    env["SHIM_T0_NS"] = str(now_ns())
    r = subprocess.run([exe], cwd=os.path.dirname(exe), env=env, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, timeout=a.timeout)
    win, frames = read_shim(log)
    if r.returncode != 0 or len(frames) < a.frames:
        raise RuntimeError(f"course rc={r.returncode}, {len(frames)} frames")
    nan = float("nan")
    return median_interval([f[1] for f in frames]), frames[0][2], (nan if win is None else win)


def run_ours(a, size, keys, tmp, shot=None, extra=None):
    log = os.path.join(tmp, "ours.tsv")
    slog = os.path.join(tmp, "ours_shim.tsv")
    for p in (log, slog):
        if os.path.exists(p):
            os.remove(p)
    env = dict(os.environ, VK_DRIVER_FILES="/usr/share/vulkan/icd.d/lvp_icd.x86_64.json",
               LP_NUM_THREADS="2", LD_PRELOAD=a.shim, SHIM_LOG=slog)
    for k in ("SHIM_SIZE", "SHIM_KEYS", "SHIM_FRAMES", "SHIM_SHOT"):
        env.pop(k, None)
    env.update(extra or {})
    cmd = [a.tp3, "--size", size, "--frames", str(a.frames), "--frame-log", log]
    if keys:
        cmd += ["--keys", keys]
    if shot:
        cmd += ["--screenshot", shot]
    env["SHIM_T0_NS"] = str(now_ns())
    r = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                       timeout=a.timeout)
    rows = [l.split("\t") for l in open(log) if l[:1].isdigit()]
    win, _ = read_shim(slog)
    if r.returncode != 0 or len(rows) < a.frames:
        raise RuntimeError(f"ours rc={r.returncode}, {len(rows)} frames")
    first = (win if win is not None else float("nan")) + float(rows[0][1])
    nan = float("nan")
    return median_interval([float(x[1]) for x in rows]), first, (nan if win is None else win)


def fmt(v):
    m = statistics.median(v)
    return f"{m:.1f} ({min(v):.1f}-{max(v):.1f})"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("course")
    ap.add_argument("tp3")
    ap.add_argument("--shim", required=True)
    ap.add_argument("--sizes", default="900x600,1800x1200")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--states", help="file: one state a line, NAME<TAB>KEYS")
    ap.add_argument("--raw", help="append every run here, tab-separated: repeat, size, state, "
                    "keys, program, median interval ms, first frame ms, window open ms "
                    "(both since exec)")
    ap.add_argument("--shots", help="folder: one screenshot per program, size and state "
                    "(an extra run each, not timed)")
    ap.add_argument("--timeout", type=float, default=120)
    a = ap.parse_args()
    states = STATES
    if a.states:
        states = []
        for line in open(a.states):
            if line.strip() and not line.startswith("#"):
                n, _, k = line.rstrip("\n").partition("\t")
                states.append((n, k.strip()))
    sizes = a.sizes.split(",")
    tmp = tempfile.mkdtemp(prefix="course_compare.")
    raw = open(a.raw, "a") if a.raw else None

    run_course(a, sizes[0], "", tmp)  # warm-up: shader caches, page cache
    run_ours(a, sizes[0], "", tmp)
    load0 = os.getloadavg()
    cold = {}  # (prog, size) -> first-frame ms with empty caches
    res = {}  # (state, size) -> {"course": [...], "ours": [...], "c1": [...], "o1": [...]}
    for rep in range(a.repeat):
        for size in sizes:
            for name, keys in states:
                cell = res.setdefault((name, size), {"course": [], "ours": [], "c1": [], "o1": []})
                for prog, fn in (("course", run_course), ("ours", run_ours)):
                    try:
                        ms, first, win = fn(a, size, keys, tmp)
                    except Exception as e:  # noqa: BLE001  a failed run is reported, not fatal
                        print(f"# {prog} {name} {size}: {e}", file=sys.stderr)
                        continue
                    cell[prog].append(ms)
                    cell["c1" if prog == "course" else "o1"].append(first)
                    if raw:
                        raw.write(f"{rep}\t{size}\t{name}\t{keys}\t{prog}\t{ms:.3f}\t{first:.1f}"
                                  f"\t{win:.1f}\n")
                        raw.flush()
                print(f"# run {rep + 1}/{a.repeat} {size} {name}: course "
                      f"{cell['course'][-1:]}, ours {cell['ours'][-1:]}", file=sys.stderr)
            # first frame with cold caches, default state, each program a cache of its own
            for prog, fn in (("course", run_course), ("ours", run_ours)):
                try:
                    ms, first, win = fn(a, size, "", tmp, extra=cold_env(tmp))
                except Exception as e:  # noqa: BLE001
                    print(f"# cold {prog} {size}: {e}", file=sys.stderr)
                    continue
                cold.setdefault((prog, size), []).append(first)
                if raw:
                    raw.write(f"{rep}\t{size}\tcold default\t\t{prog}\t{ms:.3f}\t{first:.1f}"
                              f"\t{win:.1f}\n")
    if a.shots:
        os.makedirs(a.shots, exist_ok=True)
        for size in sizes:
            for name, keys in states:
                base = os.path.join(a.shots, f"{name.replace(' ', '_')}_{size}")
                try:
                    run_course(a, size, keys, tmp, shot=base + "_course.ppm")
                    run_ours(a, size, keys, tmp, shot=base + "_ours.png")
                except Exception as e:  # noqa: BLE001
                    print(f"# shot {name} {size}: {e}", file=sys.stderr)

    load1 = os.getloadavg()
    print(f"Median present interval of frames 10-{a.frames}, ms: median of {a.repeat} runs "
          "(min-max); course = the course's OpenGL program on llvmpipe GL, ours = tp3 on "
          f"lavapipe; interleaved, same Xvfb. Load average {load0[0]:.1f} at the start, "
          f"{load1[0]:.1f} at the end ({os.cpu_count()} CPUs).\n")
    print("| state | keys | size | course ms | ours ms | ours/course |")
    print("|---|---|---|---|---|---|")
    for size in sizes:
        for name, keys in states:
            c = res[(name, size)]
            if not c["course"] or not c["ours"]:
                print(f"| {name} | `{keys or '-'}` | {size} | {fmt(c['course']) if c['course'] else 'fail'} "
                      f"| {fmt(c['ours']) if c['ours'] else 'fail'} | - |")
                continue
            ratio = statistics.median(c["ours"]) / statistics.median(c["course"])
            print(f"| {name} | `{keys or '-'}` | {size} | {fmt(c['course'])} | {fmt(c['ours'])} "
                  f"| {ratio:.2f} |")
    print("\nFirst frame, ms from exec to the first present: median (min-max). The course's "
          "first frame is always the default state (its keys arrive after it); ours draws "
          "the run's state.\n")
    print("| size | course, all runs | ours, default state | ours, all states | ours/course "
          "(default) | course, cold caches | ours, cold caches |")
    print("|---|---|---|---|---|---|---|")
    for size in sizes:
        c1 = [v for (n, s), c in res.items() if s == size for v in c["c1"]]
        o1d = [v for n, k in states if k == "" for v in res[(n, size)]["o1"]]
        o1 = [v for (n, s), c in res.items() if s == size for v in c["o1"]]
        cc, oc = cold.get(("course", size), []), cold.get(("ours", size), [])
        ratio = (f"{statistics.median(o1d) / statistics.median(c1):.2f}" if c1 and o1d else "-")
        print(f"| {size} | {fmt(c1) if c1 else '-'} | {fmt(o1d) if o1d else '-'} "
              f"| {fmt(o1) if o1 else '-'} | {ratio} | {fmt(cc) if cc else '-'} "
              f"| {fmt(oc) if oc else '-'} |")
    print("\n(cold caches: default state, MESA_SHADER_CACHE_DIR and XDG_CACHE_HOME empty "
          "folders of their own: no Mesa disk cache, no tp3 pipeline cache)")
    shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
