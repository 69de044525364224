"""scripts/python/irregular_sea.py: closed-form checks on synthetic stores (constant and analytic
transfer functions, short-crested seas, following seas with omega_e through zero) and a run on a real
store made by the seasweep binary."""
import contextlib
import csv
import io
import math
import os
import shutil
import subprocess
import sys
import unittest

import numpy as np
import xarray as xr
from scipy import integrate, special

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seasweep_testing as st  # noqa: E402

SCRIPTS = os.path.join(st.SOURCE, "scripts", "python")
sys.path.insert(0, SCRIPTS)
import irregular_sea as irr  # noqa: E402

G = 9.80665
RHO = 1025.0
LPP, BEAM = 100.0, 20.0
HS, TP = 4.0, 10.0
WP = 2 * math.pi / TP
DOFS = ["surge", "sway", "heave", "roll", "pitch", "yaw"]


def write_store(path, omega, headings=(180.0,), froudes=(0.0,), heave=None, pitch=None, v5=None):
    """A store with the real one's names and dimensions: one hull 'synthetic', wave steepness 50, the
    wavelength ratios of the wave frequencies `omega` (ascending ratio = descending omega, as written
    by seasweep). heave(omega, heading), pitch (per k zeta_a) and v5 (per rho g zeta_a B Lpp^2) give the
    real-valued transfer functions; everything else is zero."""
    omega = np.sort(np.asarray(omega, dtype=float))[::-1]
    k = omega ** 2 / G
    ratio = 2 * math.pi / k / LPP
    nh, nf, nr = len(headings), len(froudes), len(omega)
    speed = np.asarray(froudes) * math.sqrt(G * LPP)
    motion = np.zeros((1, nh, nf, 1, nr, 6, 2))
    load = np.zeros((nh, nf, 1, nr, 3, 5, 2))
    for i, mu in enumerate(headings):
        if heave:
            motion[0, i, :, 0, :, 2, 0] = heave(omega, mu)
        if pitch:
            motion[0, i, :, 0, :, 4, 0] = pitch(omega, mu)
        if v5:
            load[i, :, 0, :, 1, 3, 0] = v5(omega, mu)
    omega_e = omega[None, None, :] - omega ** 2 * speed[None, :, None] * np.cos(np.radians(headings))[:, None, None] / G
    per_condition = ("hull", "heading", "froude_number", "wave_steepness")
    root = xr.Dataset(
        {"motion": (per_condition + ("wavelength_ratio", "dof", "complex"), motion),
         "wave_frequency": (("hull", "wavelength_ratio"), omega[None]),
         "wavenumber": (("hull", "wavelength_ratio"), k[None]),
         "forward_speed": (("hull", "froude_number"), speed[None]),
         "encounter_frequency": (("hull", "heading", "froude_number", "wavelength_ratio"), omega_e[None]),
         "done": (per_condition, np.ones((1, nh, nf, 1), np.uint8)),
         "status": (per_condition, np.ones((1, nh, nf, 1), np.int8)),
         "message": (per_condition, np.full((1, nh, nf, 1), "", dtype=object))},
        coords={"hull": ["synthetic"], "heading": list(headings), "froude_number": list(froudes),
                "wave_steepness": [50.0], "wavelength_ratio": ratio, "dof": DOFS, "complex": ["re", "im"]},
        attrs={"gravity": G, "water_density": RHO})
    root.to_netcdf(path, engine="h5netcdf")
    group = xr.Dataset(
        {"sectional_load": (("heading", "froude_number", "wave_steepness", "wavelength_ratio", "cut", "load_component",
                   "complex"), load),
         "cut_x": (("cut",), np.array([-25.0, 0.0, 25.0]))},
        coords={"load_component": ["V2", "V3", "V4", "V5", "V6"]},
        attrs={"hull_name": "synthetic", "Lpp": LPP, "beam": BEAM, "water_density": RHO, "gravity": G,
               "origin_from_fp": LPP / 2})
    group.to_netcdf(path, mode="a", group="hulls/synthetic", engine="h5netcdf")
    return omega


def bretschneider_moment(n, lo, hi):
    """int_lo^hi omega^n S(omega) d omega of the Bretschneider spectrum, by u = 5/4 (wp/omega)^4:
    Hs^2/16 wp^n (5/4)^(n/4) Gamma(1 - n/4) [P(1 - n/4, u(lo)) - P(1 - n/4, u(hi))], n < 4."""
    a = 1 - n / 4
    u = lambda w: 1.25 * (WP / w) ** 4  # noqa: E731
    return (HS ** 2 / 16 * WP ** n * 1.25 ** (n / 4) * special.gamma(a)
            * (special.gammainc(a, u(lo)) - special.gammainc(a, u(hi))))


def interpolation_bound(omega, f2, spectrum):
    """A bound of the error of interpolating |H|^2 = f linearly between the store's frequencies:
    sum over the intervals h of (h^2 / 8) max|f''| int S d omega (f2 is |f''|, monotonic on each interval;
    `spectrum` may include a factor, e.g. omega_e^2 for m2)."""
    w = np.sort(omega)
    total = 0.0
    for a, b in zip(w[:-1], w[1:]):
        part = integrate.quad(spectrum, a, b, epsabs=0, epsrel=1e-8)[0]
        total += (b - a) ** 2 / 8 * max(f2(a), f2(b)) * part
    return total


def trapezoid_bound(f, lo, hi):
    """The composite trapezoidal rule's error bound (h^2 / 12) int |f''| d omega for the script's step
    h = omega_p / STEPS_PER_PEAK (the store's points only shorten steps); f'' by finite differences."""
    w = np.linspace(lo, hi, 400001)
    d2 = np.gradient(np.gradient(f(w), w), w)
    return (WP / irr.STEPS_PER_PEAK) ** 2 / 12 * np.trapz(np.abs(d2), w)


def bretschneider(w):
    return irr.spectrum(w, HS, TP)


class Spectra(unittest.TestCase):
    def test_m0_is_hs2_over_16_for_bretschneider_and_jonswap(self):
        for kind, gamma in [("bretschneider", 3.3), ("jonswap", 1.0), ("jonswap", 2.0), ("jonswap", 3.3), ("jonswap", 7.0)]:
            f = lambda w: float(irr.spectrum(w, HS, TP, kind, gamma))  # noqa: E731
            m0 = sum(integrate.quad(f, a, b, epsabs=0, epsrel=1e-12)[0] for a, b in [(0, WP), (WP, np.inf)])
            self.assertLess(abs(m0 / (HS ** 2 / 16) - 1), 1e-9, (kind, gamma))

    def test_jonswap_is_peaked_and_gamma_one_is_bretschneider(self):
        w = np.linspace(0.2, 3, 500)
        np.testing.assert_allclose(irr.spectrum(w, HS, TP, "jonswap", 1.0), irr.spectrum(w, HS, TP), rtol=1e-12)
        ratio = irr.spectrum(WP, HS, TP, "jonswap", 3.3) / irr.spectrum(WP, HS, TP)
        self.assertAlmostEqual(ratio, 3.3 / irr.jonswap_normalisation(3.3), places=12)
        # Goda's approximation of the normalisation, 1 - 0.287 ln gamma, is within 0.3 % at 3.3.
        self.assertAlmostEqual(1 / irr.jonswap_normalisation(3.3), 1 - 0.287 * math.log(3.3), delta=0.003)
        self.assertAlmostEqual(w[np.argmax(irr.spectrum(w, HS, TP))], WP, delta=w[1] - w[0])


class SyntheticStores(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = st.temp_dir("seasweep-irregular-")
        # 0.15 .. 25 rad/s (wp = 0.63): the Bretschneider tail outside is 1.25 (wp / 25)^4 = 5e-7 of m0.
        cls.omega = np.geomspace(0.15, 25.0, 600)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def store(self, name, **kw):
        path = os.path.join(self.dir, name)
        write_store(path, self.omega, **kw)
        return path

    def one(self, path, **kw):
        rows, notes = irr.significant_amplitudes(path, [HS], [TP], **kw)
        self.assertEqual(len(rows), 1, rows)
        return rows[0]

    def test_constant_heave_gives_the_spectrum_m0_minus_the_truncated_tail(self):
        path = self.store("constant.h5", heave=lambda w, mu: np.ones_like(w))
        lo, hi = self.omega.min(), self.omega.max()
        for kind in ("bretschneider", "jonswap"):
            with self.subTest(kind=kind):
                f = lambda w: float(irr.spectrum(w, HS, TP, kind))  # noqa: E731
                if kind == "bretschneider":  # the cumulative spectrum is exp(-5/4 (wp/omega)^4)
                    tail = 1 - math.exp(-1.25 * (WP / hi) ** 4) + math.exp(-1.25 * (WP / lo) ** 4)
                    expected = bretschneider_moment(0, lo, hi)
                    self.assertAlmostEqual(expected, HS ** 2 / 16 * (1 - tail), delta=1e-14)
                else:
                    tail = (integrate.quad(f, 0, lo, epsabs=0, epsrel=1e-10)[0]
                            + integrate.quad(f, hi, np.inf, epsabs=0, epsrel=1e-10)[0]) / (HS ** 2 / 16)
                    expected = HS ** 2 / 16 * (1 - tail)
                self.assertLess(tail, 1e-6)
                r = self.one(path, kind=kind, responses=["heave"])
                # Bounds 9e-6 (Bretschneider) and 5e-5 (JONSWAP) of m0; measured errors 5e-8 and 8e-7.
                bound = trapezoid_bound(lambda w: irr.spectrum(w, HS, TP, kind), lo, hi)
                self.assertLess(bound / expected, 1e-4)
                self.assertLess(abs(r["m0"] - expected), bound, r["m0"] / expected - 1)
                self.assertAlmostEqual(r["energy_outside"], tail, delta=1e-9)
                self.assertAlmostEqual(r["significant_amplitude"], 2 * math.sqrt(r["m0"]), places=12)
                self.assertAlmostEqual(r["significant_amplitude"], HS / 2, delta=1e-4 * HS)
                self.assertEqual(r["unit"], "m")

    def test_m2_and_tz_at_zero_speed_are_the_analytic_bretschneider_moments(self):
        path = self.store("constant2.h5", heave=lambda w, mu: np.ones_like(w))
        r = self.one(path, responses=["heave"])
        lo, hi = self.omega.min(), self.omega.max()
        m0, m2 = bretschneider_moment(0, lo, hi), bretschneider_moment(2, lo, hi)
        self.assertLess(abs(r["m2_e"] - m2), trapezoid_bound(lambda w: w ** 2 * bretschneider(w), lo, hi))
        self.assertLess(abs(r["m0"] - m0), trapezoid_bound(bretschneider, lo, hi))
        self.assertLess(abs(r["tz_e"] / (2 * math.pi * math.sqrt(m0 / m2)) - 1), 1e-4)
        # Over 0..inf, Tz = 2 pi / (wp (5/4)^(1/4) pi^(1/4)) = 0.710 Tp; the cut tail shifts it by < 0.1 %.
        self.assertAlmostEqual(r["tz_e"] / TP, 1 / (1.25 ** 0.25 * math.pi ** 0.25), delta=1e-3)

    def test_heave_proportional_to_omega_gives_the_analytic_m2_over_wp2(self):
        path = self.store("linear.h5", heave=lambda w, mu: w / WP)
        r = self.one(path, responses=["heave"])
        expected = bretschneider_moment(2, self.omega.min(), self.omega.max()) / WP ** 2
        # |H|^2 = omega^2/wp^2 is interpolated linearly between the store's points: f'' = 2/wp^2.
        bound = (interpolation_bound(self.omega, lambda w: 2 / WP ** 2, bretschneider)
                 + trapezoid_bound(lambda w: (w / WP) ** 2 * bretschneider(w), self.omega.min(), self.omega.max()))
        self.assertLess(abs(r["m0"] - expected), bound)
        self.assertLess(bound / expected, 1e-3)

    def test_rotations_are_converted_from_per_wave_slope_to_degrees_per_metre(self):
        path = self.store("pitch.h5", pitch=lambda w, mu: np.ones_like(w))
        r = self.one(path, responses=["pitch"])
        self.assertEqual(r["unit"], "deg")
        c = (180 / math.pi) ** 2 / G ** 2  # |H|^2 = (k 180/pi)^2, k = omega^2/g
        f = lambda w: c * w ** 4 * bretschneider(w)  # noqa: E731
        expected = sum(integrate.quad(f, a, b, epsabs=0, epsrel=1e-10)[0] for a, b in [(0.15, WP), (WP, 25.0)])
        bound = (interpolation_bound(self.omega, lambda w: 12 * c * w ** 2, bretschneider)
                 + trapezoid_bound(f, self.omega.min(), self.omega.max()))
        self.assertLess(abs(r["m0"] - expected), bound)
        self.assertLess(bound / expected, 1e-3)

    def test_loads_are_converted_to_newton_metres_per_metre(self):
        path = self.store("load.h5", v5=lambda w, mu: np.ones_like(w))
        for response, cut in [("V5", 0.0), ("V5@20", 25.0)]:
            r = self.one(path, responses=[response])
            self.assertEqual((r["unit"], r["cut_x_m"]), ("N m", cut))
            scale = RHO * G * BEAM * LPP ** 2
            expected = scale ** 2 * bretschneider_moment(0, self.omega.min(), self.omega.max()) if cut == 0 else 0.0
            self.assertAlmostEqual(r["m0"], expected, delta=scale ** 2 * trapezoid_bound(bretschneider, 0.15, 25.0))

    def test_short_crested_with_a_heading_independent_response_equals_long_crested(self):
        headings = (180.0, 135.0, 90.0, 45.0, 0.0)
        path = self.store("spread.h5", headings=headings, froudes=(0.0, 0.25), heave=lambda w, mu: np.ones_like(w))
        long, _ = irr.significant_amplitudes(path, [HS], [TP], responses=["heave"])
        for s in (1, 2, 10):
            short, notes = irr.significant_amplitudes(path, [HS], [TP], spreading=s, responses=["heave"])
            self.assertEqual(len(short), len(long))
            for a, b in zip(long, short):
                self.assertEqual((a["heading_deg"], a["froude_number"]), (b["heading_deg"], b["froude_number"]))
                self.assertAlmostEqual(b["m0"] / a["m0"], 1, delta=1e-12)
            self.assertFalse([n for n in notes if "cover" in n], notes)  # mirrored headings cover +-90 deg

    def test_spreading_weights_are_the_normalised_cos2s_trapezoid(self):
        directions = [90.0, 135.0, 180.0, 225.0, 270.0]
        for s in (1, 2, 5):
            idx, w, uncovered = irr.spreading_weights(180.0, directions, s)
            d = np.cos(np.radians(np.array(directions)[idx] - 180)) ** (2 * s)
            np.testing.assert_allclose(w, d / d.sum(), atol=1e-15)
            self.assertAlmostEqual(w.sum(), 1, places=14)
            self.assertAlmostEqual(uncovered, 0, places=9)
        np.testing.assert_allclose(irr.spreading_weights(180.0, directions, 1)[1], [0, 0.25, 0.5, 0.25, 0], atol=1e-15)
        # Directions only on one side of the mean: the uncovered part of cos^2 is one half.
        self.assertAlmostEqual(irr.spreading_weights(90.0, [90.0, 135.0, 180.0], 1)[2], 0.5, places=9)

    def test_short_crested_weights_a_heading_dependent_response(self):
        headings = (180.0, 135.0, 90.0)
        amp = {180.0: 1.0, 135.0: 2.0, 90.0: 3.0}
        path = self.store("heading.h5", headings=headings, heave=lambda w, mu: amp[mu] * np.ones_like(w))
        r = self.one(path, spreading=1, headings=[180.0], responses=["heave"])
        # cos^2 at -90, -45, 0, 45, 90 deg (225 and 270 mirror 135 and 90): weights 0, 1/4, 1/2, 1/4, 0.
        m0 = bretschneider_moment(0, self.omega.min(), self.omega.max())
        self.assertAlmostEqual(r["m0"], (0.5 * 1 + 0.5 * 4) * m0, delta=2.5 * trapezoid_bound(bretschneider, 0.15, 25.0))

    def test_following_seas_integrate_over_omega_through_omega_e_zero(self):
        froude = 0.3  # V = 9.4 m/s: omega_e = 0 at omega = g/V = 1.04 rad/s, d omega_e/d omega = 0 at 0.52
        path = self.store("following.h5", headings=(0.0,), froudes=(froude,), heave=lambda w, mu: w / WP)
        speed = froude * math.sqrt(G * LPP)
        with xr.open_dataset(path, engine="h5netcdf") as ds:
            we = ds.encounter_frequency.values.ravel()
        self.assertTrue(we.min() < 0 < we.max())
        r = self.one(path, responses=["heave"])
        lo, hi = self.omega.min(), self.omega.max()
        # Over omega the moment does not depend on the speed; an integral over omega_e with the Jacobian
        # 1/|d omega_e/d omega| would be singular at 0.52 rad/s.
        expected = bretschneider_moment(2, lo, hi) / WP ** 2
        bound = (interpolation_bound(self.omega, lambda w: 2 / WP ** 2, bretschneider)
                 + trapezoid_bound(lambda w: (w / WP) ** 2 * bretschneider(w), lo, hi))
        self.assertTrue(all(math.isfinite(r[k]) for k in ("m0", "m2_e", "tz_e")))
        self.assertLess(abs(r["m0"] - expected), bound)
        f = lambda w: (w - w ** 2 * speed / G) ** 2 * (w / WP) ** 2 * bretschneider(w)  # noqa: E731
        m2 = sum(integrate.quad(f, a, b, epsabs=0, epsrel=1e-10, limit=200)[0]
                 for a, b in [(lo, WP), (WP, G / speed), (G / speed, hi)])
        weighted = lambda w: (w - w ** 2 * speed / G) ** 2 * bretschneider(w)  # noqa: E731  (omega_e^2 is exact)
        bound = interpolation_bound(self.omega, lambda w: 2 / WP ** 2, weighted) + trapezoid_bound(f, lo, hi)
        self.assertLess(abs(r["m2_e"] - m2), bound)
        self.assertLess(bound / m2, 1e-3)

    def test_the_command_line_writes_the_table_and_rejects_bad_input(self):
        path = self.store("cli.h5", headings=(180.0, 90.0), heave=lambda w, mu: np.ones_like(w))
        table = os.path.join(self.dir, "cli.csv")
        script = os.path.join(SCRIPTS, "irregular_sea.py")
        p = subprocess.run([sys.executable, script, path, "--hs", "2", "4", "--tp", "10", "--response", "heave", "pitch",
                            "--spectrum", "jonswap", "--out-table", table], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(table) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 2 * 2 * 2)
        self.assertEqual(list(rows[0]), irr.COLUMNS)
        heave = [r for r in rows if r["response"] == "heave"]
        for r in heave:
            self.assertAlmostEqual(float(r["significant_amplitude"]), float(r["hs_m"]) / 2, delta=1e-5)
        for args, text in [(["--heading", "45"], "heading 45 is not on the store's axis"),
                           (["--response", "heav"], "unknown response 'heav'"),
                           (["--response", "V5@x"], "must be a number"),
                           (["--hull", "other"], "no hull 'other'"),
                           (["--spreading", "-1"], "must be >= 0")]:
            err = io.StringIO()  # in-process: main() returns the exit code (a subprocess each costs the imports)
            with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
                code = irr.main([path, "--hs", "2", "--tp", "10", *args])
            self.assertEqual(code, 2, (args, err.getvalue()))
            self.assertIn(text, err.getvalue())
        p = subprocess.run([sys.executable, script, os.path.join(self.dir, "missing.h5"), "--hs", "2", "--tp", "10"],
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("missing.h5: no such file", p.stderr)
        self.assertNotIn("Traceback", p.stderr)


class RealStore(unittest.TestCase):
    """Wigley I (coarse) in head, bow-quartering, beam and following seas at Fn 0.2: the non-monotonic
    omega_e of a real store."""

    @classmethod
    def setUpClass(cls):
        if not os.path.isfile(st.BINARY):
            raise RuntimeError(f"seasweep binary not found at {st.BINARY}: build it or set SEASWEEP_BINARY")
        cls.dir = st.temp_dir("seasweep-irregular-real-")
        st.make_hulls(cls.dir)
        config = st.write_config(cls.dir, ["wigley-1.toml"], headings=(180.0, 135.0, 90.0, 0.0), froude=(0.2,),
                                 steepness=(50.0,), ratios="{ start = 0.5, stop = 3.0, count = 6 }")
        cls.store = os.path.join(cls.dir, "wigley.h5")
        st.run(["sweep", config, "--out", cls.store, "--threads", "2", "-q"])

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_the_script_runs_and_matches_an_independent_quadrature(self):
        table, plot = os.path.join(self.dir, "sea.csv"), os.path.join(self.dir, "sea.png")
        p = subprocess.run([sys.executable, os.path.join(SCRIPTS, "irregular_sea.py"), self.store, "--hs", "0.1",
                            "--tp", "1.5", "2", "--response", "heave", "pitch", "roll", "--out-table", table,
                            "--out-plot", plot], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertNotIn("Traceback", p.stderr)
        self.assertIn("miss", p.stderr)  # lambda/Lpp 0.5 .. 3 does not cover these spectra: a warning
        with open(plot, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        with open(table) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 4 * 3 * 2)
        with xr.open_dataset(self.store, engine="h5netcdf") as ds:
            m = ds.motion.sel(hull="wigley-1", froude_number=0.2, wave_steepness=50.0)
            omega = ds.wave_frequency.sel(hull="wigley-1").values
            heave = (m.sel(dof="heave", complex="re") + 1j * m.sel(dof="heave", complex="im"))
            order = np.argsort(omega)
            for heading in (180.0, 135.0, 90.0, 0.0):
                h2 = np.abs(heave.sel(heading=heading).values[order]) ** 2
                spec = lambda w: float(irr.spectrum(w, 0.1, 2.0))  # noqa: E731
                f = lambda w: float(np.interp(w, omega[order], h2)) * spec(w)  # noqa: E731
                w = omega[order]
                m0 = sum(integrate.quad(f, a, b, epsabs=0, epsrel=1e-10)[0] for a, b in zip(w[:-1], w[1:]))
                row = [r for r in rows if r["response"] == "heave" and float(r["heading_deg"]) == heading
                       and float(r["tp_s"]) == 2.0][0]
                self.assertLess(abs(float(row["m0"]) / m0 - 1), 1e-5, heading)
        for r in rows:
            self.assertTrue(math.isfinite(float(r["significant_amplitude"])), r)
            if r["response"] != "roll" or float(r["heading_deg"]) in (135.0, 90.0):  # no roll in head or following seas
                self.assertGreater(float(r["significant_amplitude"]), 0, r)
                self.assertTrue(math.isfinite(float(r["tz_e"])), r)

    def test_short_crested_runs_on_the_real_store(self):
        rows, notes = irr.significant_amplitudes(self.store, [0.1], [2.0], "jonswap", spreading=2, responses=["roll"])
        self.assertEqual([r["heading_deg"] for r in rows], [180.0, 135.0, 90.0, 0.0])
        # Head seas roll through the components from 135 and 225 (the mirror image of 135) ...
        self.assertTrue(all(r["significant_amplitude"] > 0 for r in rows[:3]))
        # ... following seas have only 0 and +-90 deg: all weight on 0, so no roll, and a warning.
        self.assertLess(rows[3]["significant_amplitude"], 1e-12)
        self.assertTrue([n for n in notes if "heading 0," in n and "effectively long-crested" in n], notes)


if __name__ == "__main__":
    unittest.main()
