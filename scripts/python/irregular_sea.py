#!/usr/bin/env python3
"""Significant amplitudes of motions and sectional loads in irregular seas, from a SeaSweep store.

    irregular_sea.py sweep.h5 --hs 2 4 --tp 8 10 --spectrum jonswap --spreading 2 \\
        --response pitch heave V5 --out-table sea.csv --out-plot pitch.png

For each hull, mean heading, Froude number and wave steepness of the store (or the chosen ones) and
each (Hs, Tp), the response spectrum S_R(omega) = |H(omega)|^2 S(omega) is integrated over the
absolute wave frequency omega: the mapping omega -> omega_e is not monotonic in following seas (and
omega_e passes through zero), so omega_e is never the integration variable. The table gives
  m0 = int S_R d omega, the significant amplitude 2 sqrt(m0) (a single amplitude: the significant
  double amplitude is 4 sqrt(m0)), m2_e = int omega_e^2 S_R d omega and the mean zero-crossing
  period seen on board Tz_e = 2 pi sqrt(m0 / m2_e).
Responses: surge sway heave roll pitch yaw, and V2..V6 at the cut nearest midship or, as V5@X, at
the cut nearest cut_x = X metres. Units: m, deg, N, N m. Spectra, spreading and the frequency-range
policy (|H| = 0 outside the store's wave frequencies): docs/post-processing.md."""
import argparse
import csv
import functools
import math
import os
import sys

import numpy as np
import xarray as xr
from scipy import integrate

MOTIONS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
ROTATIONS = ("roll", "pitch", "yaw")
LOADS = ("V2", "V3", "V4", "V5", "V6")
SHEARS = ("V2", "V3")
SPECTRA = ("bretschneider", "jonswap")
# The hull group's sectional loads: `sectional_load`, or `load` in stores of schema_version 1.
LOAD_VARIABLES = ("sectional_load", "load")
STEPS_PER_PEAK = 400        # integration step omega_p / 400: about 28 steps per JONSWAP sigma
OUTSIDE_WARNING = 0.01      # warn when more than 1 % of the wave (or spreading) energy is not covered
# The store's `status` (docs/store-schema.md): only a positive status holds data. -4 keeps the
# vertical-plane motions but has NaN sway, roll and yaw, so it is left out like any failure.
STATUS = {0: "not computed", 1: "ok", 2: "ok with warnings", -1: "numerical failure",
          -2: "invalid input", -3: "internal error", -4: "roll iteration not converged"}


class InputError(Exception):
    """Bad input (a missing store, an unknown name, a value not on an axis): exit code 2, no traceback."""


def group_name(hull):
    """The hull group's name (docs/store-schema.md, "Hull groups")."""
    name = "".join(c if c.isascii() and (c.isalnum() or c in "_.+-") else "_" for c in hull)
    return name if name[:1].isalnum() or name[:1] == "_" else "_" + name


def select(axis, wanted, what):
    """The values of `axis` matching `wanted` (all when None); a value not on the axis is an InputError."""
    axis = list(axis)
    if wanted is None:
        return axis
    out = []
    for w in wanted:
        hits = [a for a in axis if np.isclose(a, w, rtol=1e-9, atol=1e-9)]
        if not hits:
            raise InputError(f"{what} {w:g} is not on the store's axis ({', '.join(f'{a:g}' for a in axis)})")
        out.append(hits[0])
    return out


class Hull:
    """One hull's data from a store, with the coordinates the hull group does not repeat."""

    def __init__(self, store, name, group):
        root = store.root
        self.name, self.store = name, store
        self.lpp = self._attr(group, "Lpp")
        # The hull's own density and gravity: the root attributes are those of the sweep's first hull.
        self.rho = float(group.attrs.get("water_density", root.attrs["water_density"]))
        self.gravity = float(group.attrs.get("gravity", root.attrs["gravity"]))
        self.beam = group.attrs.get("beam")
        self.origin_from_fp = group.attrs.get("origin_from_fp")
        self.ratio = root["wavelength_ratio"].values
        self.omega = root["wave_frequency"].sel(hull=name).values
        self.k = root["wavenumber"].sel(hull=name)
        self.speed = dict(zip(root["froude_number"].values, root["forward_speed"].sel(hull=name).values))
        m = root["motion"].sel(hull=name)
        self.motion = m.sel(complex="re") + 1j * m.sel(complex="im")
        self.done = root["done"].sel(hull=name)
        self.status = root["status"].sel(hull=name)
        self.message = root["message"].sel(hull=name)
        self.load = self.cut_x = None
        name = next((v for v in LOAD_VARIABLES if v in group.variables), None)
        if name is not None:
            # A schema_version 1 group has no coordinates of its own: take the root's.
            coords = {d: root[d].values for d in ("heading", "froude_number", "wave_steepness",
                                                  "wavelength_ratio", "complex")}
            load = group[name].load().assign_coords(coords)
            self.load = load.sel(complex="re") + 1j * load.sel(complex="im")
            self.cut_x = group["cut_x"].values

    def _attr(self, group, key):
        if key not in group.attrs:
            raise InputError(f"{self.store.path}: hull '{self.name}' has no '{key}' attribute")
        return float(group.attrs[key])

    def usable(self, heading, froude, steepness):
        """None when the condition holds valid data, else why not."""
        c = dict(heading=heading, froude_number=froude, wave_steepness=steepness)
        if int(self.done.sel(c)) != 1:
            return "not done"
        code = int(self.status.sel(c))
        return None if code > 0 else f"{STATUS.get(code, code)}: {self.message.sel(c).values}"

    def midship_x(self):
        """cut_x of midship: positions in the program frame are x_from_fp - origin_from_fp."""
        if self.origin_from_fp is None:
            raise InputError(f"{self.store.path}: hull '{self.name}' has no 'origin_from_fp' attribute; "
                             "give the cut as V5@X")
        return self.lpp / 2 - float(self.origin_from_fp)


class Store:
    """The root of a store (loaded) and its hull groups (opened on demand)."""

    def __init__(self, path):
        self.path = path
        if not os.path.isfile(path):
            raise InputError(f"{path}: no such file")
        try:
            with xr.open_dataset(path, engine="h5netcdf") as ds:
                self.root = ds.load()
        except Exception as e:  # h5netcdf/h5py raise OSError, ValueError, KeyError... for non-stores
            raise InputError(f"{path}: cannot open as a SeaSweep store ({e})") from None
        missing = [v for v in ("motion", "wave_frequency", "wavenumber", "forward_speed", "done", "status", "message")
                   if v not in self.root.variables]
        if missing:
            raise InputError(f"{path}: not a SeaSweep store (no {', '.join(missing)})")
        self.hulls = [str(h) for h in self.root["hull"].values]
        self._hulls = {}

    def hull(self, name):
        if name not in self.hulls:
            raise InputError(f"{self.path}: no hull '{name}' (hulls: {', '.join(self.hulls)})")
        if name not in self._hulls:
            try:
                with xr.open_dataset(self.path, engine="h5netcdf", group=f"hulls/{group_name(name)}") as g:
                    self._hulls[name] = Hull(self, name, g)
            except OSError as e:
                raise InputError(f"{self.path}: no group hulls/{group_name(name)} for hull '{name}' ({e})") from None
        return self._hulls[name]


def transfer_function(hull, response):
    """The complex response per metre of wave amplitude over (heading, froude_number, wave_steepness,
    wavelength_ratio), its unit (m, deg, N, N m; per metre of wave amplitude) and the cut's x (loads)."""
    name, at, where = response.partition("@")
    if name in MOTIONS:
        if at:
            raise InputError(f"response {response}: only loads take a cut (@X)")
        h = hull.motion.sel(dof=name)
        if name in ROTATIONS:  # stored per wave slope k zeta_a
            return h * hull.k * (180 / math.pi), "deg", None
        return h, "m", None
    if name not in LOADS:
        raise InputError(f"unknown response '{response}' (motions: {' '.join(MOTIONS)}; loads: "
                         f"{' '.join(LOADS)}, optionally @X for the cut nearest cut_x = X m)")
    if hull.load is None:
        raise InputError(f"{hull.store.path}: hull '{hull.name}' has no sectional loads (no 'sectional_load' in group "
                         f"hulls/{group_name(hull.name)}); run the sweep with [outputs] loads = true")
    if hull.beam is None:
        raise InputError(f"{hull.store.path}: hull '{hull.name}' has no 'beam' attribute")
    try:
        x = float(where) if at else hull.midship_x()
    except ValueError:
        raise InputError(f"response {response}: the cut position after @ must be a number (m)") from None
    i = int(np.argmin(np.abs(hull.cut_x - x)))
    scale = hull.rho * hull.gravity * float(hull.beam) * hull.lpp * (1 if name in SHEARS else hull.lpp)
    return hull.load.isel(cut=i).sel(load_component=name) * scale, "N" if name in SHEARS else "N m", float(hull.cut_x[i])


def _pm_shape(x):
    """5 x^-5 exp(-5/4 x^-4): the Bretschneider spectrum over omega / omega_p, of unit integral."""
    x = np.asarray(x, dtype=float)
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        return np.where(x > 0, 5 * x ** -5.0 * np.exp(-1.25 * x ** -4.0), 0.0)


def _peak_enhancement(x, gamma):
    sigma = np.where(x <= 1, 0.07, 0.09)
    return gamma ** np.exp(-((x - 1) ** 2) / (2 * sigma ** 2))


@functools.lru_cache(maxsize=None)
def jonswap_normalisation(gamma):
    """int_0^inf 5 x^-5 exp(-5/4 x^-4) gamma^r(x) dx, so that the JONSWAP spectrum has m0 = Hs^2/16 exactly."""
    f = lambda x: float(_pm_shape(x) * _peak_enhancement(x, gamma))  # noqa: E731
    lo = integrate.quad(f, 0, 1, epsabs=0, epsrel=1e-12, limit=200)[0]
    hi = integrate.quad(f, 1, np.inf, epsabs=0, epsrel=1e-12, limit=200)[0]
    return lo + hi


def spectrum(omega, hs, tp, kind="bretschneider", gamma=3.3):
    """The wave spectrum S(omega) in m^2 s/rad over the absolute wave frequency omega (rad/s):
    Bretschneider (ITTC two-parameter) 5/16 Hs^2 wp^4 omega^-5 exp(-5/4 (wp/omega)^4), wp = 2 pi/Tp, or
    JONSWAP, that times gamma^exp(-(omega - wp)^2 / (2 sigma^2 wp^2)) (sigma 0.07 below wp, 0.09
    above), normalised numerically so that m0 = Hs^2/16."""
    if hs <= 0 or tp <= 0:
        raise InputError(f"Hs and Tp must be positive (Hs {hs:g}, Tp {tp:g})")
    wp = 2 * math.pi / tp
    x = np.asarray(omega, dtype=float) / wp
    shape = _pm_shape(x)
    if kind == "jonswap":
        if gamma < 1:
            raise InputError(f"the JONSWAP gamma must be at least 1 (got {gamma:g})")
        shape = shape * _peak_enhancement(x, gamma) / jonswap_normalisation(gamma)
    elif kind != "bretschneider":
        raise InputError(f"unknown spectrum '{kind}' ({', '.join(SPECTRA)})")
    return hs ** 2 / 16 * shape / wp


def spectrum_fraction(lo, hi, hs, tp, kind="bretschneider", gamma=3.3):
    """The fraction of the wave spectrum's m0 between the frequencies lo and hi (rad/s)."""
    wp = 2 * math.pi / tp
    points = [wp] if lo < wp < hi else None
    part = integrate.quad(lambda w: float(spectrum(w, hs, tp, kind, gamma)), lo, hi, points=points,
                          epsabs=0, epsrel=1e-10, limit=400)[0]
    return part / (hs ** 2 / 16)


def integration_grid(omega, tp):
    """The store's frequencies (ascending) plus a uniform grid of step omega_p / STEPS_PER_PEAK between
    the lowest and the highest: |H|^2 is piecewise linear between the store's points."""
    lo, hi = omega[0], omega[-1]
    n = max(2001, int(math.ceil((hi - lo) * tp / (2 * math.pi) * STEPS_PER_PEAK)) + 1)
    return np.union1d(omega, np.linspace(lo, hi, n))


def response_moments(omega, rao2, hs, tp, kind="bretschneider", gamma=3.3, headings=(180.0,), weights=(1.0,),
                     speed=0.0, gravity=9.80665):
    """Moments of the response to a (short-crested) sea, integrated over the absolute frequency omega.

    omega: the store's wave frequencies (any order, rad/s); rao2: |H|^2 at them, one row per wave
    direction (n_directions, n_omega), in (unit/m)^2; headings (deg) and weights (summing to 1) of the
    directions, one direction of weight 1 for long-crested seas; speed in m/s.
    |H|^2 is interpolated linearly in omega and taken as zero outside the store's range.
    Returns m0, m2_e (with omega_e = omega - omega^2 V cos(mu) / g), Tz_e, the significant amplitude
    2 sqrt(m0) and energy_outside, the fraction of the wave m0 outside the store's frequency range."""
    omega = np.asarray(omega, dtype=float)
    rao2 = np.atleast_2d(np.asarray(rao2, dtype=float))
    order = np.argsort(omega)  # the store's omega decreases as the wavelength ratio increases
    w = omega[order]
    grid = integration_grid(w, tp)
    s = spectrum(grid, hs, tp, kind, gamma)
    m0 = m2 = 0.0
    for row, heading, weight in zip(rao2, headings, weights):
        sr = np.interp(grid, w, row[order]) * s
        we = grid - grid ** 2 * speed * math.cos(math.radians(heading)) / gravity
        m0 += weight * np.trapz(sr, grid)
        m2 += weight * np.trapz(we ** 2 * sr, grid)
    outside = 1 - spectrum_fraction(w[0], w[-1], hs, tp, kind, gamma)
    tz = 2 * math.pi * math.sqrt(m0 / m2) if m2 > 0 else math.nan
    return {"m0": m0, "m2_e": m2, "tz_e": tz, "significant_amplitude": 2 * math.sqrt(m0),
            "energy_outside": max(outside, 0.0)}


def spreading_function(theta_deg, s):
    """cos^2s(theta) for |theta| <= 90 deg, else 0 (not normalised)."""
    t = np.radians(np.asarray(theta_deg, dtype=float))
    return np.where(np.abs(t) <= math.pi / 2 + 1e-12, np.abs(np.cos(t)) ** (2 * s), 0.0)


def spreading_weights(mean_heading, headings, s):
    """Weights of the wave directions `headings` (deg) for the spreading D(theta) ~ cos^2s(theta),
    theta = heading - mean_heading, |theta| <= 90 deg: trapezoidal in theta over the directions within
    that range, normalised to sum 1. Returns (indices into headings, weights, uncovered): uncovered is
    the fraction of int D d theta outside the range of theta the directions span."""
    theta = (np.asarray(headings, dtype=float) - mean_heading + 180) % 360 - 180
    inside = np.flatnonzero(np.abs(theta) <= 90 + 1e-9)
    inside = inside[np.argsort(theta[inside])]
    t = theta[inside]
    if len(t) < 2:
        raise InputError(f"short-crested seas about heading {mean_heading:g}: fewer than two wave directions "
                         f"within 90 deg (directions: {', '.join(f'{h:g}' for h in headings)})")
    dt = np.diff(t)
    cell = np.concatenate([[dt[0]], dt[:-1] + dt[1:], [dt[-1]]]) / 2
    w = spreading_function(t, s) * cell
    if w.sum() <= 0:
        raise InputError(f"short-crested seas about heading {mean_heading:g}: the spreading function vanishes "
                         "at every direction of the store")
    f = lambda x: float(spreading_function(x, s))  # noqa: E731
    covered = (integrate.quad(f, t[0], t[-1], epsabs=0, epsrel=1e-10)[0]
               / integrate.quad(f, -90, 90, epsabs=0, epsrel=1e-10)[0])
    return inside, w / w.sum(), max(1 - covered, 0.0)


def wave_directions(headings):
    """The store's headings plus their port/starboard mirror images 360 - mu: the hulls are symmetric, so
    |H(360 - mu)| = |H(mu)| for every motion and load (only signs of sway, roll, yaw, V2, V4, V6 flip), and
    directional components are uncorrelated, so only |H|^2 enters. Returns (direction, source heading)."""
    out = [(float(h) % 360, float(h)) for h in headings]
    have = [d for d, _ in out]
    for h in headings:
        mirror = (360 - float(h)) % 360
        if not any(np.isclose(mirror, d) for d in have):
            out.append((mirror, float(h)))
            have.append(mirror)
    return out


def significant_amplitudes(path, hs, tp, kind="bretschneider", gamma=3.3, spreading=0.0, hulls=None,
                           headings=None, froudes=None, steepnesses=None, responses=None):
    """Rows (dicts) of the table for every selected hull, Froude number, wave steepness, mean heading,
    response and (Hs, Tp), and a list of warnings. hs, tp: lists. spreading: s of cos^2s (0: long-crested).
    responses: default the six motions, plus V2..V6 at midship for hulls with loads."""
    if spreading < 0:
        raise InputError(f"the spreading exponent s must be >= 0 (got {spreading:g})")
    if kind not in SPECTRA:
        raise InputError(f"unknown spectrum '{kind}' ({', '.join(SPECTRA)})")
    if min(hs) <= 0 or min(tp) <= 0:
        raise InputError("Hs and Tp must be positive")
    store = Store(path)
    rows, notes = [], []

    def note(text):
        if text not in notes:
            notes.append(text)

    for hull_name in (hulls or store.hulls):
        hull = store.hull(hull_name)
        if not np.isfinite(hull.omega).all():
            note(f"hull {hull_name}: no condition holds data (wave_frequency is fill); left out")
            continue
        wanted = responses or list(MOTIONS) + (list(LOADS) if hull.load is not None else [])
        for t in tp:
            outside = 1 - spectrum_fraction(hull.omega.min(), hull.omega.max(), hs[0], t, kind, gamma)
            if outside > OUTSIDE_WARNING:
                note(f"hull {hull_name}: the store's wave frequencies {hull.omega.min():.3g}..{hull.omega.max():.3g} "
                     f"rad/s miss {100 * outside:.2g} % of the wave energy for Tp {t:g} s (|H| is taken as 0 there)")
        store_headings = store.root["heading"].values
        index = {float(h): i for i, h in enumerate(store_headings)}
        for fn in select(store.root["froude_number"].values, froudes, "Froude number"):
            for lh in select(store.root["wave_steepness"].values, steepnesses, "wave steepness"):
                valid = []
                for h in store_headings:
                    why = hull.usable(h, fn, lh)
                    if why:
                        note(f"hull {hull_name}, heading {h:g}, Fn {fn:g}, lambda/H {lh:g}: {why}; left out")
                    else:
                        valid.append(float(h))
                if not valid:
                    continue
                for response in wanted:
                    rao, unit, cut = transfer_function(hull, response)
                    rao = rao.sel(froude_number=fn, wave_steepness=lh).transpose("heading", "wavelength_ratio")
                    rao2 = np.abs(rao.values) ** 2
                    for mean in select(store_headings, headings, "heading"):
                        mean = float(mean)
                        if spreading == 0:
                            if mean not in valid:
                                continue
                            dirs, weights = [(mean, mean)], [1.0]
                        else:
                            dirs = wave_directions(valid)
                            picked, weights, uncovered = spreading_weights(mean, [d for d, _ in dirs], spreading)
                            dirs = [dirs[i] for i in picked]
                            if np.count_nonzero(weights > 1e-9) < 2:  # cos(90 deg)^2s is ~1e-33, not 0
                                note(f"hull {hull_name}, heading {mean:g}, Fn {fn:g}: only one of the store's headings "
                                     "has a spreading weight (the others are 90 deg off): the sea is effectively "
                                     "long-crested; finer headings are needed")
                            if uncovered > OUTSIDE_WARNING:
                                note(f"hull {hull_name}, heading {mean:g}, Fn {fn:g}: the store's headings (and their "
                                     f"mirror images) cover {100 * (1 - uncovered):.3g} % of the cos^2s spreading "
                                     f"about it; the weights are renormalised")
                        r2 = np.array([rao2[index[src]] for _, src in dirs])
                        for h in hs:
                            for t in tp:
                                res = response_moments(hull.omega, r2, h, t, kind, gamma, [d for d, _ in dirs], weights,
                                                       hull.speed[fn], hull.gravity)
                                rows.append({"hull": hull_name, "froude_number": float(fn),
                                             "speed_m_s": float(hull.speed[fn]), "wave_steepness": float(lh),
                                             "heading_deg": mean, "spectrum": kind,
                                             "gamma": gamma if kind == "jonswap" else math.nan,
                                             "spreading_s": spreading, "hs_m": h, "tp_s": t, "response": response,
                                             "cut_x_m": math.nan if cut is None else cut, "unit": unit, **res})
    return rows, notes


COLUMNS = ["hull", "froude_number", "speed_m_s", "wave_steepness", "heading_deg", "spectrum", "gamma",
           "spreading_s", "hs_m", "tp_s", "response", "cut_x_m", "unit", "significant_amplitude", "m0", "m2_e",
           "tz_e", "energy_outside"]


def write_table(rows, path):
    try:
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=COLUMNS)
            w.writeheader()
            for r in rows:
                w.writerow({k: f"{v:.6g}" if isinstance(v, float) else v for k, v in r.items()})
    except OSError as e:
        raise InputError(f"cannot write {path}: {e}") from None


def print_table(rows):
    print(f"{'hull':16} {'Fn':>5} {'lam/H':>6} {'head':>5} {'Hs':>5} {'Tp':>5}  {'response':10} "
          f"{'sig. ampl.':>11} {'unit':4} {'Tz_e [s]':>8} {'outside':>8}")
    for r in rows:
        print(f"{r['hull'][:16]:16} {r['froude_number']:5.2f} {r['wave_steepness']:6g} {r['heading_deg']:5g} "
              f"{r['hs_m']:5g} {r['tp_s']:5g}  {r['response'][:10]:10} {r['significant_amplitude']:11.4g} "
              f"{r['unit']:4} {r['tz_e']:8.3g} {100 * r['energy_outside']:7.3g}%")


def add_plot_selection_arguments(parser):
    """The store and condition selection the plot scripts share."""
    parser.add_argument("store")
    parser.add_argument("--hull", help="hull name (default: the first)")
    parser.add_argument("--heading", type=float, nargs="+", help="headings [deg] (default: all)")
    parser.add_argument("--froude", type=float, nargs="+", help="Froude numbers (default: all)")
    parser.add_argument("--steepness", type=float, nargs="+", help="wave steepness lambda/H (default: all)")


def save_figure(fig, path, dpi=100):
    """Writes and closes a matplotlib figure; an unwritable path or unknown format is an InputError."""
    import matplotlib.pyplot as plt
    fig.tight_layout()
    try:
        fig.savefig(path, dpi=dpi)
    except (OSError, ValueError) as e:
        raise InputError(f"cannot write {path}: {e}") from None
    finally:
        plt.close(fig)


def polar_plot(rows, response, path):
    """Significant amplitude of `response` versus mean heading: head seas up, waves from starboard on the
    right; the port half (open markers) mirrors the starboard headings by symmetry."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    chosen = [r for r in rows if r["response"] == response]
    if not chosen:
        raise InputError(f"no result for the plotted response '{response}'")
    fig, ax = plt.subplots(subplot_kw={"projection": "polar"}, figsize=(7, 7))
    ax.set_theta_zero_location("N")
    ax.set_theta_direction(-1)
    curves = {}
    for r in chosen:
        key = (r["hull"], r["froude_number"], r["wave_steepness"], r["hs_m"], r["tp_s"])
        curves.setdefault(key, []).append((r["heading_deg"], r["significant_amplitude"]))
    for (hull, fn, lh, h, t), points in curves.items():
        starboard = sorted(points)
        port = [(360 - mu, a) for mu, a in starboard if not np.isclose(mu % 180, 0)]
        full = sorted([(180 - mu, a) for mu, a in starboard] + [(180 - mu, a) for mu, a in port])
        if np.isclose(starboard[0][0], 0) and len(full) > 2:  # following seas present: close the circle
            full.append((full[0][0] + 360, full[0][1]))
        line, = ax.plot(np.radians([p[0] for p in full]), [p[1] for p in full],
                        label=f"{hull} Fn {fn:g} Hs {h:g} m Tp {t:g} s" + (f" lambda/H {lh:g}" if len(
                            {k[2] for k in curves}) > 1 else ""))
        ax.plot(np.radians([180 - mu for mu, _ in starboard]), [a for _, a in starboard], "o", color=line.get_color())
        ax.plot(np.radians([180 - mu for mu, _ in port]), [a for _, a in port], "o", mfc="none", color=line.get_color())
    ticks = np.arange(0, 360, 45)
    ax.set_xticks(np.radians(ticks))
    ax.set_xticklabels([f"{(180 - t) % 360:g}" for t in ticks])
    r0 = chosen[0]
    crest = "long-crested" if r0["spreading_s"] == 0 else f"cos^{2 * r0['spreading_s']:g} spreading"
    ax.set_title(f"significant amplitude 2 sqrt(m0) of {response} [{r0['unit']}] vs heading [deg]\n"
                 f"{r0['spectrum']}, {crest}", fontsize=10)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.05), fontsize=8)
    save_figure(fig, path, dpi=110)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("store")
    parser.add_argument("--hs", type=float, nargs="+", required=True, help="significant wave heights [m]")
    parser.add_argument("--tp", type=float, nargs="+", required=True, help="peak periods [s]")
    parser.add_argument("--spectrum", choices=SPECTRA, default="bretschneider")
    parser.add_argument("--gamma", type=float, default=3.3, help="JONSWAP peak enhancement (default 3.3)")
    parser.add_argument("--spreading", type=float, default=0.0, metavar="S",
                        help="cos^2s spreading exponent s; 0 (default): long-crested")
    parser.add_argument("--hull", nargs="+", help="hull names (default: all)")
    parser.add_argument("--heading", type=float, nargs="+", help="mean headings [deg] (default: all)")
    parser.add_argument("--froude", type=float, nargs="+", help="Froude numbers (default: all)")
    parser.add_argument("--steepness", type=float, nargs="+", help="wave steepness lambda/H (default: all)")
    parser.add_argument("--response", nargs="+", help="e.g. heave pitch roll V5 V3@-25 (default: all motions, "
                        "and V2..V6 at midship where loads are stored); the plot shows the first (default heave)")
    parser.add_argument("--out-table", metavar="FILE.csv")
    parser.add_argument("--out-plot", metavar="FILE.png")
    args = parser.parse_args(argv)
    try:
        rows, notes = significant_amplitudes(args.store, args.hs, args.tp, args.spectrum, args.gamma, args.spreading,
                                             args.hull, args.heading, args.froude, args.steepness, args.response)
        for n in notes:
            print(f"irregular_sea.py: warning: {n}", file=sys.stderr)
        if not rows:
            raise InputError(f"{args.store}: no selected condition holds data")
        print_table(rows)
        if args.out_table:
            write_table(rows, args.out_table)
        if args.out_plot:
            polar_plot(rows, args.response[0] if args.response else "heave", args.out_plot)
    except InputError as e:
        print(f"irregular_sea.py: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
