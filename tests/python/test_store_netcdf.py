"""The store opens as netCDF-4: xarray (h5netcdf and netcdf4 engines) and ncdump read the root and
the hull groups with the named dimensions, and the numbers the C++ writer wrote.

Stores come from the store_fixture helper (tests/store_fixture), whose synthetic values are
1000 k + n + e / 1024 (tests/store_fixture/synthetic_store.hpp): n the condition id for motion
(k=1), load (k=2), pressure (k=3); e the flat element index within a condition's slab."""
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np
import xarray as xr

SOURCE = pathlib.Path(os.environ.get("SEASWEEP_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


def fixture_path():
    if os.environ.get("SEASWEEP_STORE_FIXTURE"):
        return os.environ["SEASWEEP_STORE_FIXTURE"]
    binary = os.environ.get("SEASWEEP_BINARY")
    if binary:
        candidate = pathlib.Path(binary).resolve().parents[2] / "tests" / "store_fixture" / "store_fixture"
        if candidate.exists():
            return str(candidate)
    raise RuntimeError("store_fixture not found: set SEASWEEP_STORE_FIXTURE or SEASWEEP_BINARY "
                       "(build the store_fixture target)")


FIXTURE = fixture_path()
HEADINGS, FROUDE, STEEPNESS, WAVELENGTHS = [180.0, 135.0, 90.0], [0.0, 0.2], [50.0, 100.0], [0.5, 1.0, 1.5, 2.0]
HULLS = ["wigley_I", "box barge"]
GROUPS = ["wigley_I", "box_barge"]
ENGINES = ["h5netcdf", "netcdf4"]


def run_fixture(*args):
    return subprocess.run([FIXTURE, *args], check=True, capture_output=True, text=True)


def expected_slab(kind, key, shape):
    n = int(np.prod(shape))
    return (1000.0 * kind + key + np.arange(n) / 1024.0).reshape(shape)


def condition_id(h, hd, fn, st):
    return ((h * len(HEADINGS) + hd) * len(FROUDE) + fn) * len(STEEPNESS) + st


class StoreOpensAsNetcdf(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="seasweep-store-py-")
        cls.whole = os.path.join(cls.tmp, "whole.h5")
        run_fixture("write", cls.whole)
        cls.partial = os.path.join(cls.tmp, "partial.h5")
        run_fixture("write", cls.partial, "--shard", "0/5")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def check_root(self, path, engine):
        with xr.open_dataset(path, engine=engine) as ds:
            self.assertEqual(ds["motion"].dims, ("hull", "heading", "froude_number", "wave_steepness",
                                                 "wavelength_ratio", "dof", "complex"))
            self.assertEqual(ds["encounter_frequency"].dims, ("hull", "heading", "froude_number", "wavelength_ratio"))
            self.assertEqual(ds["wave_frequency"].dims, ("hull", "wavelength_ratio"))
            self.assertEqual(ds["forward_speed"].dims, ("hull", "froude_number"))
            for name in ["roll_amplitude", "roll_iterations", "roll_converged", "status", "done", "message"]:
                self.assertEqual(ds[name].dims, ("hull", "heading", "froude_number", "wave_steepness"), name)
            self.assertEqual(list(ds["hull"].values), HULLS)
            self.assertEqual(list(ds["dof"].values), ["surge", "sway", "heave", "roll", "pitch", "yaw"])
            self.assertEqual(list(ds["complex"].values), ["re", "im"])
            np.testing.assert_array_equal(ds["heading"].values, HEADINGS)
            np.testing.assert_array_equal(ds["wavelength_ratio"].values, WAVELENGTHS)
            self.assertEqual(ds["heading"].attrs["units"], "degree")
            self.assertIn("long_name", ds["froude_number"].attrs)
            self.assertEqual(ds.attrs["Conventions"], "CF-1.8")
            self.assertEqual(ds.attrs["time_convention"], "x(t) = Re{X exp(i omega_e t)}")
            self.assertEqual(ds.attrs["phase_convention"],
                             "lag relative to the wave crest at the origin: X = |X| exp(-i lag)")
            self.assertEqual(ds.attrs["config_sha256"], "a" * 64)
            self.assertIn("\u03bb/H", ds.attrs["config"])  # UTF-8 config text survives
            self.assertEqual(ds["done"].dtype, np.uint8)
            self.assertEqual(ds["status"].dtype, np.int8)
            return ds.load()

    def test_root_opens_with_both_engines_and_holds_the_written_numbers(self):
        for engine in ENGINES:
            with self.subTest(engine=engine):
                ds = self.check_root(self.whole, engine)
                self.assertTrue((ds["done"].values == 1).all())
                for h in range(2):
                    for hd in range(3):
                        for fn in range(2):
                            for st in range(2):
                                cid = condition_id(h, hd, fn, st)
                                np.testing.assert_array_equal(ds["motion"].values[h, hd, fn, st],
                                                              expected_slab(1, cid, (4, 6, 2)))
                                self.assertEqual(ds["message"].values[h, hd, fn, st], f"condition {cid}")
                                self.assertEqual(ds["status"].values[h, hd, fn, st], [1, 2, -1][cid % 3])
                                self.assertEqual(ds["roll_iterations"].values[h, hd, fn, st], cid % 7)
                            triple = (h * 3 + hd) * 2 + fn
                            np.testing.assert_array_equal(ds["encounter_frequency"].values[h, hd, fn],
                                                          expected_slab(4, triple, (4,)))
                    np.testing.assert_array_equal(ds["wave_frequency"].values[h], expected_slab(5, h, (4,)))
                lpp = np.array([100.0, 110.0])[:, None]
                np.testing.assert_allclose(ds["forward_speed"].values, np.array(FROUDE)[None, :] * np.sqrt(9.80665 * lpp))

    def test_hull_groups_open_with_both_engines_and_named_dimensions(self):
        for engine in ENGINES:
            for h, group in enumerate(GROUPS):
                with self.subTest(engine=engine, group=group):
                    with xr.open_dataset(self.whole, engine=engine, group=f"hulls/{group}") as g:
                        self.assertEqual(g["sectional_load"].dims, ("heading", "froude_number", "wave_steepness",
                                                          "wavelength_ratio", "cut", "load_component", "complex"))
                        self.assertEqual(g["pressure"].dims, ("heading", "froude_number", "wave_steepness",
                                                              "wavelength_ratio", "pressure_point", "complex"))
                        self.assertEqual(g["station_x"].dims, ("station",))
                        self.assertEqual(g["cut_x"].dims, ("cut",))
                        self.assertEqual(list(g["load_component"].values), ["V2", "V3", "V4", "V5", "V6"])
                        self.assertEqual(g.attrs["hull_name"], HULLS[h])
                        self.assertEqual(g.attrs["Lpp"], 100.0 + 10 * h)
                        self.assertEqual(g.attrs["input_sha256"], "bc"[h] * 64)
                        load = g["sectional_load"].values
                        pressure = g["pressure"].values
                        for hd in range(3):
                            for fn in range(2):
                                for st in range(2):
                                    cid = condition_id(h, hd, fn, st)
                                    np.testing.assert_array_equal(load[hd, fn, st], expected_slab(2, cid, (4, 3, 5, 2)))
                                    np.testing.assert_array_equal(pressure[hd, fn, st], expected_slab(3, cid, (4, 4, 2)))

    def test_hull_groups_have_the_root_axes_as_coordinates_to_select_on(self):
        for engine in ENGINES:
            for h, group in enumerate(GROUPS):
                with self.subTest(engine=engine, group=group):
                    with xr.open_dataset(self.whole, engine=engine, group=f"hulls/{group}") as g:
                        np.testing.assert_array_equal(g["heading"].values, HEADINGS)
                        np.testing.assert_array_equal(g["froude_number"].values, FROUDE)
                        np.testing.assert_array_equal(g["wave_steepness"].values, STEEPNESS)
                        np.testing.assert_array_equal(g["wavelength_ratio"].values, WAVELENGTHS)
                        self.assertEqual(list(g["complex"].values), ["re", "im"])
                        self.assertEqual(g["heading"].attrs["units"], "degree")
                        v = g["sectional_load"].sel(heading=90, froude_number=0.2, wave_steepness=100,
                                                    wavelength_ratio=1.5, load_component="V5", complex="im")
                        cid = condition_id(h, 2, 1, 1)
                        self.assertEqual(v.dims, ("cut",))
                        np.testing.assert_array_equal(v.values, expected_slab(2, cid, (4, 3, 5, 2))[2, :, 3, 1])

    def test_point_variables_open_with_both_engines_and_a_hull_without_points_has_none(self):
        for engine in ENGINES:
            with self.subTest(engine=engine):
                with xr.open_dataset(self.whole, engine=engine, group="hulls/wigley_I") as g:
                    self.assertEqual(g["point_motion"].dims, ("heading", "froude_number", "wave_steepness",
                                                              "wavelength_ratio", "point", "point_component", "complex"))
                    self.assertEqual(g["relative_motion"].dims, ("heading", "froude_number", "wave_steepness",
                                                                 "wavelength_ratio", "point", "complex"))
                    self.assertEqual(list(g["point"].values), ["bridge", "bow keel"])
                    self.assertEqual(list(g["point_component"].values),
                                     [f"{a}_{q}" for q in ["displacement", "velocity", "acceleration"] for a in "xyz"])
                    self.assertEqual(list(g["point_roles"].values), ["motion", "motion relative"])
                    np.testing.assert_array_equal(g["point_x"].values, [-40.0, -49.5])
                    np.testing.assert_array_equal(g["point_z"].values, [12.0, -6.25])
                    self.assertEqual(g["point_x"].attrs["units"], "m")
                    self.assertTrue(g["relative_motion"].attrs["relative_motion_wave"].startswith("incident;"))
                    self.assertEqual(g["relative_motion"].attrs["units"], "m m-1")
                    self.assertIn("long_name", g["point_motion"].attrs)
                    for hd in range(3):
                        for fn in range(2):
                            for st in range(2):
                                cid = condition_id(0, hd, fn, st)
                                np.testing.assert_array_equal(g["point_motion"].values[hd, fn, st],
                                                              expected_slab(7, cid, (4, 2, 9, 2)))
                                np.testing.assert_array_equal(g["relative_motion"].values[hd, fn, st],
                                                              expected_slab(8, cid, (4, 2, 2)))
                with xr.open_dataset(self.whole, engine=engine, group="hulls/box_barge") as g:
                    for name in ["point_motion", "relative_motion", "point", "point_x", "point_roles"]:
                        self.assertNotIn(name, g.variables, name)
                    self.assertNotIn("point", g.dims)
                with xr.open_dataset(self.whole, engine=engine) as ds:
                    self.assertEqual(ds["added_resistance"].dims, ("hull", "heading", "froude_number", "wave_steepness",
                                                                   "wavelength_ratio"))
                    np.testing.assert_array_equal(ds["added_resistance"].values[1, 2, 1, 0],
                                                  expected_slab(9, condition_id(1, 2, 1, 0), (4,)))

    def test_a_partial_store_reads_nan_and_done_zero_where_not_committed(self):
        for engine in ENGINES:
            with self.subTest(engine=engine):
                ds = self.check_root(self.partial, engine)
                done = ds["done"].values.ravel()
                np.testing.assert_array_equal(done, [1 if i % 5 == 0 else 0 for i in range(24)])
                motion = ds["motion"].values.reshape(24, -1)
                self.assertTrue(np.isnan(motion[1]).all())
                self.assertFalse(np.isnan(motion[5]).any())
                self.assertEqual(ds["message"].values.ravel()[1], "")
                self.assertEqual(ds["status"].values.ravel()[1], 0)

    def test_ncdump_lists_the_file(self):
        ncdump = shutil.which("ncdump")
        self.assertIsNotNone(ncdump, "ncdump not found: install netcdf-bin (scripts/setup)")
        out = subprocess.run([ncdump, "-h", self.whole], check=True, capture_output=True, text=True).stdout
        for text in ["double motion(hull, heading, froude_number, wave_steepness, wavelength_ratio, dof, complex)",
                     "string hull(hull)", "ubyte done(hull, heading, froude_number, wave_steepness)",
                     "string message(hull, heading, froude_number, wave_steepness)",
                     "group: wigley_I", "group: box_barge",
                     "double sectional_load(heading, froude_number, wave_steepness, wavelength_ratio, cut, load_component, "
                     "complex)",
                     "double heading(heading)", ":schema_version = 2LL"]:
            self.assertIn(text, out)
        # Every hull group repeats the axes: two groups, the root, each with its own coordinate.
        self.assertEqual(out.count("double wavelength_ratio(wavelength_ratio)"), 3)
        for text in [
                     ":Conventions = \"CF-1.8\""]:
            self.assertIn(text, out)

    def test_h5py_sees_dimension_scales_chunks_and_compression(self):
        with h5py.File(self.whole, "r") as f:
            motion = f["motion"]
            self.assertEqual(motion.chunks, (1, 1, 1, 1, 4, 6, 2))
            self.assertEqual(motion.compression, "gzip")
            self.assertTrue(motion.shuffle)
            self.assertEqual([d.label or d[0].name for d in motion.dims][0], "/hull")
            self.assertTrue(h5py.h5ds.is_scale(f["heading"].id))
            self.assertTrue(h5py.h5ds.is_scale(f["hulls/box_barge/pressure_point"].id))
            load = f["hulls/wigley_I/sectional_load"]
            self.assertEqual(load.chunks, (1, 1, 1, 4, 3, 5, 2))
            self.assertEqual(load.dims[0][0].name, "/hulls/wigley_I/heading")  # the group's own copy of the axis
            self.assertEqual(load.dims[4][0].name, "/hulls/wigley_I/cut")
            self.assertEqual(f["done"].fillvalue, 0)
            np.testing.assert_array_equal(motion[1, 2, 1, 1], expected_slab(1, 23, (4, 6, 2)))

    def test_a_virtual_merge_master_reads_like_the_whole_store(self):
        shards = []
        for k in range(3):
            shards.append(os.path.join(self.tmp, f"shard{k}.h5"))
            run_fixture("write", shards[-1], "--shard", f"{k}/3")
        sub = os.path.join(self.tmp, "merged")
        os.makedirs(sub, exist_ok=True)
        master = os.path.join(sub, "master.h5")
        run_fixture("merge", master, "virtual", *shards)
        for engine in ENGINES:
            with self.subTest(engine=engine):
                with xr.open_dataset(master, engine=engine) as m, xr.open_dataset(self.whole, engine=engine) as w:
                    for name in ["motion", "encounter_frequency", "wave_frequency", "done", "status", "message"]:
                        np.testing.assert_array_equal(m[name].values, w[name].values)
                with xr.open_dataset(master, engine=engine, group="hulls/box_barge") as m, \
                        xr.open_dataset(self.whole, engine=engine, group="hulls/box_barge") as w:
                    np.testing.assert_array_equal(m["sectional_load"].values, w["sectional_load"].values)
                with xr.open_dataset(master, engine=engine, group="hulls/wigley_I") as m, \
                        xr.open_dataset(self.whole, engine=engine, group="hulls/wigley_I") as w:
                    for name in ["point_motion", "relative_motion", "point_x", "point_roles"]:
                        np.testing.assert_array_equal(m[name].values, w[name].values)
        with h5py.File(master, "r") as f:
            self.assertTrue(f["motion"].is_virtual)
        subprocess.run(["ncdump", "-h", master], check=True, capture_output=True)

    def test_the_reader_example_script_runs(self):
        script = SOURCE / "scripts" / "python" / "read_store.py"
        out = subprocess.run([sys.executable, str(script), self.whole, "--hull", "box barge"], check=True,
                             capture_output=True, text=True).stdout
        self.assertIn("24 conditions: 24 done", out)
        self.assertIn("heave", out)


if __name__ == "__main__":
    unittest.main()
