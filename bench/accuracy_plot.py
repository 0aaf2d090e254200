#!/usr/bin/python3
"""The random-scene campaign's error distributions, from bench/accuracy's CSV.

    /usr/bin/python3 bench/accuracy_plot.py docs/validation_random.csv docs/validation_random.png

Needs Debian's python3-matplotlib (scripts/install-deps.sh installs it).
One panel per quantity (frame, seabed E_d, probe E_d and E_u): for each preset,
the share of the judged scenes (those whose reference for that quantity
has a relative standard error of at most 5 %; the CSV writes nan for the rest) whose error (less the reference's noise) is at
most x, with the preset's target dashed and its 95th percentile marked.
Errors below 0.1 % are drawn at 0.1 % (the log axis has no zero).
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PRESETS = (("fast", 0.15, "tab:red"), ("default", 0.05, "tab:blue"), ("high", 0.02, "tab:green"))
QUANTITIES = (("frame_error", "frame"), ("seabed_error", "seabed E_d"), ("probe_error", "probe E_d, E_u"))
FLOOR = 1e-3


def percentile(values, p):
    v = sorted(values)
    i = p * (len(v) - 1)
    lo = int(i)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (i - lo) * (v[hi] - v[lo])


def main(src, dst):
    rows = list(csv.DictReader(open(src)))
    if not rows:
        sys.exit(f"{src}: no rows")
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6), sharey=True)
    for ax, (column, label) in zip(axes, QUANTITIES):
        for preset, target, colour in PRESETS:
            errors = sorted(float(r[column]) for r in rows if r["quality"] == preset and not math.isnan(float(r[column])))
            if not errors:
                continue
            shown = [max(e, FLOOR) for e in errors]
            share = [(i + 1) / len(errors) for i in range(len(errors))]
            p95 = percentile(errors, 0.95)
            ax.step(shown, share, where="post", color=colour,
                    label=f"{preset}: 95th percentile {100 * p95:.1f} % (target {100 * target:.0f} %)")
            ax.axvline(target, color=colour, linestyle="--", linewidth=0.8)
            ax.plot([max(p95, FLOOR)], [0.95], marker="o", color=colour)
        ax.set_xscale("log")
        ax.set_xlim(FLOOR, 1.0)
        ax.set_ylim(0.0, 1.02)
        ax.axhline(0.95, color="grey", linewidth=0.5)
        ax.set_xlabel(f"{label} error (relative RMS, less the reference's noise)")
        judged = [r for r in rows if r["quality"] == "default" and not math.isnan(float(r[column]))]
        ax.set_title(f"{label}, {len(judged)} scenes")
        ax.legend(fontsize=8, loc="lower right")
        ax.grid(True, which="both", linewidth=0.3)
    axes[0].set_ylabel("share of scenes with at most this error")
    fig.suptitle("murk against Monte Carlo on the seeded random scenes (docs/validation.md)")
    fig.tight_layout()
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
