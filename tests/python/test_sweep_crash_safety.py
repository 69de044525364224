"""Crash safety of a sweep (issue #7): SIGKILL at random moments, ten times in a row, resuming
after each, and SIGINT; the final store equals an uninterrupted run's bit for bit, and a resume
recomputes only the conditions whose done flag is 0."""
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time
import unittest

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seasweep_testing as st  # noqa: E402

KILLS = 10
SEED = 20261213


def done_count(path):
    if not os.path.exists(path):
        return None
    with h5py.File(path, "r") as f:
        return int(np.sum(f["done"][()]))


class CrashSafety(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = st.temp_dir("seasweep-crash-")
        st.make_hulls(cls.dir, stations=13, offsets=7)
        cls.config = st.write_config(cls.dir, ["wigley-1.toml", "wigley-3.toml", "wigley-4.toml"], frequency_count=12)
        cls.reference = os.path.join(cls.dir, "reference.h5")
        t0 = time.monotonic()
        st.run(["sweep", cls.config, "--out", cls.reference, "--threads", "2", "-q"])
        cls.duration = time.monotonic() - t0

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def start(self, store, resume):
        args = [st.BINARY, "sweep", self.config, "--out", store, "--threads", "2"] + (["--resume"] if resume else [])
        return subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)

    def finish(self, store, expected_done_before):
        p = st.run(["sweep", self.config, "--out", store, "--resume", "--threads", "2"])
        total = 3 * 3 * 2 * 2
        already = re.search(r"(\d+) conditions were already done", p.stderr)
        self.assertEqual(int(already.group(1)) if already else 0, expected_done_before, p.stderr)
        written = re.search(r"(\d+) conditions written", p.stderr)
        self.assertEqual(int(written.group(1)), total - expected_done_before, "a resume computes exactly the pending conditions")

    def test_repeated_sigkill_and_resume_give_the_uninterrupted_store(self):
        rng = random.Random(SEED)
        store = os.path.join(self.dir, "killed.h5")
        if os.path.exists(store):
            os.remove(store)
        for i in range(KILLS):
            before = done_count(store)
            p = self.start(store, resume=os.path.exists(store))
            time.sleep(rng.uniform(0.05, 1.2 * self.duration))
            p.send_signal(signal.SIGKILL)
            p.communicate()
            after = done_count(store)
            # The store stays readable after every kill, and finished work is never lost.
            if before is not None and after is not None:
                self.assertGreaterEqual(after, before, f"kill {i}: done flags went from {before} to {after}")
        self.finish(store, done_count(store) or 0)
        st.assert_same_data(self.reference, store)

    def test_sigint_finishes_the_work_in_flight_and_exits_130_with_resume_advice(self):
        store = os.path.join(self.dir, "interrupted.h5")
        # The signal must arrive while the sweep runs; the machine's load varies, so each attempt
        # that finished first tries earlier.
        delay = 0.5 * self.duration
        for attempt in range(8):
            if os.path.exists(store):
                os.remove(store)
            p = self.start(store, resume=False)
            time.sleep(delay)
            p.send_signal(signal.SIGINT)
            _, err = p.communicate()
            if p.returncode != 0:
                break
            delay *= 0.5
        self.assertEqual(p.returncode, 130, err)
        self.assertIn("--resume", err)
        done = done_count(store)
        self.assertIsNotNone(done)
        self.finish(store, done)
        st.assert_same_data(self.reference, store)


if __name__ == "__main__":
    unittest.main()
