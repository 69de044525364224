"""A sweep as a Slurm job array of 3 shards plus a dependent merge job, on a single-node cluster
started on localhost for the test (issue #7); the merged store equals a single-process run.
If Slurm cannot start here, the test fails with the reason: it never skips."""
import os
import shutil
import subprocess
import sys
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seasweep_testing as st  # noqa: E402

CLUSTER = os.path.join(st.SOURCE, "scripts", "slurm", "local-cluster")
SUBMIT = os.path.join(st.SOURCE, "scripts", "slurm", "submit")
TIMEOUT_S = 600


class SlurmShards(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = st.temp_dir("seasweep-slurm-")
        cls.cluster = os.path.join(cls.dir, "cluster")
        p = subprocess.run([CLUSTER, "start", cls.cluster], capture_output=True, text=True)
        if p.returncode != 0:
            raise AssertionError("Slurm could not start on this machine:\n" + p.stderr + p.stdout)
        cls.env = dict(os.environ, SLURM_CONF=p.stdout.strip().splitlines()[-1], SEASWEEP_BIN=st.BINARY)

    @classmethod
    def tearDownClass(cls):
        subprocess.run([CLUSTER, "stop", cls.cluster])
        shutil.rmtree(cls.dir, ignore_errors=True)

    def job_state(self, job):
        p = subprocess.run(["scontrol", "-o", "show", "job", job], capture_output=True, text=True, env=self.env)
        for field in p.stdout.split():
            if field.startswith("JobState="):
                return field.split("=", 1)[1]
        return "GONE" if p.returncode != 0 else "UNKNOWN"

    def test_three_shards_and_a_merge_job_equal_a_single_process_run(self):
        st.make_hulls(self.dir, stations=13, offsets=7)
        config = st.write_config(self.dir, ["wigley-1.toml", "wigley-3.toml"], frequency_count=12)
        single = os.path.join(self.dir, "single.h5")
        st.run(["sweep", config, "--out", single, "--threads", "2", "-q"])

        out = os.path.join(self.dir, "shards")
        p = subprocess.run([SUBMIT, config, "3", out], capture_output=True, text=True, env=self.env)
        self.assertEqual(p.returncode, 0, p.stderr)
        array_job, merge_job = p.stdout.split()
        deadline = time.monotonic() + TIMEOUT_S
        while time.monotonic() < deadline:
            state = self.job_state(merge_job)
            if state in ("COMPLETED", "GONE"):
                break
            if state in ("FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY"):
                break
            time.sleep(1.0)
        logs = ""
        for name in sorted(os.listdir(out)):
            if name.endswith(".log"):
                with open(os.path.join(out, name)) as f:
                    logs += f"--- {name}\n{f.read()}"
        merged = os.path.join(out, "merged.h5")
        self.assertTrue(os.path.exists(merged), f"merge job {merge_job} state {state}; logs:\n{logs}")
        self.assertEqual(sorted(n for n in os.listdir(out) if n.startswith("shard-")), ["shard-0.h5", "shard-1.h5", "shard-2.h5"])
        st.assert_same_data(single, merged)


if __name__ == "__main__":
    unittest.main()
