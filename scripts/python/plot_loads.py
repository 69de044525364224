#!/usr/bin/env python3
"""Sectional-load distributions along the hull from a SeaSweep store.

    plot_loads.py box-barge.h5 --hull box-barge --heading 180 135 --ratio 1 2 --component V3 V5 --out loads.png

One plot per load component (V2 horizontal shear, V3 vertical shear, V4 torsion, V5 vertical bending,
V6 horizontal bending; docs/conventions.md): the amplitude as stored (shears / (rho g zeta_a B Lpp),
moments / (rho g zeta_a B Lpp^2)) versus cut_x / Lpp (program frame: x aft, origin below the CG; the
dotted lines are the FP and the AP). One curve per selected wavelength ratio lambda/Lpp (default: the
one nearest 1), heading, Froude number and wave steepness (default: all). A store without loads, an
unknown name or a value not on an axis exits with code 2 and a message."""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from irregular_sea import (  # noqa: E402
    LOADS, SHEARS, InputError, Store, add_plot_selection_arguments, group_name, save_figure, select)


def plot(path, out, hull=None, headings=None, froudes=None, steepnesses=None, ratios=None, components=LOADS):
    """Writes the figure to `out`; returns the warnings (conditions without data)."""
    for c in components:
        if c not in LOADS:
            raise InputError(f"unknown load component '{c}' (components: {', '.join(LOADS)})")
    store = Store(path)
    h = store.hull(hull or store.hulls[0])
    if h.load is None:
        raise InputError(f"{path}: hull '{h.name}' has no sectional loads (no 'sectional_load' variable in group "
                         f"hulls/{group_name(h.name)}); run the sweep with [outputs] loads = true")
    if ratios is None:
        ratios = [h.ratio[int(np.argmin(np.abs(h.ratio - 1.0)))]]
    ratios = select(h.ratio, ratios, "wavelength ratio")
    curves, notes = [], []
    for hd in select(store.root["heading"].values, headings, "heading"):
        for fn in select(store.root["froude_number"].values, froudes, "Froude number"):
            for lh in select(store.root["wave_steepness"].values, steepnesses, "wave steepness"):
                why = h.usable(hd, fn, lh)
                if why:
                    notes.append(f"hull {h.name}, heading {hd:g}, Fn {fn:g}, lambda/H {lh:g}: {why}; not plotted")
                else:
                    curves += [(r, hd, fn, lh) for r in ratios]
    if not curves:
        raise InputError(f"{path}: none of the selected conditions of hull '{h.name}' holds data")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    x = h.cut_x / h.lpp
    fig, axes = plt.subplots(len(components), 1, figsize=(9, 2.6 * len(components)), squeeze=False, sharex=True)
    several_steepness = len({c[3] for c in curves}) > 1
    for (ax,), comp in zip(axes, components):
        for r, hd, fn, lh in curves:
            v = h.load.sel(wavelength_ratio=r, heading=hd, froude_number=fn, wave_steepness=lh, load_component=comp)
            label = f"lambda/Lpp {r:g}, heading {hd:g}, Fn {fn:g}" + (f", lambda/H {lh:g}" if several_steepness else "")
            ax.plot(x, np.abs(v.values), ".-", label=label)
        if h.origin_from_fp is not None:
            for end in (-float(h.origin_from_fp), h.lpp - float(h.origin_from_fp)):
                ax.axvline(end / h.lpp, color="grey", ls=":", lw=1)
        ax.set_ylabel(f"|{comp}| / (rho g zeta_a B Lpp{'' if comp in SHEARS else '^2'})")
        ax.grid(True, alpha=0.3)
    axes[-1][0].set_xlabel("cut_x / Lpp (x aft, origin below the CG)")
    axes[0][0].legend(fontsize=8)
    fig.suptitle(f"{h.name}: sectional load amplitudes ({os.path.basename(path)})")
    save_figure(fig, out)
    return notes


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_plot_selection_arguments(parser)
    parser.add_argument("--ratio", type=float, nargs="+", help="wavelength ratios lambda/Lpp (default: nearest 1)")
    parser.add_argument("--component", nargs="+", default=list(LOADS), help="default: V2 V3 V4 V5 V6")
    parser.add_argument("--out", required=True, metavar="FILE.png")
    args = parser.parse_args(argv)
    try:
        for n in plot(args.store, args.out, args.hull, args.heading, args.froude, args.steepness, args.ratio,
                      args.component):
            print(f"plot_loads.py: warning: {n}", file=sys.stderr)
    except InputError as e:
        print(f"plot_loads.py: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
