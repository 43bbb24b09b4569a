#!/usr/bin/env python3
"""The rt benchmark suite: whole-process timings of a fixed set of scenes, with figures
from rt --stats and the GC log. Run through bench/run-suite.sh (which builds the jar).

  suite.py suite  [--runs N] [--quick]   the scene table (markdown) for docs/performance.md
  suite.py povray [--runs N]             rt against POV-Ray 3.7 and the JVM floor on the three-sphere scenes
  suite.py models [--runs N]             staged real models (RT_MODELS, default ../shared/models) at 1024²
  suite.py scaling [--runs N]            1 and 2 threads on the 10^5-triangle sphere
  suite.py load   [--runs N] [--big] [--jars A.jar,B.jar]
                                         issue 17: 10^6 triangles from a file and a pipe (10^7 with --big),
                                         staging a 10^6-face OBJ and rendering it; wall, CPU, peak RSS, --stats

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


def obj_from_sphere(rts, obj):
    """The tessellated sphere's mesh (the lines after its 'rv 0') as an OBJ with normals: v, vn, f a//a b//b c//c."""
    if os.path.exists(obj):
        return obj
    with open(rts) as i, open(obj + ".tmp", "w") as o:
        on = False
        for line in i:
            f = line.split()
            if not f:
                continue
            if f[0] == "rv":
                on = True
            elif on and f[0] == "vv":
                o.write(f"v {f[1]} {f[2]} {f[3]}\nvn {f[4]} {f[5]} {f[6]}\n")
            elif on and f[0] == "ts":
                a, b, c = (int(x) + 1 for x in f[1:4])
                o.write(f"f {a}//{a} {b}//{b} {c}//{c}\n")
    os.replace(obj + ".tmp", obj)
    return obj


def measured(cmd, stdin=None, stdout=None):
    """Wall s, CPU s (user + system) and peak RSS (MB) of one run under /usr/bin/time."""
    out = open(stdout, "wb") if stdout else subprocess.DEVNULL
    try:
        with open(stdin or os.devnull, "rb") as i:
            s = time.perf_counter()
            r = subprocess.run(["/usr/bin/time", "-f", "%M %U %S"] + cmd, stdin=i, stdout=out, stderr=subprocess.PIPE, text=True)
            wall = time.perf_counter() - s
    finally:
        if stdout:
            out.close()
    if r.returncode != 0:
        raise SystemExit(f"failed ({r.returncode}): {' '.join(cmd)}\n{r.stderr[-2000:]}")
    kb, user, system = r.stderr.strip().splitlines()[-1].split()
    return wall, float(user) + float(system), int(kb) / 1024


def load_stats(jar, scene):
    """--stats of one run: read ms and MB/s, build ms, M triangles/s, SAH cost, render ms."""
    r = subprocess.run(["java", "-jar", jar, "--stats", "-o", os.devnull, scene], stdout=subprocess.DEVNULL,
                       stderr=subprocess.PIPE, text=True)
    e = r.stderr
    m = re.search(r"lines read in ([\d.]+) ms", e)
    read = float(m.group(1)) if m else float("nan")
    m = re.search(r"\(([\d.]+) MB, ([\d.]+) MB/s\)", e)
    mbs = float(m.group(2)) if m else float("nan")
    m = re.search(r"(\d+) triangles stored.*BVH nodes built in ([\d.]+) ms", e)
    tri, build = (int(m.group(1)), float(m.group(2))) if m else (0, float("nan"))
    m = re.search(r"SAH cost ([\d.]+)", e)
    sah = m.group(1) if m else "—"
    m = re.search(r"render ([\d.]+) ms", e)
    render = float(m.group(1)) if m else float("nan")
    return read, mbs, build, tri / build / 1e3 if build == build and build > 0 else float("nan"), sah, render


def load(args):
    """Issue 17's rows: whole-process wall / CPU / peak RSS, every command of every jar interleaved."""
    jars = [os.path.abspath(j) for j in (args.jars.split(",") if args.jars else [JAR])]
    s6 = generate("sphere-1e6", "sphere", "1000000")
    scenes = {"10^6 triangles, file": s6}
    if args.big:
        scenes["10^7 triangles, file"] = generate("sphere-1e7", "sphere", "10000000")
    empty = os.path.join(OUT, "sphere-1e6-empty.rts")
    if not os.path.exists(empty):
        with open(s6) as i, open(empty, "w") as o:
            for line in i:
                if line.startswith("rv "):
                    break
                o.write(line)
    obj = obj_from_sphere(s6, os.path.join(OUT, "sphere-1e6.obj"))
    rows = {}
    for j in jars:
        for name, path in scenes.items():
            rows[(j, name)] = (["java", "-jar", j, "-o", os.devnull, path], None, None)
        rows[(j, "10^6 triangles, pipe")] = (["sh", "-c", f"cat {s6} | java -jar {j} > /dev/null"], None, None)
        rows[(j, "empty scene (RSS base)")] = (["java", "-jar", j, "-o", os.devnull, empty], None, None)
        staged = os.path.join(OUT, f"staged-1e6-{abs(hash(j)) % 10000}.rts")
        rows[(j, "stage a 10^6-face OBJ")] = (["java", "-cp", j, "rt.tools.Generate", "obj", "--stage", obj], None, staged)
        rows[(j, "render the staged OBJ")] = (["java", "-jar", j, "-o", os.devnull, staged], None, None)
    got = {k: [] for k in rows}
    for _ in range(args.runs):
        for k, (cmd, stdin, stdout) in rows.items():
            got[k].append(measured(cmd, stdin, stdout))
    print(f"load average at the end: {' '.join(f'{x:.2f}' for x in os.getloadavg())}; median of {args.runs} interleaved runs")
    print()
    print("| jar | input | wall (s) | CPU (s) | CPU ÷ wall | peak RSS (MB) | above empty (B/triangle) |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for (j, name), v in got.items():
        w, c, m = (statistics.median(x[i] for x in v) for i in range(3))
        base = statistics.median(x[2] for x in got[(j, "empty scene (RSS base)")])
        n = 1e7 if "10^7" in name else 1e6
        per = f"{(m - base) * 1048576 / (0.998 * n):.0f}" if "triangles, file" in name else ""
        print(f"| {os.path.basename(j)} | {name} | {w:.2f} | {c:.2f} | {c / w:.2f} | {m:.0f} | {per} |")
    print()
    print("| jar | input | read (ms) | MB/s | BVH build (ms) | M triangles/s | SAH cost | render (ms) |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    for j in jars:
        for name, path in scenes.items():
            read, mbs, build, mtri, sah, render = load_stats(j, path)
            print(f"| {os.path.basename(j)} | {name} | {read:.0f} | {mbs:.0f} | {build:.0f} | {mtri:.2f} | {sah} | {render:.0f} |")


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["suite", "povray", "models", "scaling", "xmx", "load"])
    p.add_argument("--big", action="store_true", help="load: also the 10^7-triangle sphere")
    p.add_argument("--jars", help="load: comma-separated jars to compare (default: RT_JAR or target/rt.jar)")
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--quick", action="store_true", help="leave out the 10^6-triangle and instanced scenes")
    a = p.parse_args()
    os.makedirs(OUT, exist_ok=True)
    {"suite": suite, "povray": povray, "models": models, "scaling": scaling, "xmx": xmx, "load": load}[a.what](a)
