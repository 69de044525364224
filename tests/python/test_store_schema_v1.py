"""A store of the previous layout (schema_version 1: the hull group's `load`, no coordinates in the
hull groups) stays readable for one version: inspect, table, export and the Python scripts read it,
a merge converts it into a schema_version 2 store with the same numbers, and a resume or a virtual
merge refuses it with a message naming the version.

tests/data/stores/schema-v1.h5 was written by seasweep 0.1.0 before the rename (its config is the
root attribute `config`; the hull is configs/hulls/box-barge.toml)."""
import csv
import io
import json
import os
import shutil
import sys
import unittest

import h5py
import numpy as np
import xarray as xr

import seasweep_testing as st

sys.path.insert(0, os.path.join(st.SOURCE, "scripts", "python"))
import irregular_sea  # noqa: E402
import seasweep_store  # noqa: E402

OLD = os.path.join(st.SOURCE, "tests", "data", "stores", "schema-v1.h5")
LOAD_COMPONENTS = ["V2", "V3", "V4", "V5", "V6"]


def old_load():
    with h5py.File(OLD, "r") as f:
        assert f.attrs["schema_version"] == 1
        return f["hulls/box-barge/load"][()]


class SchemaVersion1(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = st.temp_dir("seasweep-schema-v1-")
        cls.copy = os.path.join(cls.dir, "old.h5")
        shutil.copy(OLD, cls.copy)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_inspect_reads_it_and_reports_the_version(self):
        summary = json.loads(st.run(["inspect", self.copy, "--json"]).stdout)
        self.assertEqual(summary["schema_version"], 1)
        self.assertTrue(summary["loads"])
        st.run(["inspect", self.copy, "--verify"])

    def test_the_csv_export_gives_the_stored_loads(self):
        load = old_load()
        rows = [r for r in csv.DictReader(io.StringIO(st.run(["export", self.copy, "--format", "csv"]).stdout))
                if r["quantity"] == "load"]
        with h5py.File(OLD, "r") as f:
            headings, ratios = list(f["heading"][()]), list(f["wavelength_ratio"][()])
        self.assertEqual(len(rows), load[..., 0].size)
        for r in rows:
            v = load[headings.index(float(r["heading_deg"])), 0, 0, ratios.index(float(r["wavelength_ratio"])),
                     int(r["location"]) - 1, LOAD_COMPONENTS.index(r["component"])]
            self.assertEqual((float(r["real"]), float(r["imag"])), (v[0], v[1]), r)

    def test_table_prints_a_condition(self):
        out = st.run(["table", self.copy, "--heading", "180", "--froude", "0.1"]).stdout
        self.assertIn("box-barge: heading 180 deg, Fn 0.1", out)

    def test_the_python_readers_take_the_old_name(self):
        store = irregular_sea.Store(self.copy)
        load = store.hull("box-barge").load
        np.testing.assert_array_equal(load.sel(heading=90.0).values.real, old_load()[1, ..., 0])
        ds = seasweep_store.open_store(self.copy)["box-barge"]
        beam = old_load()[1, :, :, ::-1]  # heading 90; omega ascending is lambda/Lpp descending
        np.testing.assert_array_equal(ds["sectional_load"].sel(wave_direction=np.pi / 2).values,
                                      (beam[..., 0] - 1j * beam[..., 1]) * [-1, 1, -1, -1, 1])

    def test_a_merge_converts_it_into_the_new_layout_with_the_same_numbers(self):
        new = os.path.join(self.dir, "new.h5")
        st.run(["merge", self.copy, "--out", new])
        with h5py.File(new, "r") as f:
            self.assertEqual(f.attrs["schema_version"], 2)
            self.assertNotIn("load", f["hulls/box-barge"])
            np.testing.assert_array_equal(f["hulls/box-barge/sectional_load"][()], old_load())
            with h5py.File(OLD, "r") as o:
                np.testing.assert_array_equal(f["motion"][()], o["motion"][()])
                self.assertNotIn("added_resistance", o)
            # An output that version 1 never held stays without data (NaN) in the converted store.
            self.assertTrue(np.isnan(f["added_resistance"][()]).all())
        with xr.open_dataset(new, engine="h5netcdf", group="hulls/box-barge") as g:
            np.testing.assert_array_equal(g["sectional_load"].sel(heading=180).values, old_load()[0])

    def test_a_resume_and_a_virtual_merge_refuse_it_naming_the_version(self):
        config = os.path.join(self.dir, "v1.toml")
        with h5py.File(OLD, "r") as f:
            text = f.attrs["config"].decode()
        with open(config, "w") as out:
            out.write(text)
        shutil.copy(os.path.join(st.SOURCE, "configs", "hulls", "box-barge.toml"), self.dir)
        before = open(self.copy, "rb").read()
        p = st.run(["sweep", config, "--resume", "--out", self.copy], check=False)
        self.assertEqual(p.returncode, 3, p.stderr)
        self.assertIn("the store has schema_version 1 (written by seasweep 0.1.0)", p.stderr)
        self.assertIn("writes only schema_version 2", p.stderr)
        self.assertEqual(open(self.copy, "rb").read(), before, "a refused resume leaves the store as it was")
        p = st.run(["merge", self.copy, "--out", os.path.join(self.dir, "master.h5"), "--virtual"], check=False)
        self.assertEqual(p.returncode, 3, p.stderr)
        self.assertIn("has schema_version 1: a virtual master maps only shards of schema_version 2", p.stderr)


if __name__ == "__main__":
    unittest.main()
