#!/usr/bin/env python3
"""PNG encoding choices for rt.output.PngWriter, measured as a cold process pays them.

  bench/png-cold.py [--runs N] [--variants sub:4:default,sub:1:default,...] IMAGE.png ...

For each image (real renders: make them with rt first) and each variant FILTER:LEVEL:STRATEGY
(see bench/PngCold.java), runs a fresh JVM that encodes the image once, N times, all
variants of an image interleaved round by round; prints the median encode time (CPU of the
encoding thread, so that load from other users counts little) and the
file size. Every file written is decoded again here, by Python's own zlib and a PNG
unfilter written from the specification (ISO/IEC 15948 §9), and must give the pixels back.
"""
import argparse, os, statistics, struct, subprocess, sys, zlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "bench-out", "pngcold")
DEFAULT = ("sub:4:default,sub:1:default,sub:2:default,sub:6:default,up:4:default,up:1:default,"
           "none:4:default,paeth:4:default,adaptive:4:default,subrepeat:4:default,subrepeat:1:default,"
           "sub:4:filtered,sub:1:filtered")


def decode(path):
    """(width, height, rows of bytes) of an 8-bit RGB PNG, every CRC checked."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "signature"
    pos, idat, w = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        crc, = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])
        assert zlib.crc32(kind + body) == crc, f"CRC of {kind}"
        if kind == b"IHDR":
            w, h, depth, colour, comp, filt, inter = struct.unpack(">IIBBBBB", body)
            assert (depth, colour, comp, filt, inter) == (8, 2, 0, 0, 0)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = 3 * w
    assert len(raw) == h * (stride + 1), "scanline bytes"
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 3] if i >= 3 else 0
            b = prev[i]
            c = prev[i - 3] if i >= 3 else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
            else:
                assert f == 0, f"filter {f}"
        rows.append(bytes(line))
        prev = line
    return w, h, rows


def raw_rows(path):
    d = open(path, "rb").read()
    w, h = struct.unpack(">II", d[:8])
    px = d[8:]
    return w, h, [b"".join(px[4 * (y * w + x) + 1:4 * (y * w + x) + 4] for x in range(w)) for y in range(h)]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--variants", default=DEFAULT)
    ap.add_argument("--no-check", action="store_true")
    ap.add_argument("images", nargs="+")
    a = ap.parse_args()
    os.makedirs(OUT, exist_ok=True)
    subprocess.run(["javac", "-d", OUT, os.path.join(ROOT, "bench", "PngCold.java")], check=True)
    java = ["java", "-Djava.awt.headless=true", "-cp", OUT, "PngCold"]
    variants = [v.split(":") for v in a.variants.split(",")]
    print(f"load average {os.getloadavg()[0]:.2f}; median of {a.runs} cold runs")
    print(f"{'image':<24} {'variant':<22} {'encode CPU ms':>13} {'bytes':>9}")
    for image in a.images:
        name = os.path.splitext(os.path.basename(image))[0]
        raw = os.path.join(OUT, name + ".raw")
        subprocess.run(java + ["raw", image, raw], check=True)
        times = {tuple(v): [] for v in variants}
        size = {}
        for _ in range(a.runs):
            for v in variants:
                png = os.path.join(OUT, f"{name}-{'-'.join(v)}.png")
                r = subprocess.run(java + ["time", *v, raw, png], check=True, capture_output=True, text=True)
                t, n = map(int, r.stdout.split())
                times[tuple(v)].append(t / 1e6)
                size[tuple(v)] = n
        if not a.no_check:
            expected = raw_rows(raw)
            for v in variants:
                png = os.path.join(OUT, f"{name}-{'-'.join(v)}.png")
                assert decode(png) == expected, f"{png} does not decode to the image"
        for v in variants:
            print(f"{name:<24} {':'.join(v):<22} {statistics.median(times[tuple(v)]):13.1f} {size[tuple(v)]:9d}")
    print(f"load average {os.getloadavg()[0]:.2f}" + ("" if a.no_check else "; every file decoded back to its pixels"))


if __name__ == "__main__":
    main()
