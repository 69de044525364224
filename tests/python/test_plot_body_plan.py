"""seasweep plot body-plan: the SVG parses as XML, bad input exits 2 naming the file, no partial output."""
import os
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seasweep_testing as st  # noqa: E402

SVG = "{http://www.w3.org/2000/svg}"
WIGLEY = os.path.join(st.SOURCE, "configs", "hulls", "wigley-1.toml")


class PlotBodyPlan(unittest.TestCase):
    def test_wigley_body_plan_is_an_svg_with_a_group_per_station(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "tmp.svg")
            st.run(["plot", "body-plan", WIGLEY, "--out", out])
            root = ET.parse(out).getroot()
            self.assertEqual(root.tag, SVG + "svg")
            self.assertEqual(root.get("version"), "1.1")
            self.assertEqual(len(root.get("viewBox").split()), 4)
            stations = [g for g in root.iter(SVG + "g") if (g.get("class") or "").startswith("station ")]
            self.assertEqual(len(stations), 81)  # configs/hulls/wigley-1.toml
            self.assertEqual(sum(1 for g in stations if g.find(SVG + "polyline") is not None), 79)  # not the two ends
            self.assertEqual(sum(1 for g in stations if g.get("class") == "station fore"), 40)  # x < Lpp/2
            self.assertIn("Wigley I", "".join(root.find(SVG + "title").itertext()))
            self.assertEqual(os.listdir(d), ["tmp.svg"])  # no FILE.tmp left behind

    def test_a_missing_hull_exits_2_naming_the_file_and_keeps_the_old_output(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "plot.svg")
            with open(out, "w") as f:
                f.write("old")
            missing = os.path.join(d, "no-such-hull.toml")
            p = st.run(["plot", "body-plan", missing, "--out", out], check=False)
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn(missing, p.stderr)
            with open(out) as f:
                self.assertEqual(f.read(), "old")

    def test_an_unwritable_output_path_exits_2_naming_it_and_writes_nothing(self):
        with tempfile.TemporaryDirectory() as d:
            not_a_dir = os.path.join(d, "file")
            with open(not_a_dir, "w") as f:
                f.write("")
            targets = [os.path.join(d, "missing-dir", "plot.svg"), os.path.join(not_a_dir, "plot.svg")]
            if os.geteuid() != 0:  # root writes into read-only directories
                read_only = os.path.join(d, "read-only")
                os.mkdir(read_only, 0o555)
                targets.append(os.path.join(read_only, "plot.svg"))
            for out in targets:
                p = st.run(["plot", "body-plan", WIGLEY, "--out", out], check=False)
                self.assertEqual(p.returncode, 2, p.stderr)
                self.assertTrue(p.stderr.startswith(out + ": cannot create the file"), p.stderr)
                self.assertFalse(os.path.exists(out), out)
                self.assertFalse(os.path.exists(out + ".tmp"), out)
            self.assertEqual(sorted(os.listdir(d)), sorted(["file"] + (["read-only"] if os.geteuid() != 0 else [])))

    def test_plot_without_a_drawing_is_a_usage_error(self):
        p = st.run(["plot"], check=False)
        self.assertEqual(p.returncode, 2, p.stderr)


if __name__ == "__main__":
    unittest.main()
