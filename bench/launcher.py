#!/usr/bin/env python3
"""The launcher (bin/rt of the distribution) against `java -jar`: whole-process wall and CPU
time, runs of all commands of a table taken in turn, round by round (as suite.py does), so that
load from other users of the machine falls on all of them alike: compare the ratios.

  launcher.py startup [--runs N] [--sizes 16x16,512x512]
                                   bin/rt (its archive made) against java -jar, per JDK
  launcher.py flags [--runs N]     which JVM flags win, with the archive, small and large renders
  launcher.py first [--runs N]     the first run (no archive yet: it is made in the background)

DIST is the unpacked distribution (default: target/rt-*.tar.gz unpacked into
bench-out/launcher/); JDKS the java homes to measure (default: /usr/lib/jvm/java-17-openjdk-amd64
and /usr/lib/jvm/temurin-25-jdk-amd64 where present). Its own cache folder is
bench-out/launcher/cache (XDG_CACHE_HOME), so the user's is untouched."""
import argparse, glob, re, os, shutil, statistics, subprocess, sys, tarfile, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "bench-out", "launcher")
SCENE = os.path.join(ROOT, "scenes", "course", "3s-with-checks.rts")
JDKS = [j for j in os.environ.get("JDKS", "/usr/lib/jvm/java-17-openjdk-amd64 /usr/lib/jvm/temurin-25-jdk-amd64").split()
        if os.path.exists(os.path.join(j, "bin", "java"))]


def dist():
    d = os.environ.get("DIST")
    if d:
        return d
    archives = sorted(glob.glob(os.path.join(ROOT, "target", "rt-*.tar.gz")))
    if not archives:
        raise SystemExit("no target/rt-*.tar.gz: build it with mvn -B -Pdist package -DskipTests")
    shutil.rmtree(os.path.join(OUT, "dist"), ignore_errors=True)
    with tarfile.open(archives[-1]) as t:
        t.extractall(os.path.join(OUT, "dist"))
    return glob.glob(os.path.join(OUT, "dist", "rt-*"))[0]


def run(cmd, env):
    """Wall seconds and CPU seconds (user + system, children included) of one run."""
    s = time.perf_counter()
    p = subprocess.Popen(cmd, env=env, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - s
    err = p.stderr.read().decode()
    if status != 0 or err:
        raise SystemExit(f"failed ({status}): {' '.join(cmd)}\n{err}")
    return wall, usage.ru_utime + usage.ru_stime


def table(commands, runs, env, baseline):
    """commands: name -> argv, run in turn each round; prints median wall, CPU and the ratios to baseline."""
    wall = {k: [] for k in commands}
    cpu = {k: [] for k in commands}
    for _ in range(runs):
        for k, cmd in commands.items():
            w, c = run(cmd, env)
            wall[k].append(w)
            cpu[k].append(c)
    b_w, b_c = statistics.median(wall[baseline]), statistics.median(cpu[baseline])
    print(f"| command | wall (median of {runs}) | × {baseline} | CPU user+sys | × {baseline} |")
    print("|---|---|---|---|---|")
    for k in commands:
        w, c = statistics.median(wall[k]), statistics.median(cpu[k])
        print(f"| {k} | {w:.3f} s | {w / b_w:.2f} | {c:.3f} s | {c / b_c:.2f} |")
    print()


def env_for(jdk):
    e = dict(os.environ)
    e["JAVA_HOME"] = jdk
    e["XDG_CACHE_HOME"] = os.path.join(OUT, "cache")
    e.pop("RT_JAVA_OPTS", None)
    e.pop("RT_CACHE", None)
    return e


def warm(d, env):
    """Runs bin/rt until its archive is made (the first run trains in the background)."""
    for _ in range(120):
        subprocess.run([os.path.join(d, "bin", "rt"), "--size", "8x8", "-o", "/dev/null", SCENE], env=env, check=True)
        cache = os.path.join(env["XDG_CACHE_HOME"], "rt")
        if any(not f.endswith(".lock") for f in os.listdir(cache)) and not any(f.endswith(".lock") for f in os.listdir(cache)):
            return
        time.sleep(1)
    raise SystemExit("the archive was not made")


def load():
    return " ".join(open("/proc/loadavg").read().split()[:3])


def startup(args):
    d = dist()
    for jdk in JDKS:
        env = env_for(jdk)
        warm(d, env)
        java = os.path.join(jdk, "bin", "java")
        jar = os.path.join(d, "lib", "rt.jar")
        for size in args.sizes:
            line = ["--size", size, "-o", "/dev/null", SCENE]
            print(f"{os.path.basename(jdk)}, 3s-with-checks at {size}, load before: {load()}")
            table({"java -jar": [java, "-jar", jar] + line, "bin/rt": [os.path.join(d, "bin", "rt")] + line}, args.runs, env, "java -jar")
        print(f"load after: {load()}\n")


def archive_for(jdk, d, flags, env):
    """An archive made as the launcher makes one, with these flags (CDS on 17-24, AOT cache on 25+)."""
    java = os.path.join(jdk, "bin", "java")
    jar = os.path.join(d, "lib", "rt.jar")
    aot = int(open(os.path.join(jdk, "release")).read().split('JAVA_VERSION="')[1].split(".")[0].split('"')[0]) >= 25
    path = os.path.join(OUT, "archives", os.path.basename(jdk) + "-" + re.sub("[^A-Za-z0-9]+", "_", "".join(flags)) + (".aot" if aot else ".jsa"))
    if not os.path.exists(path):
        os.makedirs(os.path.dirname(path), exist_ok=True)
        make = [f"-XX:AOTCacheOutput={path}"] if aot else [f"-XX:ArchiveClassesAtExit={path}"]
        subprocess.run([java] + flags + make + ["-Drt.training=true", "-jar", jar, "--size", "256x256", "-o", "/dev/null",
                        os.path.join(d, "share", "rt", "training.rts")], env=env, check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return ([f"-XX:AOTCache={path}", "-Xlog:aot=off,cds=off"] if aot else [f"-XX:SharedArchiveFile={path}", "-Xlog:cds=off,cds+dynamic=off"])


def flags(args):
    d = dist()
    jar = os.path.join(d, "lib", "rt.jar")
    variants = {
        "java -jar": [],
        "archive": None,
        "archive, SerialGC": ["-XX:+UseSerialGC"],
        "archive, -UsePerfData": ["-XX:-UsePerfData"],
        "archive, TieredStopAtLevel=1": ["-XX:TieredStopAtLevel=1"],
        "archive, SerialGC, -UsePerfData": ["-XX:+UseSerialGC", "-XX:-UsePerfData"],
        "archive, SerialGC, -UsePerfData, TieredStopAtLevel=1": ["-XX:+UseSerialGC", "-XX:-UsePerfData", "-XX:TieredStopAtLevel=1"],
    }
    for jdk in JDKS:
        env = env_for(jdk)
        java = os.path.join(jdk, "bin", "java")
        commands = {}
        for name, f in variants.items():
            if name == "java -jar":
                commands[name] = [java, "-jar", jar]
            else:
                f = f or []
                commands[name] = [java] + f + archive_for(jdk, d, f, env) + ["-jar", jar]
        for scene, size in args.renders:
            print(f"{os.path.basename(jdk)}, {os.path.basename(scene)} at {size}, load before: {load()}")
            table({k: v + ["--size", size, "-o", "/dev/null", scene] for k, v in commands.items()}, args.runs, env, "java -jar")
        print(f"load after: {load()}\n")


def first(args):
    """Each round: an empty cache, then bin/rt (its first run), java -jar, and how long until the archive is there."""
    d = dist()
    for jdk in JDKS:
        env = env_for(jdk)
        java = os.path.join(jdk, "bin", "java")
        jar = os.path.join(d, "lib", "rt.jar")
        line = ["-o", "/dev/null", SCENE]
        times = {"java -jar": [], "bin/rt, first run": [], "archive ready after": []}
        print(f"{os.path.basename(jdk)}, 3s-with-checks at 512x512, load before: {load()}")
        for _ in range(args.runs):
            shutil.rmtree(env["XDG_CACHE_HOME"], ignore_errors=True)
            times["java -jar"].append(run([java, "-jar", jar] + line, env)[0])
            s = time.perf_counter()
            times["bin/rt, first run"].append(run([os.path.join(d, "bin", "rt")] + line, env)[0])
            cache = os.path.join(env["XDG_CACHE_HOME"], "rt")
            while any(f.endswith(".lock") for f in os.listdir(cache)):
                time.sleep(0.05)
            times["archive ready after"].append(time.perf_counter() - s)
        for k, v in times.items():
            print(f"| {k} | {statistics.median(v):.3f} s (median of {args.runs}) |")
        print(f"load after: {load()}\n")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("table", choices=["startup", "flags", "first"])
    p.add_argument("--runs", type=int, default=10)
    p.add_argument("--sizes", default="512x512", help="startup: the render sizes, comma-separated (16x16: fixed costs alone)")
    p.add_argument("--small", action="store_true", help="flags: the small render only (3s-with-checks at 512x512)")
    p.add_argument("--large", action="store_true", help="flags: the large renders only")
    a = p.parse_args()
    a.sizes = a.sizes.split(",")
    small = [(SCENE, "512x512")]
    large = [(SCENE, "1024x1024"), (os.path.join(ROOT, "scenes", "showcase.rts"), "1024x1024")]
    if os.environ.get("RT_BIG"):  # e.g. a 10^6-triangle mesh: rt generate sphere 1000000 > big.rts
        large.append((os.environ["RT_BIG"], "512x512"))
    a.renders = small if a.small else large if a.large else small + large
    {"startup": startup, "flags": flags, "first": first}[a.table](a)


if __name__ == "__main__":
    main()
