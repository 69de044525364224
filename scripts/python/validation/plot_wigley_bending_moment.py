#!/usr/bin/python3
"""Plot the Wigley I midship vertical bending moment over lambda/L (docs/validation-loads.md).

Usage: /usr/bin/python3 plot_wigley_bending_moment.py wigley1_midship_v5.csv docs/validation-loads-wigley-v5.png
The CSV is written by the validation test WigleyOneMidshipBendingMoment (SEASWEEP_LOADS_CSV sets its path).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(source, target):
    rows = list(csv.DictReader(open(source)))
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for fn in sorted({r["froude_number"] for r in rows}):
        sel = [r for r in rows if r["froude_number"] == fn]
        ax.plot([float(r["wavelength_ratio"]) for r in sel], [float(r["v5_abs"]) for r in sel], marker="o", ms=3, label=f"Fn = {fn}")
    ax.set_xlabel(r"$\lambda/L$")
    ax.set_ylabel(r"$|V_5| / (\rho g \zeta_a B L^2)$ at midship")
    ax.set_title("Wigley I, head seas, sectional mass = displaced water")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(target, dpi=120)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
