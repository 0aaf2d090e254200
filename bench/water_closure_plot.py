#!/usr/bin/python3
"""Plot docs/water_closure.csv (bench/water_closure) to docs/water_closure.png:
K_d against wavelength per Jerlov type, murk's two suns against HydroLight and
Jerlov's two editions.  Needs python3-matplotlib (Debian)."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

src = sys.argv[1] if len(sys.argv) > 1 else "docs/water_closure.csv"
out = sys.argv[2] if len(sys.argv) > 2 else "docs/water_closure.png"
rows = list(csv.DictReader(open(src)))
types = []
for r in rows:
    if r["type"] not in types:
        types.append(r["type"])

fig, axes = plt.subplots(2, 5, figsize=(16, 6.5), sharex=True)
for ax, t in zip(axes.flat, types):
    rs = [r for r in rows if r["type"] == t]
    nm = [float(r["nm"]) for r in rs]

    def col(name):
        return [float(r[name]) if r[name] else float("nan") for r in rs]

    ax.plot(nm, col("kd_murk_zenith"), "-", color="tab:blue", label="murk, zenith sun")
    ax.plot(nm, col("kd_murk_sm_sun"), "--", color="tab:blue", label="murk, S&M's sun")
    ax.plot(nm, col("kd_hydrolight"), "o", color="black", ms=4, label="HydroLight (S&M 2015)")
    ax.plot(nm, col("kd_jerlov1968"), "+", color="tab:red", label="Jerlov 1968")
    ax.plot(nm, col("kd_jerlov1976"), "x", color="tab:orange", label="Jerlov 1976")
    ax.set_yscale("log")
    ax.set_title("Jerlov " + t)
    ax.grid(True, which="both", alpha=0.3)
for ax in axes[1]:
    ax.set_xlabel("wavelength, nm")
for ax in axes[:, 0]:
    ax.set_ylabel("K_d, 1/m")
axes.flat[0].legend(fontsize=7)
fig.suptitle("K_d of murk's Jerlov presets (DOM, high, E_d fitted over 1-10 m) against the published K_d")
fig.tight_layout()
fig.savefig(out, dpi=110)
print("wrote", out)
