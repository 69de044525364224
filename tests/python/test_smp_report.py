"""`seasweep run FILE --report`: the classic SMP report through the binary (its content: the golden test,
tests/unit/report/smp_report_test.cpp)."""
import os
import shutil
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seasweep_testing as st  # noqa: E402

DECK = os.path.join(st.SOURCE, "tests", "golden", "wigley-feet.dck")


class SmpReportCommand(unittest.TestCase):
    def setUp(self):
        self.dir = st.temp_dir("seasweep-report-")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def test_the_report_file_equals_the_report_on_stdout_and_no_temporary_file_is_left(self):
        path = os.path.join(self.dir, "wigley.txt")
        p = st.run(["run", DECK, "--report", path, "-q", "--threads", "1"])
        self.assertIn("lambda/L", p.stdout, "the motion tables are still printed")
        with open(path) as f:
            report = f.read()
        self.assertEqual(os.listdir(self.dir), ["wigley.txt"])
        q = st.run(["run", DECK, "--report", "-", "-q", "--threads", "2"])
        self.assertEqual(q.stdout, report, "--report - prints the report alone, and the thread count does not change it")
        self.assertTrue(report.startswith("=" * 132 + "\n NSRDC SHIP-MOTION AND SEA-LOAD COMPUTER PROGRAM"))
        self.assertIn("     57   2       STOP\n", report)

    def test_a_report_into_a_missing_folder_is_refused_before_the_run(self):
        path = os.path.join(self.dir, "no", "such", "report.txt")
        p = st.run(["run", DECK, "--report", path], check=False)
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn(path, p.stderr)
        self.assertNotIn("conditions written", p.stderr)

    def test_a_toml_hull_gets_a_report_in_si_units(self):
        path = os.path.join(self.dir, "box.txt")
        st.run(["run", os.path.join(st.SOURCE, "configs", "hulls", "box-barge.toml"), "--report", path, "-q", "--no-tables"])
        with open(path) as f:
            report = f.read()
        self.assertIn("UNITS: LENGTH METERS, FORCE NEWTON, MOMENT N-M (SI: A TOML HULL)", report)
        self.assertEqual(report.count("WAVE-INDUCED LOADS AT CUT"), 3 * 3)


if __name__ == "__main__":
    unittest.main()
