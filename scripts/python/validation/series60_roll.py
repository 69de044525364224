#!/usr/bin/env python3
"""Series 60 CB 0.70 in beam seas at Fn 0: roll per wave slope with potential damping only, with
Ikeda's viscous damping (quasi-linear iteration), and with bilge keels. Writes docs/img/series60_roll.png.

Run: /usr/bin/python3 scripts/python/validation/series60_roll.py [--seasweep build/apps/seasweep/seasweep]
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

VARIANTS = {
    "potential damping only": 'roll_damping = "none"',
    "Ikeda viscous damping": 'roll_damping = "ikeda"',
    "Ikeda, bilge keels 0.25 L x 0.4 m": 'roll_damping = "ikeda"',
}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--seasweep", default=os.path.join(ROOT, "build", "apps", "seasweep", "seasweep"))
    p.add_argument("--out", default=os.path.join(ROOT, "docs", "img", "series60_roll.png"))
    a = p.parse_args()
    base = open(os.path.join(ROOT, "configs", "hulls", "series60-cb070.toml")).read()
    ratios = ", ".join(f"{0.8 + 0.05 * i:.2f}" for i in range(57))
    fig, ax = plt.subplots(figsize=(8, 5))
    with tempfile.TemporaryDirectory() as folder:
        for i, (label, option) in enumerate(VARIANTS.items()):
            text = base.replace('roll_damping = "none"', option)
            text = text.replace("headings_deg = [180.0, 150.0, 120.0, 90.0]", "headings_deg = [90.0]")
            text = text.replace("froude_numbers = [0.0, 0.2]", "froude_numbers = [0.0]")
            text = text.replace(text[text.index("wavelength_ratios = "):text.index("\n", text.index("wavelength_ratios = "))],
                                f"wavelength_ratios = [{ratios}]")
            extra = f"\n[viscous_roll_damping]\nsubmerged_length_m = 121.92\n"
            if "bilge" in label:
                extra += "bilge_keels = true\nbilge_keel_length_m = 30.48\nbilge_keel_width_m = 0.4\n"
            text = text.replace("\n[mass]", extra + "\n[mass]")
            path = os.path.join(folder, f"s60-{i}.toml")
            with open(path, "w") as f:
                f.write(text)
            out = os.path.join(folder, f"s60-{i}.csv")
            subprocess.run([a.seasweep, "run", path, "--csv", out, "--no-tables", "-q"], check=True)
            with open(out) as f:
                pts = sorted((float(r["wavelength_ratio"]), float(r["amplitude"])) for r in csv.DictReader(f) if r["dof"] == "roll")
            peak = max(y for _, y in pts)
            print(f"{label}: peak roll per wave slope {peak:.2f}")
            ax.plot([x for x, _ in pts], [y for _, y in pts], label=f"{label} (peak {peak:.1f})")
    ax.set_xlabel("lambda / Lpp")
    ax.set_ylabel("roll / (k zeta_a)")
    ax.set_title("Series 60 CB 0.70, beam seas, Fn 0, lambda/H = 50 (kxx 0.35 B, KG 0.8 T)")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
