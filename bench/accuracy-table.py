#!/usr/bin/env python3
"""Markdown tables for docs/accuracy.md from the benchmark's CSV: RMSE / CPU ms per scene and setting."""
import csv, sys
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
        f"{float(cell[s, k]['rmse_levels']):.2f} / {float(cell[s, k]['render_cpu_ms_best_1thread']):.0f} / {float(cell[s, k]['mean_spp']):.1f}"
        for k in settings) + " |")
print("\nLargest pixel difference (levels) / % of pixels more than 1 level off / whole-process wall ms:\n")
print("| scene | " + " | ".join(settings) + " |")
print("|---|" + "---|" * len(settings))
for s in scenes:
    print(f"| {s} | " + " | ".join(
        f"{cell[s, k]['max_diff_levels']} / {float(cell[s, k]['pct_over_1_level']):.1f} / {float(cell[s, k]['process_ms']):.0f}"
        for k in settings) + " |")
