"""A sweep through the real binary: readers, determinism, resume checks (issue #7)."""
import csv
import os
import shutil
import subprocess
import sys
import unittest

import numpy as np
import xarray as xr

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seasweep_testing as st  # noqa: E402


# Relative size of the negative heave damping the close-fit solver leaves at the top of the hull grid.
B33_HIGH_FREQUENCY_NOISE = 2e-5


class SweepEndToEnd(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = st.temp_dir("seasweep-e2e-")
        st.make_hulls(cls.dir)
        cls.config = st.write_config(cls.dir, ["wigley-1.toml", "series60-cb070.toml"], steepness=(50.0,), frequency_count=32)
        cls.one = os.path.join(cls.dir, "one.h5")
        cls.two = os.path.join(cls.dir, "two.h5")
        st.run(["sweep", cls.config, "--out", cls.one, "--threads", "1", "-q"])
        st.run(["sweep", cls.config, "--out", cls.two, "--threads", "2", "-q"])

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_xarray_opens_the_root_and_a_hull_group_with_both_engines(self):
        for engine in ("h5netcdf", "netcdf4"):
            with xr.open_dataset(self.one, engine=engine) as ds:
                self.assertEqual(ds.motion.dims, ("hull", "heading", "froude_number", "wave_steepness", "wavelength_ratio", "dof", "complex"))
                self.assertEqual(list(ds.hull.values), ["wigley-1", "series60-cb070"])
                self.assertEqual(list(ds.dof.values), ["surge", "sway", "heave", "roll", "pitch", "yaw"])
                self.assertTrue(bool((ds.done == 1).all()))
            with xr.open_dataset(self.one, engine=engine, group="hulls/wigley-1") as g:
                self.assertIn("station_x", g.variables)
                self.assertEqual(g.station_x.dims, ("station",))

    def test_ncdump_lists_the_file(self):
        p = subprocess.run(["ncdump", "-h", self.one], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("double motion(hull, heading, froude_number, wave_steepness, wavelength_ratio, dof, complex)", p.stdout)

    def test_motion_in_the_store_equals_run_csv_for_the_same_case(self):
        hull = os.path.join(self.dir, "wigley-1.toml")
        out = os.path.join(self.dir, "wigley.csv")
        st.run(["run", hull, "--csv", out, "--no-tables", "-q"])
        with open(out) as f:
            rows = [r for r in csv.DictReader(f) if float(r["heading_deg"]) == 180.0 and float(r["froude_number"]) == 0.2]
        self.assertTrue(rows)
        # The hull file's own wavelengths (0.5 .. 3.0 by 0.1) include the sweep's (by 0.25) at 0.5, 1.0, ...
        with xr.open_dataset(self.one, engine="h5netcdf") as ds:
            m = ds.motion.sel(hull="wigley-1", heading=180.0, froude_number=0.2, wave_steepness=50.0)
            for r in rows:
                ratio = float(r["wavelength_ratio"])
                if not np.isclose(ds.wavelength_ratio.values, ratio).any():
                    continue
                x = m.sel(wavelength_ratio=ratio, method="nearest").sel(dof=r["dof"])
                # Two independent section tables (different frequency grids) give the same motion to
                # the interpolation accuracy of the 2-D data, well inside 1 %.
                stored = complex(float(x.sel(complex="re")), float(x.sel(complex="im")))
                expected = complex(float(r["real"]), float(r["imag"]))
                self.assertLess(abs(stored - expected), 0.01 * max(abs(expected), 1e-3), (ratio, r["dof"]))

    def test_the_sections_table_equals_a_separate_2d_solve_of_the_same_station(self):
        import tomllib
        with open(os.path.join(self.dir, "wigley-1.toml"), "rb") as f:
            stations = tomllib.load(f)["stations"]
        with xr.open_dataset(self.one, engine="h5netcdf", group="hulls/wigley-1/sections") as t:
            self.assertEqual(t.a33.dims, ("section", "section_frequency"))
            self.assertTrue(bool((np.diff(t.section_frequency.values) > 0).all()))
            self.assertTrue(bool((t.a33 > 0).all()))
            # The hull grid reaches omega sqrt(L/g) = 20 (KT up to ~20), where the true heave damping
            # vanishes like exp(-2KT) and the force-based 2-D value is discretisation noise: measured
            # -1.7e-3 against a peak of 153 (1.1e-5). Negative beyond that noise would be a sign error.
            self.assertGreaterEqual(float(t.b33.min()), -B33_HIGH_FREQUENCY_NOISE * float(t.b33.max()))
        # Without a lid (whose size the sweep sets from its whole grid), the table's cell is the
        # section command's solve at the same frequency, to the printed digits.
        config = st.write_config(self.dir, ["wigley-1.toml"], headings=(180.0,), froude=(0.0,), steepness=(50.0,),
                                 name="no-lid.toml", store="no-lid.h5")
        with open(config, "a") as f:
            f.write('irregular_frequencies = "none"\n')
        store = os.path.join(self.dir, "no-lid.h5")
        st.run(["sweep", config, "--out", store, "-q"])
        with xr.open_dataset(store, engine="h5netcdf", group="hulls/wigley-1/sections") as t:
            section, freq = 4, 7
            station = int(t.section_station.values[section])
            omega = float(t.section_frequency.values[freq])
            stored = {k: float(t[k].values[section, freq]) for k in ("a22", "b22", "a33", "b33", "a44", "b44")}
        offsets = os.path.join(self.dir, "station.txt")
        with open(offsets, "w") as f:
            for y, z in zip(stations[station]["y_m"], stations[station]["z_m"]):
                f.write(f"{y!r} {z!r}\n")
        out = st.run(["section", "--offsets", offsets, "--omega", repr(omega), "--density", "999.1",
                      "--irregular", "none"]).stdout
        rows = list(csv.DictReader(out.splitlines()))
        self.assertEqual(len(rows), 1)
        for k, v in stored.items():
            self.assertAlmostEqual(float(rows[0][k]), v, delta=1e-6 * max(abs(v), 1e-9) + 1e-12, msg=k)

    def test_one_and_two_threads_give_byte_identical_data(self):
        st.assert_same_data(self.one, self.two)

    def test_a_resume_with_a_changed_config_is_refused(self):
        changed = os.path.join(self.dir, "changed.toml")
        shutil.copy(self.config, changed)
        with open(changed, "a") as f:
            f.write("# a changed comment changes the hash\n")
        copy = os.path.join(self.dir, "copy.h5")
        shutil.copy(self.one, copy)
        p = st.run(["sweep", changed, "--out", copy, "--resume"], check=False)
        self.assertEqual(p.returncode, 3, p.stderr)
        self.assertIn("config", p.stderr)
        self.assertIn("--force", p.stderr)

    def test_a_resume_with_other_axes_is_refused_without_advising_force_and_with_it(self):
        changed = st.write_config(self.dir, ["wigley-1.toml", "series60-cb070.toml"], froude=(0.0, 0.25), steepness=(50.0,),
                                  frequency_count=32, name="other-axes.toml")
        copy = os.path.join(self.dir, "axes.h5")
        shutil.copy(self.one, copy)
        p = st.run(["sweep", changed, "--out", copy, "--resume"], check=False)
        self.assertEqual(p.returncode, 3, p.stderr)
        self.assertIn("the Froude numbers differ", p.stderr)
        self.assertIn("not even with --force", p.stderr)
        self.assertNotIn("--force resumes anyway", p.stderr)
        forced = st.run(["sweep", changed, "--out", copy, "--resume", "--force"], check=False)
        self.assertEqual(forced.returncode, 3, forced.stderr)
        self.assertIn("the Froude numbers differ", forced.stderr)

    def test_inspect_reports_every_condition_done(self):
        import json
        p = st.run(["inspect", self.one, "--json"])
        s = json.loads(p.stdout)
        self.assertEqual(s["conditions"], 2 * 3 * 2 * 1)
        self.assertEqual(s["done"], s["conditions"])
        self.assertEqual(s["pending"], 0)


class LoadsThroughTheStore(unittest.TestCase):
    def test_a_deck_with_loads_and_pressures_fills_them_in_the_store(self):
        import h5py
        folder = st.temp_dir("seasweep-loads-")
        try:
            store = os.path.join(folder, "barge.h5")
            st.run(["run", os.path.join(st.SOURCE, "configs", "decks", "box-barge.dck"), "--out", store, "--no-tables", "-q"])
            with h5py.File(store, "r") as f:
                self.assertTrue((f["done"][()] == 1).all())
                load, pressure = f["hulls/box-barge/sectional_load"][()], f["hulls/box-barge/pressure"][()]
                self.assertEqual(load.shape[4:], (19, 5, 2))
                self.assertTrue(np.isfinite(load).all() and np.isfinite(pressure).all())
                self.assertEqual(pressure.shape[4], f["hulls/box-barge/pressure_point_x"].shape[0])
        finally:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()
