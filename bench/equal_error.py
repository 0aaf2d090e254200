#!/usr/bin/python3
"""The random campaign's equal-error comparison against Monte Carlo.

    /usr/bin/python3 bench/equal_error.py docs/validation_random.csv

For each scene and preset: how long murk's reference path tracer would need
for a whole 320 x 240 frame with the DOM's frame error, against the DOM's
solve plus render. The reference traced the scene's lattice (16 x 12 pixels,
plus the cable's, taken as 192: that may overstate its time by up to 1.5x)
in one band for its budget (the CSV's reference_seconds: 8 s, more where 8 s
left it too noisy), reaching relative standard error se; its
error falls as 1 / sqrt(time), and its relative standard error is the same
measure as the frame error (RMS over pixels over RMS radiance). So it needs
budget * (pixels / 192) * (se / e)^2 for error e. Scenes whose frame is not
judged (frame_error nan: the reference too noisy) are left out. Errors below
0.5 % are taken as 0.5 % (the reference's noise is subtracted from them, and
smaller values are not resolved). The DOM's time covers three bands on two
threads; the reference's is one band on one thread.
"""
import csv
import math
import statistics
import sys

FRAME_PIXELS, REFERENCE_PIXELS = 320 * 240, 16 * 12
FLOOR = 0.005


def main(path):
    rows = list(csv.DictReader(open(path)))
    print("| preset | scenes | DOM s (median) | Monte Carlo s at the DOM's error (median) "
          "| speed-up: 5th percentile | median | 95th percentile | least | scene |")
    print("|---|---|---|---|---|---|---|---|---|")
    for quality in ("fast", "default", "high"):
        runs = []
        for r in rows:
            if r["quality"] != quality or math.isnan(float(r["frame_error"])):
                continue
            error = max(float(r["frame_error"]), FLOOR)
            monte_carlo = (float(r["reference_seconds"]) * FRAME_PIXELS / REFERENCE_PIXELS
                           * (float(r["reference_stderr"]) / error) ** 2)
            dom = float(r["solve_s"]) + float(r["render_s"])
            runs.append((monte_carlo / dom, monte_carlo, dom, r["seed"]))
        if not runs:
            continue
        ratios = sorted(x[0] for x in runs)
        least = min(runs)
        n = len(ratios)
        print(f"| {quality} | {n} | {statistics.median(x[2] for x in runs):.3f} "
              f"| {statistics.median(x[1] for x in runs):.0f} | {ratios[int(0.05 * (n - 1))]:.0f}x "
              f"| {statistics.median(ratios):.0f}x | {ratios[int(0.95 * (n - 1))]:.0f}x "
              f"| {least[0]:.1f}x | {least[3]} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "docs/validation_random.csv")
