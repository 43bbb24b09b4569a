#!/usr/bin/env python3
"""Two whole-process figures a user sees (issue 9, items 3 and 4), for one or more jars at once.

  memory-adaptive.py memory   [--runs N] [JAR...]   peak RSS of 10^6 triangles above an empty scene's run
  memory-adaptive.py adaptive [--runs N] [JAR...]   --adaptive --spp 16 against --spp 16 on 3s: time, RMSE

JAR defaults to target/rt.jar (build it first: mvn -q -B package -DskipTests); give several
(e.g. main's jar and yours) to compare them in one run. The runs of every jar and command
are interleaved round by round, so load from other users of the machine falls on all alike;
each figure is the median of N runs (default 5), and ratios are taken within one jar's runs.
CPU is user + system time of the process (all its threads, the JIT's included).

memory: `/usr/bin/time -f %M` (peak resident set, KB) and wall time of `java -jar JAR <
scene > /dev/null` for the tessellated sphere of `rt.tools.Generate sphere 1000000`
(998,000 triangles) and for the same file without the sphere (camera, light, plane: the
empty scene), in bench-out/.

adaptive: wall time of `java -jar JAR [--adaptive] --spp 16 -o FILE 3s.rts` (512x512) and
the RMSE, in 8-bit levels over all channels, of both images against a ground truth rendered
once with --spp 256 by the first jar (cached in bench-out/truth-3s-512-256spp.png).
"""
import argparse, os, statistics, subprocess, sys, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "bench-out")
REF = os.path.join(os.path.dirname(ROOT), "shared", "reference")


def scene_3s():
    for p in (os.path.join(REF, "3s.rts"), os.path.join(ROOT, "scenes", "course", "3s.rts")):
        if os.path.exists(p):
            return p
    raise SystemExit("no 3s.rts in ../shared/reference or scenes/course")


def run(cmd, stdin=None):
    """Runs cmd under /usr/bin/time; returns its peak RSS in KB and its CPU time (user + system) in s."""
    with open(stdin or os.devnull, "rb") as i:
        r = subprocess.run(["/usr/bin/time", "-f", "%M %U %S"] + cmd, stdin=i, stdout=subprocess.DEVNULL,
                           stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        raise SystemExit(f"failed ({r.returncode}): {' '.join(cmd)}\n{r.stderr}")
    kb, user, system = r.stderr.strip().splitlines()[-1].split()
    return int(kb), float(user) + float(system)


def interleaved(commands, runs):
    """commands: key -> (argv, stdin). Returns key -> list of (rss KB, wall s, CPU s)."""
    out = {k: [] for k in commands}
    for _ in range(runs):
        for k, (cmd, stdin) in commands.items():
            start = time.perf_counter()
            kb, cpu = run(cmd, stdin)
            out[k].append((kb, time.perf_counter() - start, cpu))
    return out


def name(jar):
    return os.path.relpath(jar, ROOT) if jar.startswith(ROOT) else jar


def med(xs):
    return statistics.median(xs)


def memory(jars, runs):
    os.makedirs(OUT, exist_ok=True)
    sphere = os.path.join(OUT, "sphere-1e6.rts")
    if not os.path.exists(sphere):
        with open(sphere, "wb") as f:
            # the old entry (an alias of rt generate), which jars built before the subcommand have too
            subprocess.run(["java", "-cp", jars[0], "rt.tools.Generate", "sphere", "1000000"], stdout=f, check=True)
    empty = os.path.join(OUT, "sphere-1e6-empty.rts")
    triangles = 0
    with open(sphere) as f, open(empty, "w") as e:
        for line in f:  # the header up to the first vertex of the sphere: camera, light, plane, materials
            if line.startswith("rv"):
                break
            e.write(line)
        triangles = sum(1 for line in f if line.startswith("ts"))
    cmds = {}
    for j in jars:
        cmds[(j, "empty")] = (["java", "-jar", j], empty)
        cmds[(j, "sphere")] = (["java", "-jar", j], sphere)
    res = interleaved(cmds, runs)
    print("| jar | empty scene: peak RSS (MB) | 10^6 triangles: peak RSS (MB) | above empty, bytes/triangle "
          "| 10^6 triangles: wall / CPU (s) | empty scene: wall / CPU (s) |")
    print("|---|---:|---:|---:|---:|---:|")
    for j in jars:
        e, s = res[(j, "empty")], res[(j, "sphere")]
        ek, sk = med(x[0] for x in e), med(x[0] for x in s)
        print(f"| {name(j)} | {ek / 1024:.1f} | {sk / 1024:.1f} | {(sk - ek) * 1024 / triangles:.0f} "
              f"| {med(x[1] for x in s):.2f} / {med(x[2] for x in s):.2f} | {med(x[1] for x in e):.2f} / {med(x[2] for x in e):.2f} |")
    print(f"\n({triangles} triangles; median of {runs} interleaved runs; load average "
          f"{' '.join(open('/proc/loadavg').read().split()[:3])} at the end)")


def rmse(a, b):
    """RMSE in 8-bit levels of two same-size PNGs, by ImageIO in a small Java program."""
    src = os.path.join(OUT, "Rmse.java")
    with open(src, "w") as f:
        f.write("""import javax.imageio.ImageIO; import java.awt.image.BufferedImage; import java.io.File;
public class Rmse { public static void main(String[] a) throws Exception {
  BufferedImage t = ImageIO.read(new File(a[0])), m = ImageIO.read(new File(a[1])); double s = 0; long n = 0;
  for (int y = 0; y < t.getHeight(); y++) for (int x = 0; x < t.getWidth(); x++) { int p = t.getRGB(x, y), q = m.getRGB(x, y);
    for (int c = 0; c < 24; c += 8) { double d = ((p >> c) & 255) - ((q >> c) & 255); s += d * d; n++; } }
  System.out.println(Math.sqrt(s / n)); } }
""")
    r = subprocess.run(["java", "-Djava.awt.headless=true", src, a, b], capture_output=True, text=True, check=True)
    return float(r.stdout)


def adaptive(jars, runs):
    os.makedirs(OUT, exist_ok=True)
    scene = scene_3s()
    truth = os.path.join(OUT, "truth-3s-512-256spp.png")
    if not os.path.exists(truth):
        subprocess.run(["java", "-jar", jars[0], "--spp", "256", "-o", truth, scene], check=True)
    cmds = {}
    for i, j in enumerate(jars):
        for mode, args in (("u16", ["--spp", "16"]), ("a16", ["--adaptive", "--spp", "16"])):
            cmds[(j, mode)] = (["java", "-jar", j] + args + ["-o", os.path.join(OUT, f"3s-{mode}-{i}.png"), scene], None)
    res = interleaved(cmds, runs)
    print("| jar | `--spp 16` wall / CPU (s) | `--adaptive --spp 16` wall / CPU (s) | ratio wall / CPU "
          "| RMSE `--spp 16` | RMSE adaptive | RMSE ratio |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for i, j in enumerate(jars):
        u, a = med(x[1] for x in res[(j, "u16")]), med(x[1] for x in res[(j, "a16")])
        uc, ac = med(x[2] for x in res[(j, "u16")]), med(x[2] for x in res[(j, "a16")])
        ru = rmse(truth, os.path.join(OUT, f"3s-u16-{i}.png"))
        ra = rmse(truth, os.path.join(OUT, f"3s-a16-{i}.png"))
        print(f"| {name(j)} | {u:.2f} / {uc:.2f} | {a:.2f} / {ac:.2f} | {a / u:.2f} / {ac / uc:.2f} "
              f"| {ru:.3f} | {ra:.3f} | {ra / ru:.3f} |")
    print(f"\n(3s at 512x512; median of {runs} interleaved runs; truth: --spp 256; load average "
          f"{' '.join(open('/proc/loadavg').read().split()[:3])} at the end)")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["memory", "adaptive"])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("jars", nargs="*")
    a = ap.parse_intermixed_args()
    jars = [os.path.abspath(j) for j in a.jars] or [os.path.join(ROOT, "target", "rt.jar")]
    (memory if a.what == "memory" else adaptive)(jars, a.runs)


if __name__ == "__main__":
    main()
