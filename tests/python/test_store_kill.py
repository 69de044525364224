"""Never lose finished work: a writer killed with SIGKILL mid-sweep leaves a store that opens
without h5clear, in which every condition reported committed is done and holds its data, and
which a resumed writer completes. The store_fixture helper (tests/store_fixture) writes it."""
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

import h5py
import numpy as np
import xarray as xr

from test_store_netcdf import FIXTURE, expected_slab


class KilledWriter(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="seasweep-store-kill-")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_a_killed_writer_loses_nothing_it_committed(self):
        path = os.path.join(self.tmp, "killed.h5")
        proc = subprocess.Popen([FIXTURE, "write", path, "--delay-ms", "40"], stdout=subprocess.PIPE, text=True)
        committed = []
        deadline = time.time() + 60
        while len(committed) < 7 and time.time() < deadline:
            line = proc.stdout.readline()
            if not line:
                break
            committed.append(int(line.split()[1]))
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        proc.stdout.close()
        self.assertGreaterEqual(len(committed), 7, "the writer did not get far enough")
        with h5py.File(path, "r") as f:  # no h5clear needed
            done = f["done"][()].ravel()
            motion = f["motion"][()].reshape(24, 4, 6, 2)
        for cid in committed:
            self.assertEqual(done[cid], 1, cid)
        for cid in np.flatnonzero(done):
            np.testing.assert_array_equal(motion[cid], expected_slab(1, int(cid), (4, 6, 2)))
        with xr.open_dataset(path, engine="netcdf4") as ds:
            self.assertEqual(int(ds["done"].sum()), int(done.sum()))
        verify = subprocess.run([FIXTURE, "verify", path], capture_output=True, text=True)
        self.assertEqual(verify.returncode, 0, verify.stdout + verify.stderr)
        resumed = subprocess.run([FIXTURE, "resume", path], capture_output=True, text=True)
        self.assertEqual(resumed.returncode, 0, resumed.stdout + resumed.stderr)
        self.assertEqual(resumed.stdout.split(), ["resumed", str(24 - int(done.sum()))])
        verify = subprocess.run([FIXTURE, "verify", path], capture_output=True, text=True)
        self.assertEqual(verify.stdout.split(), ["done", "24", "bad", "0"])


    def test_a_store_open_in_another_writer_is_refused_as_locked(self):
        path = os.path.join(self.tmp, "locked.h5")
        subprocess.run([FIXTURE, "write", path, "--shard", "0/2"], check=True, capture_output=True)
        with h5py.File(path, "r+"):
            resumed = subprocess.run([FIXTURE, "resume", path], capture_output=True, text=True)
        self.assertNotEqual(resumed.returncode, 0)
        self.assertIn("locked by another process", resumed.stderr)
        self.assertIn("wait for it to finish", resumed.stderr)
        self.assertNotIn("delete it", resumed.stderr)


if __name__ == "__main__":
    unittest.main()
