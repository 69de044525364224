#!/usr/bin/env python3
"""Wigley I and III in head seas against Journee's (1992) measurements: heave and pitch transfer
functions at Fn 0.2 and 0.3 (and Fn 0 pitch), as a table and docs/img/wigley_motions.png.

Run: /usr/bin/python3 scripts/python/validation/wigley_motions.py [--seasweep build/apps/seasweep/seasweep]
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
MEASURED = os.path.join(ROOT, "tests", "data", "wigley", "wigley_journee1992_measured_values.csv")


def measured():
    with open(MEASURED) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    return [r for r in rows if r["x_name"] == "lambda_over_L" and r["quantity"] in ("heave_rao", "pitch_rao_2pi")]


def computed(seasweep, model, folder, surge=None):
    toml = os.path.join(ROOT, "configs", "hulls", f"wigley-{model}.toml")
    text = open(toml).read().replace("froude_numbers = [0.2, 0.3]", "froude_numbers = [0.0, 0.2, 0.3]")
    if surge:
        text += f'\n[model]\nsurge = "{surge}"\n'  # docs/theory/surge.md
    path = os.path.join(folder, f"wigley-{model}.toml")
    with open(path, "w") as f:
        f.write(text)
    out = os.path.join(folder, f"wigley-{model}.csv")
    subprocess.run([seasweep, "run", path, "--csv", out, "--no-tables", "-q"], check=True)
    with open(out) as f:
        return list(csv.DictReader(f))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--seasweep", default=os.path.join(ROOT, "build", "apps", "seasweep", "seasweep"))
    p.add_argument("--out", default=os.path.join(ROOT, "docs", "img", "wigley_motions.png"))
    p.add_argument("--surge", choices=["strip_pressure", "soding_uncoupled"], help="[model] surge (default: the hull's)")
    a = p.parse_args()
    data = measured()
    models = {"1": "I", "3": "III"}
    with tempfile.TemporaryDirectory() as folder:
        runs = {m: computed(a.seasweep, m, folder, a.surge) for m in models}
    fig, axes = plt.subplots(2, 3, figsize=(13, 7), sharex=True)
    print("| hull | Fn | lambda/L | quantity | SeaSweep | Journee | difference |")
    print("|---|---|---|---|---|---|---|")
    for row, (m, roman) in enumerate(models.items()):
        for col, fn in enumerate((0.0, 0.2, 0.3)):
            ax = axes[row][col]
            rows = [r for r in runs[m] if abs(float(r["froude_number"]) - fn) < 1e-9]
            for dof, colour in (("heave", "C0"), ("pitch", "C1")):
                pts = sorted((float(r["wavelength_ratio"]), float(r["amplitude"])) for r in rows if r["dof"] == dof)
                ax.plot([x for x, _ in pts], [y for _, y in pts], colour, label=f"{dof} (SeaSweep)")
            for r in data:
                if r["model"] != roman or abs(float(r["Fn"]) - fn) > 1e-9:
                    continue
                ratio, value = float(r["x"]), float(r["value"])
                heave = r["quantity"] == "heave_rao"
                value = value if heave else value * ratio  # Journee's pitch is per 2 pi zeta_a / L
                ax.plot(ratio, value, "o" if heave else "s", color="C0" if heave else "C1", mfc="none")
                near = min((abs(float(q["wavelength_ratio"]) - ratio), float(q["amplitude"])) for q in rows
                           if q["dof"] == ("heave" if heave else "pitch"))
                print(f"| Wigley {roman} | {fn} | {ratio} | {'heave' if heave else 'pitch'} | {near[1]:.3f} | {value:.3f} | "
                      f"{100 * (near[1] / value - 1):+.1f} % |")
            ax.set_title(f"Wigley {roman}, head seas, Fn {fn}")
            ax.set_xlim(0.5, 3.0)
            ax.grid(alpha=0.3)
            if col == 0:
                ax.set_ylabel("heave / zeta_a, pitch / (k zeta_a)")
            if row == 1:
                ax.set_xlabel("lambda / Lpp")
    axes[0][0].legend(loc="lower right", fontsize=8)
    fig.suptitle("Lines: SeaSweep (81 stations x 33 offsets). Markers: Journee (1992) measurements (circles heave, squares pitch)")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
