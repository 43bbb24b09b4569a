#!/usr/bin/env python3
"""Markdown tables for docs/accuracy.md from the benchmark's CSV: RMSE / CPU ms per scene and setting."""
import csv, sys


def ms(v):
    v = float(v)
    return f"{v:.1f}" if v < 10 else f"{v:.0f}"

from collections import OrderedDict

rows = list(csv.DictReader(open(sys.argv[1] if len(sys.argv) > 1 else "docs/accuracy.csv")))
settings = list(OrderedDict.fromkeys(r["setting"] for r in rows))
scenes = list(OrderedDict.fromkeys(r["scene"] for r in rows))
cell = {(r["scene"], r["setting"]): r for r in rows}
print("RMSE (8-bit levels) / render time (CPU ms, 1 thread) / mean samples per pixel:\n")
print("| scene | " + " | ".join(settings) + " |")
print("|---|" + "---|" * len(settings))
for s in scenes:
    print(f"| {s} | " + " | ".join(
        f"{float(cell[s, k]['rmse_levels']):.2f} / {ms(cell[s, k]['render_cpu_ms_best_1thread'])} / {float(cell[s, k]['mean_spp']):.1f}"
        for k in settings) + " |")
print("\nLargest pixel difference (levels) / % of pixels more than 1 level off / whole-process wall ms:\n")
print("| scene | " + " | ".join(settings) + " |")
print("|---|" + "---|" * len(settings))
for s in scenes:
    print(f"| {s} | " + " | ".join(
        f"{cell[s, k]['max_diff_levels']} / {float(cell[s, k]['pct_over_1_level']):.1f} / {float(cell[s, k]['process_ms']):.0f}"
        for k in settings) + " |")

# Where the adaptive (max 64) curve crosses uniform 16's RMSE, interpolated log-log between its thresholds
import math
print("\nTime at which adaptive (max 64, T = 16/8/4/2/1, interpolated log-log) reaches uniform 16's RMSE,"
      " as a share of uniform 16's time; uniform 16's time over uniform 1's:\n")
print("| scene | uniform 16 RMSE | uniform 16 CPU ms | adaptive 64 at that RMSE, ms | share of u16 time | u16 / u1 time |")
print("|---|---|---|---|---|---|")
for s in scenes:
    u16 = cell[s, "uniform 16"]
    target, t16 = float(u16["rmse_levels"]), float(u16["render_cpu_ms_best_1thread"])
    curve = sorted((float(r["render_cpu_ms_best_1thread"]), float(r["rmse_levels"])) for r in rows
                   if r["scene"] == s and r["adaptive"] == "true" and r["max_spp"] == "64")
    t = None
    if curve[0][1] <= target:
        t = curve[0][0]  # already better at its cheapest setting
        note = "≤ "
    else:
        note = ""
        for (ta, ea), (tb, eb) in zip(curve, curve[1:]):
            if ea > target >= eb:
                f = math.log(ea / target) / math.log(ea / eb)
                t = math.exp(math.log(ta) + f * math.log(tb / ta))
                break
    ratio = float(u16["render_cpu_ms_best_1thread"]) / float(cell[s, "uniform 1"]["render_cpu_ms_best_1thread"])
    print(f"| {s} | {target:.2f} | {ms(t16)} | {note}{ms(t) if t else 'not reached'} | "
          f"{(note + f'{t / t16:.2f}') if t else '—'} | {ratio:.1f} |")
