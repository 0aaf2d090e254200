#!/usr/bin/python3
"""Error against time from bench/tradeoff's CSV, with the Pareto front marked.

    /usr/bin/python3 bench/tradeoff_plot.py DIR/tradeoff.csv docs/tradeoff.png [--skip SCENE ...]

Needs Debian's python3-matplotlib (scripts/install-deps.sh installs it).
x: DOM solve time plus the render time of one 320 x 240 frame, summed over
the scenes; y: the mean over the scenes of the seabed irradiance RMSE and of
the frame RMSE less the reference's own noise (see docs/tradeoff.md for both).
--skip leaves scenes out (turbid_plume, whose reference noise would swamp the
others' means).
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(src, dst, skip):
    rows = [r for r in csv.DictReader(open(src)) if r["scene"] not in skip]
    by_setting = defaultdict(list)
    for r in rows:
        by_setting[(r["sweep"], r["setting"])].append(r)
    points = []
    for (sweep, setting), rs in by_setting.items():
        t = sum(float(r["solve_s"]) + float(r["render_320x240_s"]) for r in rs)
        seabed = sum(float(r["seabed_rmse"]) for r in rs) / len(rs)
        frame = sum(float(r["frame_rmse"]) for r in rs) / len(rs)
        points.append((t, seabed, frame, sweep, setting))
    fig, axes = plt.subplots(1, 2, figsize=(12, 5))
    for ax, k, label in ((axes[0], 1, "seabed E_d RMSE"), (axes[1], 2, "frame RMSE (less the reference's noise)")):
        sweeps = sorted({p[3] for p in points})
        for s in sweeps:
            ps = [p for p in points if p[3] == s]
            ax.scatter([p[0] for p in ps], [p[k] for p in ps], label=s, s=25)
            for p in ps:
                ax.annotate(p[4], (p[0], p[k]), fontsize=6, xytext=(3, 3), textcoords="offset points")
        front, best = [], float("inf")
        for p in sorted(points, key=lambda p: p[0]):
            if p[k] < best:
                best = p[k]
                front.append(p)
        ax.step([p[0] for p in front], [p[k] for p in front], where="post", color="k", lw=1.2, label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")  # the coarse settings are tens of times worse than the front
        ax.set_xlabel("solve + one 320x240 frame, s (sum over scenes)")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("murk: error against time (bench/tradeoff)")
    fig.tight_layout()
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    args = sys.argv[1:]
    skip = {args[i + 1] for i, a in enumerate(args) if a == "--skip" and i + 1 < len(args)}
    main(args[0], args[1], skip)
