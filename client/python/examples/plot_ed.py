#!/usr/bin/env python3
"""Plot downwelling irradiance E_d against depth from `murk probe --json`, one curve per band,
and print each band's diffuse attenuation K_d (the least-squares slope of -ln E_d with depth).

    plot_ed.py VOLUME --surface Z [--murk build/release/cli/murk] [--x X --y Y] [--z-min 0.2]
               [--steps 20] [-o ed.png]
    plot_ed.py --json probe.json --surface Z [-o ed.png]   (probe output saved before)

Depth is surface - z (murk's z is up, the seabed at the domain's bottom). Without --json the
script runs `murk probe VOLUME --at x,y,z ... --json` on a column of points itself.
"""

import argparse
import json
import subprocess

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def probe(murk, volume, x, y, zs):
    args = [murk, "probe", volume, "--json"]
    for z in zs:
        args += ["--at", f"{x},{y},{z}"]
    return json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("volume", nargs="?", help="a solved volume (murk solve SCENE -o VOLUME)")
    p.add_argument("--json", help="murk probe --json output instead of running murk probe")
    p.add_argument("--murk", default="build/release/cli/murk")
    p.add_argument("--surface", type=float, required=True, help="z of the water surface, m")
    p.add_argument("--x", type=float, default=0.0)
    p.add_argument("--y", type=float, default=0.0)
    p.add_argument("--z-min", type=float, default=0.2, help="lowest point probed, m")
    p.add_argument("--steps", type=int, default=20)
    p.add_argument("-o", "--out", default="ed.png")
    a = p.parse_args()
    if a.json:
        with open(a.json) as f:
            result = json.load(f)
    elif a.volume:
        # Points strictly inside the water, from z_min to just under the surface.
        zs = np.linspace(a.z_min, a.surface - 0.05, a.steps)
        result = probe(a.murk, a.volume, a.x, a.y, zs)
    else:
        p.error("give a VOLUME or --json")

    nm = np.array(result["wavelength_nm"])
    depth = np.array([a.surface - pr["at"][2] for pr in result["probes"]])
    e_d = np.array([pr["e_down"] for pr in result["probes"]])  # W m^-2 per band, (points, bands)
    order = np.argsort(depth)
    depth, e_d = depth[order], e_d[order]

    fig, ax = plt.subplots(figsize=(6, 5))
    colours = plt.cm.viridis(np.linspace(0, 1, len(nm)))
    print(f"{'band':>6} {'K_d (1/m)':>10}")
    for b in range(len(nm)):
        ok = e_d[:, b] > 0
        ax.semilogx(e_d[ok, b], depth[ok], color=colours[b], label=f"{nm[b]:g} nm")
        if ok.sum() >= 2:
            k_d = -np.polyfit(depth[ok], np.log(e_d[ok, b]), 1)[0]
            print(f"{nm[b]:>4g}nm {k_d:>10.4f}")
    ax.invert_yaxis()
    ax.set_xlabel(r"$E_d$ (W m$^{-2}$ per band)")
    ax.set_ylabel("depth (m)")
    ax.set_title(f"E_d at ({a.x:g}, {a.y:g}): {result.get('volume', '')}")
    ax.legend(fontsize=7, ncol=2)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
