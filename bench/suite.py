#!/usr/bin/env python3
"""The rt benchmark suite: whole-process timings of a fixed set of scenes, with figures
from rt --stats and the GC log. Run through bench/run-suite.sh (which builds the jar).

  suite.py suite  [--runs N] [--quick]   the scene table (markdown) for docs/performance.md
  suite.py povray [--runs N]             rt against POV-Ray 3.7 and the JVM floor on the three-sphere scenes
  suite.py models [--runs N]             staged real models (RT_MODELS, default ../shared/models) at 1024²
  suite.py scaling [--runs N]            1 and 2 threads on the 10^5-triangle sphere

Every timing is the median wall time of N runs of the whole process; the runs of all
commands in a table are interleaved round by round, so load from other users of the
machine falls on all of them alike (compare ratios within one table)."""
import argparse, os, re, shutil, statistics, subprocess, sys, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "bench-out")
JAR = os.environ.get("RT_JAR", os.path.join(ROOT, "target", "rt.jar"))


def shared(name):
    """../shared/NAME beside the checkout, or beside any folder above it (a worktree)."""
    d = ROOT
    while os.path.dirname(d) != d:
        d = os.path.dirname(d)
        if os.path.isdir(os.path.join(d, "shared", name)):
            return os.path.join(d, "shared", name)
    return os.path.join(os.path.dirname(ROOT), "shared", name)


REF = os.environ.get("RT_REFERENCE", shared("reference"))
RT = ["java", "-jar", JAR]


def sh(cmd, stdin=None, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL):
    if stdin is None:
        return subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=stdout, stderr=stderr)
    with open(stdin, "rb") as i:
        return subprocess.run(cmd, stdin=i, stdout=stdout, stderr=stderr)


def timed(cmd, stdin=None):
    s = time.perf_counter()
    r = sh(cmd, stdin)
    if r.returncode != 0:
        raise SystemExit(f"failed ({r.returncode}): {' '.join(cmd)}")
    return time.perf_counter() - s


def medians(commands, runs):
    """commands: name -> (argv, stdin). Interleaved; returns name -> median seconds."""
    times = {k: [] for k in commands}
    for _ in range(runs):
        for k, (cmd, stdin) in commands.items():
            times[k].append(timed(cmd, stdin))
    return {k: statistics.median(v) for k, v in times.items()}


def generate(name, *args):
    path = os.path.join(OUT, name + ".rts")
    if not os.path.exists(path):
        with open(path, "wb") as f:
            r = subprocess.run(["java", "-jar", JAR, "generate", *args], stdout=f)
        if r.returncode != 0:
            raise SystemExit("generator failed: " + " ".join(args))
    return path


def floor():
    src = os.path.join(ROOT, "bench", "Floor.java")
    if not os.path.exists(os.path.join(OUT, "Floor.class")):
        subprocess.run(["javac", "-d", OUT, src], check=True)
    return ["java", "-Djava.awt.headless=true", "-cp", OUT, "Floor"]


def stats(scene, extra=()):
    """One run with --stats and a GC log: render/BVH ms, rays/s, heap figures."""
    log = os.path.join(OUT, "gc.log")
    if os.path.exists(log):
        os.remove(log)
    r = sh(["java", f"-Xlog:gc,gc+heap+exit:file={log}", "-jar", JAR, "--stats", *extra], scene, stderr=subprocess.PIPE)
    err = r.stderr.decode()
    f = {}
    m = re.search(r"(\d+) primitives \((\d+) triangles stored, (\d+) mesh instances\), (\d+) BVH nodes built in ([\d.]+) ms", err)
    f["prims"], f["stored"], f["inst"], f["nodes"], f["bvh"] = int(m[1]), int(m[2]), int(m[3]), int(m[4]), float(m[5])
    m = re.search(r"render ([\d.]+) ms with \d+ threads, ([\d.]+) M rays/s", err)
    f["render"], f["mrays"] = float(m[1]), float(m[2])
    m = re.search(r"(\d+) lines read in ([\d.]+) ms", err)
    f["read"] = float(m[2])
    text = open(log).read() if os.path.exists(log) else ""
    # heap in use: the most before any GC, or at exit; live: the most left after any GC
    before, after = [0], [0]
    for a, b in re.findall(r"(\d+)M->(\d+)M", text):
        before.append(int(a))
        after.append(int(b))
    m = re.search(r"garbage-first heap\s+total \d+K, used (\d+)K", text)
    at_exit = int(m[1]) // 1024 if m else 0
    f["heap"], f["live"] = max(max(before), at_exit), max(after)
    return f


def suite(args):
    scenes = {}
    if os.path.isdir(REF):
        for s in ("1s", "3s", "3s-with-checks"):
            scenes[s] = os.path.join(REF, s + ".rts")
    for n in (1000, 10000, 100000, 1000000):
        scenes[f"sphere {n:.0e}".replace("+0", "")] = generate(f"sphere-{n}", "sphere", str(n))
    scenes["checkerboard 100² (2·10⁴ tri)"] = generate("checkerboard-100", "checkerboard", "100")
    scenes["10³ random spheres"] = generate("spheres-1000", "spheres", "1000", "1")
    scenes["32² instances × 10⁵ tri"] = generate("instances-32-100000", "instances", "32", "100000", "1")
    if args.quick:
        scenes = {k: v for k, v in scenes.items() if "1e6" not in k and "instances" not in k}
    cmds = {"JVM floor (ImageIO, empty PNG)": (floor(), None)}
    cmds.update({k: (RT, v) for k, v in scenes.items()})
    med = medians(cmds, args.runs)
    fl = med.pop("JVM floor (ImageIO, empty PNG)")
    print(f"JVM floor: {fl:.3f} s (median of {args.runs})\n")
    print("| scene | placed primitives | stored triangles | whole process (s) | ÷ floor | read (ms) | BVH build (ms) | render (ms) | M rays/s | heap peak / max live after GC (MB) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for k, path in scenes.items():
        f = stats(path)
        print(f"| {k} | {f['prims']} | {f['stored']} | {med[k]:.2f} | {med[k] / fl:.2f} | {f['read']:.0f} | {f['bvh']:.0f} |"
              f" {f['render']:.0f} | {f['mrays']:.2f} | {f['heap']} / {f['live'] or 'no GC'} |")
        sys.stdout.flush()


def xmx(args):
    """The 10^6-triangle sphere under -Xmx of 150 bytes per triangle: it must complete."""
    path = generate("sphere-1000000", "sphere", "1000000")
    tris = 998000
    mb = tris * 150 // (1 << 20)
    r = sh(["java", f"-Xmx{mb}m", "-jar", JAR], path, stderr=subprocess.PIPE)
    print(f"-Xmx{mb}m ({tris} triangles × 150 B): exit {r.returncode} {r.stderr.decode().strip()[:200]}")


def povray_cmd(pov, png, size):
    """POV-Ray 3.7 on 2 threads, no anti-aliasing, no display; File_Gamma=1 writes the linear
    values as rt does (POV's default sRGB encoding would brighten its image, not change its time)."""
    if not shutil.which("povray"):
        raise SystemExit("povray is not installed (apt-get install povray)")
    return ["povray", f"+I{pov}", f"+O{png}", f"+W{size}", f"+H{size}", "-A", "+WT2", "-D", "-GA", "-V", "File_Gamma=1.0"]


def povray(args):
    pov = os.path.join(ROOT, "bench", "povray")
    cmds = {}
    for scene in ("3s", "3s-with-checks"):
        for size in (512, 2048):
            cmds[f"rt {scene} {size}²"] = (RT + ["--size", f"{size}x{size}", "-o", os.path.join(OUT, "rt.png")],
                                           os.path.join(REF, scene + ".rts"))
            cmds[f"povray {scene} {size}²"] = (povray_cmd(f"{pov}/{scene}.pov", f"{OUT}/pov.png", size), None)
    cmds["floor"] = (floor(), None)
    med = medians(cmds, args.runs)
    fl = med["floor"]
    print(f"JVM floor (empty 512² PNG): {fl:.3f} s; median of {args.runs} interleaved runs\n")
    print(f"| scene | size | rt (s) | POV-Ray (s) | POV-Ray ÷ rt | rt ÷ JVM floor |")
    print("|---|---:|---:|---:|---:|---:|")
    for scene in ("3s", "3s-with-checks"):
        for size in (512, 2048):
            a, b = med[f"rt {scene} {size}²"], med[f"povray {scene} {size}²"]
            print(f"| {scene} | {size}² | {a:.2f} | {b:.2f} | {b / a:.2f} | {a / fl:.2f} |")


def models(args):
    """Real models, staged as a user would (Generate obj --stage: ground, key and fill light,
    shadows, one mirror bounce), at 1024², rt against POV-Ray on the same scene translated by
    rts2pov.py. Every OBJ in RT_MODELS (default ../shared/models) gets a row: nothing is tuned
    to particular models."""
    src = os.environ.get("RT_MODELS", shared("models"))
    objs = sorted(f for f in os.listdir(src) if f.lower().endswith(".obj")) if os.path.isdir(src) else []
    if not objs:
        raise SystemExit(f"no OBJ models in {src} (set RT_MODELS)")
    size, cmds, scenes = 1024, {}, {}
    for obj in objs:
        name = os.path.splitext(obj)[0]
        rts = generate("staged-" + name, "obj", "--stage", os.path.join(src, obj))
        pov = os.path.join(OUT, f"staged-{name}.pov")
        if not os.path.exists(pov):
            with open(pov, "wb") as f:
                subprocess.run([sys.executable, os.path.join(ROOT, "bench", "povray", "rts2pov.py"), rts], stdout=f, check=True)
        scenes[name] = rts
        cmds[f"rt {name}"] = (RT + ["--size", f"{size}x{size}", "-o", os.path.join(OUT, f"staged-{name}-rt.png")], rts)
        cmds[f"povray {name}"] = (povray_cmd(pov, os.path.join(OUT, f"staged-{name}-pov.png"), size), None)
    med = medians(cmds, args.runs)
    print(f"Staged models at {size}², whole process, median of {args.runs} interleaved runs\n")
    print("| model | triangles | rt (s) | POV-Ray (s) | POV-Ray ÷ rt | rt read / BVH / render (ms) | M rays/s |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, rts in scenes.items():
        f = stats(rts, ["--size", f"{size}x{size}"])
        a, b = med[f"rt {name}"], med[f"povray {name}"]
        print(f"| {name} | {f['stored']} | {a:.2f} | {b:.2f} | {b / a:.2f} | {f['read']:.0f} / {f['bvh']:.0f} / {f['render']:.0f} | {f['mrays']:.2f} |")
        sys.stdout.flush()


def scaling(args):
    path = generate("sphere-100000", "sphere", "100000")
    renders = {1: [], 2: []}
    for _ in range(args.runs):
        for t in (1, 2):
            renders[t].append(stats(path, ["--threads", str(t), "--size", "2048x2048"])["render"])
    r1, r2 = statistics.median(renders[1]), statistics.median(renders[2])
    print(f"10^5-triangle sphere, 2048², render time median of {args.runs}: 1 thread {r1:.0f} ms, 2 threads {r2:.0f} ms,"
          f" speed-up {r1 / r2:.2f}x")
    subprocess.run(["javac", "-cp", JAR, "-d", OUT, os.path.join(ROOT, "bench", "ThreadScaling.java")], check=True)
    r = subprocess.run(["java", "-cp", JAR + os.pathsep + OUT, "ThreadScaling", path, "1024", str(max(9, args.runs))],
                       stdout=subprocess.PIPE, check=True)
    print("10^5-triangle sphere, 1024², " + r.stdout.decode().strip())


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["suite", "povray", "models", "scaling", "xmx"])
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--quick", action="store_true", help="leave out the 10^6-triangle and instanced scenes")
    a = p.parse_args()
    os.makedirs(OUT, exist_ok=True)
    {"suite": suite, "povray": povray, "models": models, "scaling": scaling, "xmx": xmx}[a.what](a)
