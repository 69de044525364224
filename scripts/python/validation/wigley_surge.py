#!/usr/bin/env python3
"""Wigley I surge in head seas at Fn 0.2: the coupled strip-pressure surge (the default, [model]
surge = "strip_pressure") against the old uncoupled Soding surge ("soding_uncoupled"), as a table and
docs/img/wigley_surge.png (docs/theory/surge.md, docs/validation.md).

Run: /usr/bin/python3 scripts/python/validation/wigley_surge.py [--seasweep build/apps/seasweep/seasweep]
"""
import argparse
import csv
import os
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
RATIOS = [0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.8, 2.0, 2.5, 3.0, 4.0, 6.0, 10.0]


def computed(seasweep, surge, folder):
    text = open(os.path.join(ROOT, "configs", "hulls", "wigley-1.toml")).read()
    text = text.replace("froude_numbers = [0.2, 0.3]", "froude_numbers = [0.2]")
    start = text.index("wavelength_ratios = [")
    end = text.index("]", start) + 1
    text = text[:start] + "wavelength_ratios = [" + ", ".join(str(r) for r in RATIOS) + "]" + text[end:]
    text += f'\n[model]\nsurge = "{surge}"\n'
    path = os.path.join(folder, f"wigley-1-{surge}.toml")
    with open(path, "w") as f:
        f.write(text)
    out = os.path.join(folder, f"wigley-1-{surge}.csv")
    subprocess.run([seasweep, "run", path, "--csv", out, "--no-tables", "-q"], check=True)
    with open(out) as f:
        rows = [r for r in csv.DictReader(f) if r["dof"] == "surge"]
    return {float(r["wavelength_ratio"]): (float(r["amplitude"]), float(r["phase_lag_deg"])) for r in rows}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--seasweep", default=os.path.join(ROOT, "build", "apps", "seasweep", "seasweep"))
    p.add_argument("--out", default=os.path.join(ROOT, "docs", "img", "wigley_surge.png"))
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        new = computed(a.seasweep, "strip_pressure", folder)
        old = computed(a.seasweep, "soding_uncoupled", folder)
    print("| lambda/L | surge/zeta_a soding_uncoupled | strip_pressure | change | lag old | lag new |")
    print("|---|---|---|---|---|---|")
    for r in RATIOS:
        print(f"| {r} | {old[r][0]:.4f} | {new[r][0]:.4f} | {100 * (new[r][0] / old[r][0] - 1):+.1f} % | "
              f"{old[r][1]:.1f} | {new[r][1]:.1f} |")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for data, label, style in ((old, 'soding_uncoupled (before)', "C1--"), (new, 'strip_pressure (after)', "C0-")):
        xs = sorted(data)
        axes[0].plot(xs, [data[x][0] for x in xs], style, marker="o", ms=3, label=label)
        axes[1].plot(xs, [data[x][1] for x in xs], style, marker="o", ms=3, label=label)
    axes[0].set_ylabel("surge / zeta_a")
    axes[1].set_ylabel("phase lag (deg)")
    for ax in axes:
        ax.set_xscale("log")
        ax.set_xlabel("lambda / Lpp")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("Wigley I (81 x 33), head seas, Fn 0.2: surge before and after the coupled strip-pressure surge")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()
