#!/usr/bin/env python3
"""Cold start of rt against the JVM's own floor, whole process, runs taken in turn.

  bench/startup.py [--runs N] [--jar A.jar [--jar B.jar ...]] [--scene NAME=FILE ...] [--args '...'] [--no-floor]
  bench/startup.py --cmd NAME='java -XX:... -jar target/rt.jar' ...   (any commands; the scene on stdin)
  bench/startup.py --no-output --scene none=/dev/null --args --help   (--help, --version: no -o)

Each round runs every command once, one after the other (the floor, then every jar on every
scene), so load from other users of the machine falls on all alike. Prints, per command, the
median wall time, the median CPU time (user + system of the process and its threads, from
wait4) and the wall ratio to the floor's median of the same run; then the load average.

The floor is ../shared/tools/JvmFloor.java (a class that prints one line), compiled into
bench-out/, run as `java -cp bench-out JvmFloor` — the form issue 16's targets use. The
default scenes are the issue's: the empty scene (`vv 0 0 4 0 0 -1` / `cc 0`), 1s and
3s-with-checks of scenes/course, at 512x512, written to a file (-o) so no terminal or pipe
decides anything.
"""
import argparse, os, shlex, statistics, subprocess, sys, time

from suite import shared  # ../shared/NAME beside the checkout or a worktree

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "bench-out")


def floor_command():
    src = os.path.join(shared("tools"), "JvmFloor.java")
    if not os.path.exists(os.path.join(OUT, "JvmFloor.class")):
        subprocess.run(["javac", "-d", OUT, src], check=True)
    return ["java", "-cp", OUT, "JvmFloor"]


def run(argv, stdin):
    """Wall seconds and CPU seconds (user + system, all threads) of one run."""
    with open(stdin or os.devnull, "rb") as i:
        t = time.perf_counter()
        p = subprocess.Popen(argv, stdin=i, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        _, status, ru = os.wait4(p.pid, 0)
        wall = time.perf_counter() - t
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        raise SystemExit(f"exit {code}: {shlex.join(argv)} < {stdin}")
    return wall, ru.ru_utime + ru.ru_stime


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--jar", action="append", help="jar to time (repeatable; default target/rt.jar)")
    ap.add_argument("--cmd", action="append", default=[], help="NAME=COMMAND, timed on every scene instead of the jars")
    ap.add_argument("--scene", action="append", help="NAME=FILE (repeatable; default: empty, 1s, 3s-with-checks)")
    ap.add_argument("--args", default="", help="extra rt arguments, e.g. '--size 2048x2048'")
    ap.add_argument("--no-floor", action="store_true")
    ap.add_argument("--no-output", action="store_true", help="no -o FILE (for --help, --version)")
    a = ap.parse_args()
    os.makedirs(OUT, exist_ok=True)
    empty = os.path.join(OUT, "empty.rts")
    with open(empty, "w") as f:
        f.write("vv 0 0 4 0 0 -1\ncc 0\n")
    scenes = {"empty": empty, "1s": os.path.join(ROOT, "scenes/course/1s.rts"),
              "3s-with-checks": os.path.join(ROOT, "scenes/course/3s-with-checks.rts")}
    if a.scene:
        scenes = dict(s.split("=", 1) for s in a.scene)
    runners = {}
    if a.cmd:
        for c in a.cmd:
            name, command = c.split("=", 1)
            runners[name] = shlex.split(command)
    else:
        for j in a.jar or [os.path.join(ROOT, "target", "rt.jar")]:
            runners[os.path.relpath(j)] = ["java", "-jar", j]
    png = os.path.join(OUT, "startup.png")
    commands = {}
    if not a.no_floor:
        commands["JVM floor"] = (floor_command(), None)
    for sname, sfile in scenes.items():
        for rname, argv in runners.items():
            commands[f"{sname} | {rname}"] = (argv + shlex.split(a.args) + ([] if a.no_output else ["-o", png]), sfile)
    times = {k: [] for k in commands}
    load = [os.getloadavg()[0]]
    for _ in range(a.runs):
        for k, (argv, stdin) in commands.items():
            times[k].append(run(argv, stdin))
        load.append(os.getloadavg()[0])
    fl = statistics.median(w for w, _ in times["JVM floor"]) if not a.no_floor else None
    print(f"{a.runs} rounds in turn, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, "
          f"load average {min(load):.2f}-{max(load):.2f}; extra args: {a.args or '-'}")
    print(f"{'command':<48} {'wall ms':>8} {'CPU ms':>8} {'x floor':>8}")
    for k, v in times.items():
        w = statistics.median(x for x, _ in v)
        c = statistics.median(y for _, y in v)
        r = f"{w / fl:8.2f}" if fl else ""
        print(f"{k:<48} {w * 1e3:8.1f} {c * 1e3:8.1f} {r}")


if __name__ == "__main__":
    main()
