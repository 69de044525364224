#!/usr/bin/env python3
"""Transfer-function curves from a SeaSweep store: amplitude and phase lag of chosen motions.

    plot_rao.py sweep.h5 --hull wigley-1 --heading 180 135 --froude 0.2 --dof heave pitch --out rao.png

One row of plots per degree of freedom: the amplitude as stored (surge, sway, heave per wave
amplitude zeta_a; roll, pitch, yaw per wave slope k zeta_a) and the phase lag relative to the wave
crest at the origin (X = |X| exp(-i lag), docs/conventions.md), versus lambda/Lpp (default) or the
wave frequency omega (--x omega). One curve per selected heading, Froude number and wave steepness
(default: all of them; the hull defaults to the first). Bad input exits with code 2 and a message."""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from irregular_sea import (  # noqa: E402
    MOTIONS, ROTATIONS, InputError, Store, add_plot_selection_arguments, save_figure, select)


def plot(path, out, hull=None, headings=None, froudes=None, steepnesses=None, dofs=("heave", "roll", "pitch"),
         x="ratio"):
    """Writes the figure to `out`; returns the warnings (conditions without data)."""
    for d in dofs:
        if d not in MOTIONS:
            raise InputError(f"unknown dof '{d}' (dofs: {', '.join(MOTIONS)})")
    store = Store(path)
    h = store.hull(hull or store.hulls[0])
    curves, notes = [], []
    for hd in select(store.root["heading"].values, headings, "heading"):
        for fn in select(store.root["froude_number"].values, froudes, "Froude number"):
            for lh in select(store.root["wave_steepness"].values, steepnesses, "wave steepness"):
                why = h.usable(hd, fn, lh)
                if why:
                    notes.append(f"hull {h.name}, heading {hd:g}, Fn {fn:g}, lambda/H {lh:g}: {why}; not plotted")
                else:
                    curves.append((hd, fn, lh))
    if not curves:
        raise InputError(f"{path}: none of the selected conditions of hull '{h.name}' holds data")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    xs, xlabel = (h.ratio, "wavelength ratio lambda/Lpp") if x == "ratio" else (h.omega, "wave frequency omega [rad/s]")
    fig, axes = plt.subplots(len(dofs), 2, figsize=(11, 2.8 * len(dofs)), squeeze=False, sharex=True)
    several_steepness = len({c[2] for c in curves}) > 1
    for row, dof in zip(axes, dofs):
        for hd, fn, lh in curves:
            v = h.motion.sel(heading=hd, froude_number=fn, wave_steepness=lh, dof=dof).values
            label = f"heading {hd:g}, Fn {fn:g}" + (f", lambda/H {lh:g}" if several_steepness else "")
            row[0].plot(xs, np.abs(v), ".-", label=label)
            row[1].plot(xs, -np.degrees(np.angle(v)), ".-", label=label)
        row[0].set_ylabel(f"|{dof}| / " + ("(k zeta_a)" if dof in ROTATIONS else "zeta_a"))
        row[1].set_ylabel(f"{dof} phase lag [deg]")
        row[1].set_ylim(-180, 180)
        row[1].set_yticks(range(-180, 181, 90))
        for ax in row:
            ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel(xlabel)
    axes[0][0].legend(fontsize=8)
    fig.suptitle(f"{h.name}: transfer functions ({os.path.basename(path)})")
    save_figure(fig, out)
    return notes


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_plot_selection_arguments(parser)
    parser.add_argument("--dof", nargs="+", default=["heave", "roll", "pitch"], help="default: heave roll pitch")
    parser.add_argument("--x", choices=["ratio", "omega"], default="ratio", help="abscissa: lambda/Lpp or omega")
    parser.add_argument("--out", required=True, metavar="FILE.png")
    args = parser.parse_args(argv)
    try:
        for n in plot(args.store, args.out, args.hull, args.heading, args.froude, args.steepness, args.dof, args.x):
            print(f"plot_rao.py: warning: {n}", file=sys.stderr)
    except InputError as e:
        print(f"plot_rao.py: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
