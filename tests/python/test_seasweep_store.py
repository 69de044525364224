"""scripts/python/seasweep_store.py: open_store() gives each hull as an xarray dataset in Capytaine's
conventions, and its numbers are the store's raw values (h5py) converted as docs/post-processing.md
says: conjugated (exp(-i omega t)), turned to x forward / y port (signs), rotations per metre."""
import math
import os
import shutil
import sys
import unittest

import h5py
import numpy as np

import seasweep_testing as st

sys.path.insert(0, os.path.join(st.SOURCE, "scripts", "python"))
import seasweep_store  # noqa: E402

SIGN = np.array([-1, -1, 1, -1, -1, 1])  # surge, sway, roll, pitch turn with the axes
LOAD_SIGN = np.array([-1, 1, -1, -1, 1])  # V2, V4, V5 turn
# omega is recomputed from lambda/Lpp (deep water): equal to the store's to round-off.
ROUND_OFF = 1e-14


class OpenStore(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = st.temp_dir("seasweep-capytaine-")
        shutil.copy(os.path.join(st.SOURCE, "configs", "hulls", "box-barge.toml"), cls.dir)
        config = st.write_config(cls.dir, ["box-barge.toml"], headings=(180.0, 135.0, 90.0), froude=(0.0, 0.2),
                                 steepness=(50.0,), ratios="[0.5, 1.0, 2.0]", frequency_count=16)
        with open(config, "a") as f:
            f.write("\n[outputs]\nmotions = true\nloads = true\ncoefficients = true\n")
        cls.path = os.path.join(cls.dir, "sweep.h5")
        st.run(["sweep", config, "--out", cls.path, "-q"])
        cls.ds = seasweep_store.open_store(cls.path)["box-barge"]
        cls.f = h5py.File(cls.path, "r")
        cls.g = cls.f["hulls/box-barge"]
        # The dataset sorts omega ascending; the store's wavelength ratios ascend, so omega descends.
        cls.order = np.argsort(cls.f["wave_frequency"][0])

    @classmethod
    def tearDownClass(cls):
        cls.f.close()
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_the_coordinates_are_capytaines(self):
        ds, f = self.ds, self.f
        omega = f["wave_frequency"][0][self.order]
        np.testing.assert_allclose(ds["omega"].values, omega, rtol=ROUND_OFF)
        self.assertTrue(np.all(np.diff(ds["omega"].values) > 0))
        np.testing.assert_allclose(ds["period"].values, 2 * math.pi / omega, rtol=ROUND_OFF)
        np.testing.assert_allclose(ds["wavenumber"].values, f["wavenumber"][0][self.order], rtol=ROUND_OFF)
        # Head seas travel towards -x (x forward): pi; beam seas from starboard travel to port (+y): pi/2.
        np.testing.assert_allclose(ds["wave_direction"].values, [math.pi, 0.75 * math.pi, 0.5 * math.pi])
        self.assertEqual(ds["wave_direction"].attrs["units"], "rad")
        np.testing.assert_array_equal(ds["forward_speed"].values, f["forward_speed"][0])
        self.assertEqual(list(ds["radiating_dof"].values), ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"])
        omega_e = f["encounter_frequency"][0][:, :, self.order]
        np.testing.assert_allclose(ds["encounter_omega"].values, omega_e, rtol=1e-12)

    def test_variables_are_complex_and_equal_the_raw_values_converted(self):
        ds, f, g, o = self.ds, self.f, self.g, self.order
        motion = f["motion"][0][:, :, :, o]  # (heading, Fn, steepness, wavelength, dof, re/im)
        expected = (motion[..., 0] - 1j * motion[..., 1]) * SIGN
        expected[..., 3:] *= f["wavenumber"][0][o][:, None]
        self.assertEqual(ds["RAO"].dtype, np.complex128)
        np.testing.assert_allclose(ds["RAO"].values, expected, rtol=ROUND_OFF, atol=0)
        heave = ds["RAO"].sel(radiating_dof="Heave", wave_direction=math.pi, forward_speed=0.0, wave_steepness=50.0)
        raw = motion[0, 0, 0, :, 2]
        np.testing.assert_array_equal(np.angle(heave.values), -np.angle(raw[:, 0] + 1j * raw[:, 1]))

        load = g["sectional_load"][()][:, :, :, o]
        np.testing.assert_array_equal(ds["sectional_load"].values, (load[..., 0] - 1j * load[..., 1]) * LOAD_SIGN)
        np.testing.assert_array_equal(ds["cut_x"].values, -g["cut_x"][()])
        ex = g["excitation"][()][:, :, :, o]
        np.testing.assert_array_equal(ds["excitation_force"].values, (ex[..., 0] - 1j * ex[..., 1]) * SIGN)
        a = g["added_mass"][()][:, :, :, o]  # (..., dof = influenced, dof_j = radiating)
        np.testing.assert_array_equal(ds["added_mass"].sel(radiating_dof="Pitch", influenced_dof="Heave").values,
                                      -a[..., 2, 4])
        np.testing.assert_array_equal(ds["radiation_damping"].sel(radiating_dof="Heave", influenced_dof="Heave").values,
                                      g["damping"][()][:, :, :, o][..., 2, 2])
        np.testing.assert_array_equal(ds["done"].values, f["done"][0])


if __name__ == "__main__":
    unittest.main()
