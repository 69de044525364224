"""A sweep as a Slurm job array of shards plus a dependent merge job, submitted with
scripts/slurm/submit on a single-node cluster started on localhost for the test (issues #7, #15):
relative paths from another working directory, the section tables solved once by a first job and
read by every shard, shards with failed conditions (exit 1) merged with their failures listed, and a
task requeued before its time limit that resumes its shard. The merged store equals a single-process
run. If Slurm cannot start here, the test fails with the reason: it
never skips."""
import os
import re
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
FINISHED = ("COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY", "GONE")


class SlurmShards(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = st.temp_dir("seasweep-slurm-")
        cls.cluster = os.path.join(cls.dir, "cluster")
        p = subprocess.run([CLUSTER, "start", cls.cluster], capture_output=True, text=True)
        if p.returncode != 0:
            raise AssertionError("Slurm could not start on this machine:\n" + p.stderr + p.stdout)
        cls.env = dict(os.environ, SLURM_CONF=p.stdout.strip().splitlines()[-1], SEASWEEP_BIN=st.BINARY)
        cls.hulls = os.path.join(cls.dir, "hulls")
        os.makedirs(cls.hulls)
        st.make_hulls(cls.hulls, stations=13, offsets=7)
        # Too heavy for Soding's surge added mass (rho L^3 / M < 19.9): every condition of this hull
        # fails, so its shards end with exit 1.
        with open(os.path.join(cls.hulls, "wigley-1.toml")) as f:
            text = f.read()
        text = re.sub(r'(?m)^name = "wigley-1"$', 'name = "wigley-heavy"', text)
        text = re.sub(r"(?m)^mass_kg = .*$", "mass_kg = 2000.0", text)
        with open(os.path.join(cls.hulls, "wigley-heavy.toml"), "w") as f:
            f.write(text)

    @classmethod
    def tearDownClass(cls):
        subprocess.run([CLUSTER, "stop", cls.cluster])
        shutil.rmtree(cls.dir, ignore_errors=True)

    def scontrol(self, *args):
        return subprocess.run(["scontrol", *args], capture_output=True, text=True, env=self.env)

    def job_field(self, job, name):
        p = self.scontrol("-o", "show", "job", job)
        for field in p.stdout.split():
            if field.startswith(name + "="):
                return field.split("=", 1)[1]
        return "GONE" if p.returncode != 0 else "UNKNOWN"

    def wait_for(self, job):
        deadline = time.monotonic() + TIMEOUT_S
        while time.monotonic() < deadline:
            state = self.job_field(job, "JobState")
            if state in FINISHED:
                return state
            # A requeued job is held for about two minutes; the test does not wait for that.
            if state == "PENDING" and self.job_field(job, "Reason") == "BeginTime":
                self.scontrol("update", f"JobId={job}", "StartTime=now")
            time.sleep(1.0)
        self.fail(f"job {job} still {state} after {TIMEOUT_S} s")

    @staticmethod
    def logs(out):
        text = ""
        for name in sorted(os.listdir(out)):
            if name.endswith(".log"):
                with open(os.path.join(out, name)) as f:
                    text += f"--- {name}\n{f.read()}"
        return text

    def test_shards_submitted_with_relative_paths_and_failed_conditions_are_merged_with_the_failures_listed(self):
        folder = os.path.join(self.dir, "relative")
        os.makedirs(folder)
        config = st.write_config(folder, ["../hulls/wigley-1.toml", "../hulls/wigley-heavy.toml"], frequency_count=12)
        single = os.path.join(folder, "single.h5")
        p = st.run(["sweep", config, "--out", single, "--threads", "2", "-q"], check=False)
        self.assertEqual(p.returncode, 1, p.stderr)

        # From another working directory, every path relative to it, the binary's too.
        cwd = os.path.join(self.dir, "elsewhere")
        os.makedirs(cwd)
        env = dict(self.env, SEASWEEP_BIN=os.path.relpath(st.BINARY, cwd))
        p = subprocess.run([SUBMIT, "--time", "20", "--mem", "1G", os.path.relpath(config, cwd), "3", "slurm-out"],
                           capture_output=True, text=True, env=env, cwd=cwd)
        self.assertEqual(p.returncode, 0, p.stderr)
        array_job, merge_job = p.stdout.split()
        self.assertEqual(self.job_field(array_job + "_1", "TimeLimit"), "00:20:00")
        state = self.wait_for(merge_job)
        out = os.path.join(cwd, "slurm-out")
        logs = self.logs(out)
        self.assertEqual(state, "COMPLETED", f"merge job {merge_job}; logs:\n{logs}")
        self.assertEqual(sorted(n for n in os.listdir(out) if n.startswith("shard-")),
                         [f"shard-{k}-of-3.{ext}" for k in (1, 2, 3) for ext in ("h5", "log")])
        self.assertFalse(os.path.exists(os.path.join(out, "slurm-out")))
        # One shared table per hull, written by the first job and read by every shard.
        self.assertEqual(sorted(os.listdir(os.path.join(out, "sections"))),
                         ["wigley-1.sections", "wigley-heavy.sections"], logs)
        self.assertIn("wigley-1: ", open(os.path.join(out, "sections.log")).read())
        with open(os.path.join(out, "merge.log")) as f:
            merge_log = f.read()
        # 3 headings x 2 Fn x 2 steepnesses per hull: the heavy hull's 12 conditions, across the shards.
        failed = sum(int(n) for n in re.findall(r"(?m)^  (\d+) x hull preparation: surge added mass", merge_log))
        self.assertEqual(failed, 3 * 2 * 2, merge_log)
        self.assertIn("shard 2/3: failed conditions", merge_log)
        st.assert_same_data(single, os.path.join(out, "merged.h5"))

    def test_a_task_stopped_before_its_time_limit_requeues_itself_and_resumes_its_shard(self):
        folder = os.path.join(self.dir, "requeue")
        os.makedirs(folder)
        # Long enough to be signalled while it runs: a fine 2-D grid makes each shard's section table
        # take several seconds on one core even with the fast close-fit solver.
        config = st.write_config(folder, ["../hulls/wigley-1.toml"], headings=(180.0, 150.0, 120.0, 90.0),
                                 ratios="{ start = 0.25, stop = 3.175, count = 80 }", frequency_count=240)
        single = os.path.join(folder, "single.h5")
        st.run(["sweep", config, "--out", single, "--threads", "2", "-q"])

        out = os.path.join(folder, "out")
        # Each shard solves its own tables here: they are what keeps the task running until the signal.
        p = subprocess.run([SUBMIT, "--no-share-sections", config, "2", out], capture_output=True, text=True,
                           env=self.env)
        self.assertEqual(p.returncode, 0, p.stderr)
        array_job, merge_job = p.stdout.split()
        task = array_job + "_1"
        store = os.path.join(out, "shard-1-of-2.h5")
        deadline = time.monotonic() + TIMEOUT_S
        while not os.path.exists(store) and time.monotonic() < deadline:
            time.sleep(0.2)
        time.sleep(2.0)
        # What --signal=B:USR1@S (scripts/slurm/submit --requeue-before) sends before the time limit.
        p = subprocess.run(["scancel", "--signal=USR1", "--batch", task], capture_output=True, text=True, env=self.env)
        self.assertEqual(p.returncode, 0, p.stderr)
        while self.job_field(task, "Restarts") in ("0", "UNKNOWN") and time.monotonic() < deadline:
            time.sleep(0.5)
        # Slurm holds a requeued job for about two minutes; the test does not wait for that.
        self.assertEqual(self.wait_for(task), "COMPLETED")
        # The merge job ran after the task's second run (waiting, requeued, if it started before).
        state = self.wait_for(merge_job)
        logs = self.logs(out)
        self.assertEqual(state, "COMPLETED", f"merge job {merge_job}; logs:\n{logs}")
        with open(os.path.join(out, "shard-1-of-2.log")) as f:
            log = f.read()
        self.assertIn("requeueing the task", log)
        self.assertIn("(run 2,", log)
        st.assert_same_data(single, os.path.join(out, "merged.h5"))


if __name__ == "__main__":
    unittest.main()
