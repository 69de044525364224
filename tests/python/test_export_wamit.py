"""`seasweep export` (docs/exports.md): WAMIT files read back by an independent parser and checked
against the store (normalisation, frame and heading conversion, phases), the equations of motion
closed in WAMIT's frame, the tidy CSV's row count and round trip, and the RAO table."""
import cmath
import math
import os
import shutil
import sys
import unittest

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seasweep_testing as st  # noqa: E402

HULL = "series60-cb070"  # not fore-aft symmetric: A35, C35 are far from zero
HEADINGS = (180.0, 90.0, 135.0)
# Program frame (x aft, y starboard) to WAMIT's (x forward, y port): a rotation by 180 deg about z.
T = np.array([-1.0, -1.0, 1.0, -1.0, -1.0, 1.0])
# The files carry 10 significant digits (%16.9E): relative rounding 5e-10; the tests allow more.
FILE_RTOL = 1e-8
# Solving the 6x6 equations with file-rounded matrices amplifies the rounding by their condition.
CLOSURE_RTOL = 1e-5


def parse_numbers(path):
    """Every line of a WAMIT numeric file as a list of floats (no header lines are allowed)."""
    rows = []
    with open(path) as f:
        for line in f:
            fields = line.split()
            if not fields:
                continue
            rows.append([float(x) for x in fields])  # raises on a header line
    return rows


def complex_of(pair):
    return pair[..., 0] + 1j * pair[..., 1]


class ExportWamit(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = st.temp_dir("seasweep-export-")
        st.make_hulls(cls.dir)
        config = st.write_config(cls.dir, [HULL + ".toml"], headings=HEADINGS, froude=(0.0, 0.2), steepness=(50.0,),
                                 ratios="{ start = 0.5, stop = 3.0, step = 0.5 }")
        with open(config, "a") as f:
            f.write("\n[outputs]\ncoefficients = true\n")
        cls.store = os.path.join(cls.dir, "sweep.h5")
        st.run(["sweep", config, "--out", cls.store, "--threads", "2", "-q"])
        cls.out = os.path.join(cls.dir, "wamit") + "/"
        st.run(["export", cls.store, "--format", "wamit", "--out", cls.out])
        stem = os.path.join(cls.out, HULL)
        cls.f1, cls.f3, cls.f4, cls.hst = (parse_numbers(stem + ext) for ext in (".1", ".3", ".4", ".hst"))

        with h5py.File(cls.store, "r") as f:
            g = f["hulls/" + HULL]
            cls.rho = float(g.attrs["water_density"])
            cls.g = float(g.attrs["gravity"])
            cls.headings = list(f["heading"][()])
            cls.froude = list(f["froude_number"][()])
            fn0 = cls.froude.index(0.0)
            cls.fn0 = fn0
            cls.omega = f["wave_frequency"][0]
            cls.k = f["wavenumber"][0]
            cls.A = g["added_mass"][:, fn0, 0]          # heading, wavelength, i, j
            cls.B = g["damping"][:, fn0, 0]
            cls.X = complex_of(g["excitation"][:, fn0, 0])  # heading, wavelength, i
            cls.Bv = g["viscous_roll_damping"][:, fn0, 0]
            cls.C = g["restoring"][()]
            cls.M = g["mass_matrix"][()]
            cls.motion = complex_of(f["motion"][0, :, :, 0])  # heading, Fn, wavelength, dof

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    # --- helpers --------------------------------------------------------------------------------
    def wavelength_of(self, period):
        w = np.argmin(np.abs(2.0 * math.pi / self.omega - period))
        self.assertAlmostEqual(2.0 * math.pi / self.omega[w], period, delta=1e-6 * period)
        return w

    def heading_index(self, beta):
        # beta = mu (docs/exports.md): WAMIT's propagation direction equals SeaSweep's heading.
        return self.headings.index(beta)

    def assert_close(self, got, expected, scale, what):
        self.assertLessEqual(abs(got - expected), FILE_RTOL * scale, f"{what}: {got} != {expected}")

    def radiation(self):
        """Parsed .1 as {period: (Abar[6x6], Bbar[6x6])}."""
        out = {}
        for per, i, j, a, b in self.f1:
            a_bar, b_bar = out.setdefault(per, (np.full((6, 6), np.nan), np.full((6, 6), np.nan)))
            a_bar[int(i) - 1, int(j) - 1] = a
            b_bar[int(i) - 1, int(j) - 1] = b
        return out

    def forces(self, rows):
        """Parsed .3 or .4 as {(period, beta): complex[6]}, checking Mod and Pha against Re and Im."""
        out = {}
        for per, beta, i, mod, pha, re, im in rows:
            x = complex(re, im)
            self.assertAlmostEqual(mod, abs(x), delta=1e-8 * max(abs(x), 1e-30))
            if abs(x) > 1e-6 * max(1.0, mod):
                # Pha is the lead arg X in degrees.
                self.assertLess(abs(cmath.exp(1j * math.radians(pha)) - x / abs(x)), 1e-6)
            out.setdefault((per, beta), np.full(6, np.nan, dtype=complex))[int(i) - 1] = x
        return out

    # --- the files ----------------------------------------------------------------------------
    def test_the_files_have_no_header_and_the_documented_columns(self):
        self.assertTrue(all(len(r) == 5 for r in self.f1))
        self.assertTrue(all(len(r) == 7 for r in self.f3))
        self.assertTrue(all(len(r) == 7 for r in self.f4))
        self.assertEqual([(int(r[0]), int(r[1])) for r in self.hst], [(i, j) for i in range(1, 7) for j in range(1, 7)])

    def test_periods_are_those_of_the_store_in_descending_order_in_every_file(self):
        periods = []
        for r in self.f1:
            if not periods or periods[-1] != r[0]:
                periods.append(r[0])
        self.assertEqual(periods, sorted(periods, reverse=True))
        np.testing.assert_allclose(sorted(periods), sorted(2.0 * math.pi / self.omega), rtol=1e-7)
        self.assertNotIn(-1.0, periods)  # no zero-frequency limit from strip theory
        self.assertNotIn(0.0, periods)   # nor an infinite-frequency one
        for rows in (self.f3, self.f4):
            self.assertEqual(sorted({r[0] for r in rows}), sorted(periods))
            self.assertEqual(sorted({r[1] for r in rows}), sorted(HEADINGS))

    def test_added_mass_and_damping_are_normalised_by_rho_and_rho_omega(self):
        for per, (a_bar, b_bar) in self.radiation().items():
            w = self.wavelength_of(per)
            a33, b33 = self.A[0, w, 2, 2], self.B[0, w, 2, 2]
            self.assert_close(a_bar[2, 2], a33 / self.rho, abs(a33 / self.rho), "A33/rho")
            self.assert_close(b_bar[2, 2], b33 / (self.rho * self.omega[w]), abs(b33 / (self.rho * self.omega[w])),
                              "B33/(rho omega)")

    def test_every_matrix_element_is_transformed_by_t_a_t(self):
        for per, (a_bar, b_bar) in self.radiation().items():
            w = self.wavelength_of(per)
            expected_a = np.outer(T, T) * self.A[0, w] / self.rho
            expected_b = np.outer(T, T) * self.B[0, w] / (self.rho * self.omega[w])
            np.testing.assert_allclose(a_bar, expected_a, rtol=0, atol=FILE_RTOL * np.abs(expected_a).max())
            np.testing.assert_allclose(b_bar, expected_b, rtol=0, atol=FILE_RTOL * np.abs(expected_b).max())
            # A sign-changing coupling (heave-pitch, one index in {3, 6}) and one that keeps its sign.
            a35 = self.A[0, w, 2, 4]
            self.assertGreater(abs(a35), 1e-3 * math.sqrt(self.A[0, w, 2, 2] * self.A[0, w, 4, 4]))
            self.assertAlmostEqual(a_bar[2, 4], -a35 / self.rho, delta=FILE_RTOL * abs(a35 / self.rho))
            self.assertAlmostEqual(a_bar[4, 2], -self.A[0, w, 4, 2] / self.rho, delta=FILE_RTOL * abs(a35 / self.rho))
            self.assertAlmostEqual(a_bar[0, 4], self.A[0, w, 0, 4] / self.rho,
                                   delta=FILE_RTOL * abs(self.A[0, w, 4, 4] / self.rho))

    def test_the_restoring_matrix_is_over_rho_g_with_c35_sign_changed(self):
        c_bar = np.zeros((6, 6))
        for i, j, c in self.hst:
            c_bar[int(i) - 1, int(j) - 1] = c
        expected = np.outer(T, T) * self.C / (self.rho * self.g)
        np.testing.assert_allclose(c_bar, expected, rtol=0, atol=FILE_RTOL * np.abs(expected).max())
        self.assertGreater(abs(self.C[2, 4]), 1e-3 * math.sqrt(self.C[2, 2] * self.C[4, 4]))
        self.assertAlmostEqual(c_bar[2, 4], -self.C[2, 4] / (self.rho * self.g), delta=FILE_RTOL * abs(expected).max())

    def test_excitation_is_over_rho_g_a_with_the_sway_force_sign_changed(self):
        forces = self.forces(self.f3)
        self.assertEqual(len(forces), len(self.omega) * len(HEADINGS))
        for (per, beta), x_bar in forces.items():
            w, h = self.wavelength_of(per), self.heading_index(beta)
            x = self.X[h, w]
            scale = np.abs(x).max() / (self.rho * self.g)
            self.assertLess(abs(x_bar[2] - x[2] / (self.rho * self.g)), FILE_RTOL * scale, "X3/(rho g A)")
            np.testing.assert_allclose(x_bar, T * x / (self.rho * self.g), rtol=0, atol=FILE_RTOL * scale)
        # Beam seas from starboard (beta = mu = 90): a real sway force whose sign flips.
        h = self.heading_index(90.0)
        for (per, beta), x_bar in forces.items():
            if beta != 90.0:
                continue
            x2 = self.X[h, self.wavelength_of(per), 1]
            self.assertGreater(abs(x2), 1e-3 * abs(self.X[h, self.wavelength_of(per), 2]))
            self.assertLess(abs(x_bar[1] + x2 / (self.rho * self.g)), FILE_RTOL * abs(x2) / (self.rho * self.g))

    def test_raos_are_the_store_motions_with_rotations_per_unit_amplitude(self):
        raos = self.forces(self.f4)
        for (per, beta), rao in raos.items():
            w, h = self.wavelength_of(per), self.heading_index(beta)
            m = self.motion[h, self.fn0, w]
            per_amplitude = m * np.array([1, 1, 1, self.k[w], self.k[w], self.k[w]])
            scale = max(np.abs(per_amplitude).max(), 1e-12)
            self.assertLess(abs(rao[2] - m[2]), FILE_RTOL * max(abs(m[2]), 1e-12), "heave RAO")
            np.testing.assert_allclose(rao, T * per_amplitude, rtol=0, atol=FILE_RTOL * scale)
            if beta == 90.0:  # roll: the sign flips (port up is WAMIT's positive roll)
                self.assertLess(abs(rao[3] + self.k[w] * m[3]), FILE_RTOL * scale)

    def test_long_head_waves_give_the_documented_phase_leads(self):
        # Longest period, beta = 180: heave -> 1 with Pha 0; WAMIT's pitch (bow down positive) follows
        # the wave slope, -i k A at the origin: Pha -> -90 deg (docs/exports.md, "Phase").
        longest = max(r[0] for r in self.f4)
        rows = {int(r[2]): r for r in self.f4 if r[0] == longest and r[1] == 180.0}
        self.assertLess(abs(rows[3][4]), 10.0)
        self.assertGreater(rows[3][3], 0.8)
        self.assertTrue(-135.0 < rows[5][4] < -45.0, rows[5])

    def test_the_files_close_the_equations_of_motion_in_wamit_axes(self):
        # [-w^2 (M + A) + i w (B + B44v) + C] eta = X with every term from the files (M and B44v from
        # the store, transformed by T): the conversion is one consistent change of frame.
        a_b = self.radiation()
        c_bar = np.zeros((6, 6))
        for i, j, c in self.hst:
            c_bar[int(i) - 1, int(j) - 1] = c
        forces, raos = self.forces(self.f3), self.forces(self.f4)
        m_w = np.outer(T, T) * self.M
        for (per, beta), x_bar in forces.items():
            w, h = self.wavelength_of(per), self.heading_index(beta)
            om = 2.0 * math.pi / per
            a_bar, b_bar = a_b[per]
            b = b_bar * self.rho * om
            b[3, 3] += self.Bv[h, w]
            lhs = -om ** 2 * (m_w + a_bar * self.rho) + 1j * om * b + c_bar * self.rho * self.g
            eta = np.linalg.solve(lhs, x_bar * self.rho * self.g)
            rao = raos[(per, beta)]
            self.assertLess(np.abs(eta - rao).max(), CLOSURE_RTOL * np.abs(rao).max(), (per, beta))

    # --- errors -------------------------------------------------------------------------------
    def test_a_store_without_zero_speed_or_coefficients_is_refused_with_exit_3(self):
        hull = "wigley-1.toml"
        no_fn0 = st.write_config(self.dir, [hull], headings=(180.0,), froude=(0.2,), steepness=(50.0,),
                                 ratios="[1.0, 2.0]", store="no-fn0.h5", name="no-fn0.toml")
        with open(no_fn0, "a") as f:
            f.write("\n[outputs]\ncoefficients = true\n")
        plain = st.write_config(self.dir, [hull], headings=(180.0,), froude=(0.0,), steepness=(50.0,),
                                ratios="[1.0, 2.0]", store="plain.h5", name="plain.toml")
        for config in (no_fn0, plain):
            st.run(["sweep", config, "-q"])
        p = st.run(["export", os.path.join(self.dir, "no-fn0.h5"), "--format", "wamit", "--out", self.dir + "/x/"],
                   check=False)
        self.assertEqual(p.returncode, 3, p.stderr)
        self.assertIn("no-fn0.h5", p.stderr)
        self.assertIn("Froude number 0", p.stderr)
        p = st.run(["export", os.path.join(self.dir, "plain.h5"), "--format", "wamit", "--out", self.dir + "/y/"],
                   check=False)
        self.assertEqual(p.returncode, 3, p.stderr)
        self.assertIn("plain.h5", p.stderr)
        self.assertIn("coefficients = true", p.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "y", "wigley-1.1")))
        p = st.run(["export", self.store, "--format", "wamit", "--hull", "nonesuch"], check=False)
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn(HULL, p.stderr)


class ExportCsvAndRaoTable(unittest.TestCase):
    """The CSV and the RAO table of a motions-only store (its own small sweep)."""

    @classmethod
    def setUpClass(cls):
        cls.dir = st.temp_dir("seasweep-export-csv-")
        st.make_hulls(cls.dir)
        cls.config = st.write_config(cls.dir, ["wigley-1.toml"], headings=(180.0, 90.0), froude=(0.0, 0.2),
                                     steepness=(50.0,), ratios="{ start = 0.5, stop = 2.0, step = 0.5 }")
        cls.store = os.path.join(cls.dir, "sweep.h5")
        st.run(["sweep", cls.config, "--out", cls.store, "-q"])

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_csv_has_one_row_per_condition_wavelength_and_dof_and_round_trips_a_value(self):
        import csv
        out = os.path.join(self.dir, "sweep.csv")
        st.run(["export", self.store, "--format", "csv", "--out", out])
        with open(out, newline="") as f:
            rows = list(csv.DictReader(f))
        with h5py.File(self.store, "r") as f:
            done = int(f["done"][()].sum())
            nw = len(f["wavelength_ratio"][()])
            motion = f["motion"][()]
            headings, froude = list(f["heading"][()]), list(f["froude_number"][()])
            ratios = list(f["wavelength_ratio"][()])
        self.assertEqual(len(rows), done * nw * 6)
        self.assertEqual({r["quantity"] for r in rows}, {"motion"})
        r = next(r for r in rows if float(r["heading_deg"]) == 90.0 and float(r["froude_number"]) == 0.2
                 and float(r["wavelength_ratio"]) == 1.0 and r["component"] == "roll")
        stored = motion[0, headings.index(90.0), froude.index(0.2), 0, ratios.index(1.0), 3]
        self.assertEqual(float(r["real"]), stored[0])  # %.17g: the double itself
        self.assertEqual(float(r["imag"]), stored[1])
        self.assertAlmostEqual(float(r["phase_lag_deg"]), -math.degrees(math.atan2(stored[1], stored[0])), places=9)
        self.assertEqual(r["unit"], "1 (per k zeta_a)")

    def test_rao_table_has_orcaflex_headers_and_converted_values(self):
        out = os.path.join(self.dir, "raos") + "/"
        st.run(["export", self.store, "--format", "rao-table", "--out", out])
        path = os.path.join(out, "wigley-1_Fn0.2_steepness50.txt")
        with open(path) as f:
            lines = f.read().splitlines()
        header = "WP XA XP YA YP ZA ZP RXA RXP RYA RYP RZA RZP".split()
        tables, current = {}, None
        for line in lines:
            if line.startswith("# direction "):
                current = float(line.split()[2])
                tables[current] = []
            elif line.split() == header:
                self.assertIsNotNone(current)
            elif line.strip() and not line.startswith("#"):
                tables[current].append([float(x) for x in line.split()])
        self.assertEqual(sorted(tables), [90.0, 180.0])
        with h5py.File(self.store, "r") as f:
            h, fn = list(f["heading"][()]).index(90.0), list(f["froude_number"][()]).index(0.2)
            m = complex_of(f["motion"][0, h, fn, 0])
            omega, k = f["wave_frequency"][0], f["wavenumber"][0]
        rows = tables[90.0]
        self.assertEqual(len(rows), len(omega))
        self.assertEqual([r[0] for r in rows], sorted(r[0] for r in rows))  # ascending period
        for r in rows:
            w = int(np.argmin(np.abs(2 * math.pi / omega - r[0])))
            self.assertAlmostEqual(r[5], abs(m[w, 2]), delta=1e-6 * max(abs(m[w, 2]), 1e-6))  # ZA m/m
            roll = -k[w] * m[w, 3] * 180.0 / math.pi  # deg/m, starboard down positive
            self.assertAlmostEqual(r[7], abs(roll), delta=1e-6 * abs(roll) + 1e-12)
            lag = -math.degrees(cmath.phase(roll))
            self.assertLess(abs((r[8] - lag + 180.0) % 360.0 - 180.0), 2e-3)


if __name__ == "__main__":
    unittest.main()
