"""A condition whose roll iteration did not converge (status -4, docs/store-schema.md) never passes as
data: irregular_sea.py and plot_rao.py leave it out and say why, read_store.py marks it."""
import contextlib
import io
import json
import os
import shutil
import sys
import unittest

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seasweep_testing as st  # noqa: E402
from test_irregular_sea import write_store  # noqa: E402

SCRIPTS = os.path.join(st.SOURCE, "scripts", "python")
sys.path.insert(0, SCRIPTS)
import irregular_sea  # noqa: E402
import plot_rao  # noqa: E402
import read_store  # noqa: E402

MESSAGE = "roll iteration: did not converge in 50 evaluations"
# A centreplane point and one off it, each with both roles (docs/hull-format.md).
POINTS = """
[[points]]
name = "bow keel"
x_from_fp_m = 15.0
y_m = 0.0
z_m = -4.0
roles = ["motion", "relative"]

[[points]]
name = "bridge wing"
x_from_fp_m = 40.0
y_m = 8.0
z_m = 12.0
roles = ["motion", "relative"]
"""


class RollNotConverged(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = st.temp_dir("seasweep-roll-status-")
        cls.path = os.path.join(cls.dir, "roll.h5")
        # Heading 90 is committed as roll_not_converged: sway, roll, yaw NaN, heave kept.
        write_store(cls.path, np.geomspace(0.3, 3.0, 40), headings=(180.0, 90.0),
                    heave=lambda w, mu: np.ones_like(w), pitch=lambda w, mu: 0.5 * np.ones_like(w))
        with h5py.File(cls.path, "r+") as f:
            f.attrs["schema_version"] = np.int64(1)
            f.attrs["seasweep_version"] = np.bytes_(b"test")
            f.attrs["config_sha256"] = np.bytes_(b"0" * 64)
            f["status"][0, 1, 0, 0] = -4
            f["message"][0, 1, 0, 0] = MESSAGE
            motion = f["motion"][()]
            motion[0, 1, :, :, :, [1, 3, 5], :] = np.nan
            f["motion"][...] = motion

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_irregular_sea_leaves_it_out_with_the_message(self):
        rows, notes = irregular_sea.significant_amplitudes(self.path, [4.0], [10.0], responses=["heave", "roll"])
        self.assertEqual({r["heading_deg"] for r in rows}, {180.0})
        self.assertTrue(all(np.isfinite(r["significant_amplitude"]) for r in rows), rows)
        self.assertTrue(any("heading 90" in n and "roll iteration not converged" in n and MESSAGE in n for n in notes),
                        notes)

    def test_plot_rao_leaves_it_out_with_the_message(self):
        notes = plot_rao.plot(self.path, os.path.join(self.dir, "rao.png"), dofs=("heave", "roll"))
        self.assertTrue(os.path.isfile(os.path.join(self.dir, "rao.png")))
        self.assertEqual(len(notes), 1, notes)
        self.assertIn("heading 90", notes[0])
        self.assertIn("roll iteration not converged", notes[0])

    def test_plot_rao_refuses_a_selection_of_only_that_condition(self):
        with self.assertRaises(irregular_sea.InputError):
            plot_rao.plot(self.path, os.path.join(self.dir, "none.png"), headings=[90.0], dofs=("roll",))

    def test_read_store_marks_it(self):
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            read_store.summary(self.path)
            read_store.one_condition(self.path, "synthetic", 90.0, 0.0, 50.0)
        text = out.getvalue()
        self.assertIn("1 failed, 1 of them with the roll iteration not converged", text)
        self.assertIn("roll iteration not converged (sway, roll, yaw are NaN", text)
        self.assertIn(MESSAGE, text)


class FrigateCommandLine(unittest.TestCase):
    """The frigate of tests/data/frigate-150 with the old solver's 2 evaluations: `seasweep inspect`
    lists the condition with its message, the RAO-table export and irregular_sea.py leave it out."""

    @classmethod
    def setUpClass(cls):
        if not os.path.isfile(st.BINARY):
            raise RuntimeError(f"seasweep binary not found at {st.BINARY}: build it or set SEASWEEP_BINARY")
        cls.dir = st.temp_dir("seasweep-frigate-")
        data = os.path.join(st.SOURCE, "tests", "data", "frigate-150")
        shutil.copy(os.path.join(data, "frigate-150.toml"), cls.dir)
        with open(os.path.join(data, "frigate-issue12.toml")) as f:
            text = f.read()
        config = os.path.join(cls.dir, "frigate.toml")
        with open(config, "w") as f:
            f.write(text + "\n[numerics]\nfrequency_count = 16\nroll_max_iterations = 2\n" + POINTS)
        cls.store = os.path.join(cls.dir, "frigate.h5")
        cls.sweep = st.run(["sweep", config, "--out", cls.store, "--threads", "2", "-q"], check=False)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_the_sweep_counts_it_as_failed(self):
        self.assertNotEqual(self.sweep.returncode, 0, self.sweep.stderr)
        self.assertIn("did not converge in 2 evaluations", self.sweep.stderr)

    def test_inspect_lists_it_with_its_message(self):
        text = st.run(["inspect", self.store]).stdout
        self.assertIn("heading 120 deg, Fn 0.15, lambda/H 30: roll_not_converged: roll iteration: did not converge", text)
        listed = json.loads(st.run(["inspect", self.store, "--json"]).stdout)["failed_conditions"]
        self.assertEqual(len(listed), 1)
        self.assertEqual(listed[0]["status"], "roll_not_converged")
        self.assertIn("did not converge in 2 evaluations", listed[0]["message"])

    def test_the_store_has_nan_roll_and_finite_heave(self):
        with h5py.File(self.store, "r") as f:
            self.assertEqual(int(f["status"][0, 0, 0, 0]), -4)
            motion = f["motion"][0, 0, 0, 0]
        self.assertTrue(np.isnan(motion[:, [1, 3, 5], :]).all())
        self.assertTrue(np.isfinite(motion[:, [0, 2, 4], :]).all())

    def test_points_keep_what_needs_no_roll_and_added_resistance_is_kept(self):
        # Off the centreplane every component involves roll or yaw; on it only the y components do.
        with h5py.File(self.store, "r") as f:
            group = f["hulls"][list(f["hulls"].keys())[0]]
            self.assertEqual([n.decode() if isinstance(n, bytes) else n for n in group["point"][()]],
                             ["bow keel", "bridge wing"])
            points = group["point_motion"][0, 0, 0]      # wavelength, point, component, complex
            relative = group["relative_motion"][0, 0, 0]  # wavelength, point, complex
            added = f["added_resistance"][0, 0, 0, 0]
        y_components = [1, 4, 7]
        self.assertTrue(np.isnan(points[:, 0, y_components, :]).all())
        self.assertTrue(np.isfinite(points[:, 0, [0, 2, 3, 5, 6, 8], :]).all())
        self.assertTrue(np.isfinite(relative[:, 0, :]).all())
        self.assertTrue(np.isnan(points[:, 1]).all())
        self.assertTrue(np.isnan(relative[:, 1]).all())
        self.assertTrue(np.isfinite(added).all())

    def test_the_rao_table_export_refuses_it(self):
        p = st.run(["export", self.store, "--format", "rao-table", "--out", os.path.join(self.dir, "raos") + "/"], check=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("roll_not_converged", p.stderr)

    def test_irregular_sea_leaves_it_out(self):
        rows, notes = irregular_sea.significant_amplitudes(self.store, [4.0], [10.0], responses=["roll"])
        self.assertEqual(rows, [])
        self.assertTrue(any("roll iteration not converged" in n for n in notes), notes)


if __name__ == "__main__":
    unittest.main()
