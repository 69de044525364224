"""scripts/python/plot_rao.py, plot_loads.py and the polar plot of irregular_sea.py on real stores made
by the seasweep binary (a coarse Wigley I sweep without loads, the box barge deck with loads): they write
PNG files, and bad input exits with code 2 and a message, never a traceback."""
import contextlib
import io
import os
import shutil
import struct
import subprocess
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seasweep_testing as st  # noqa: E402

SCRIPTS = os.path.join(st.SOURCE, "scripts", "python")
sys.path.insert(0, SCRIPTS)
import irregular_sea  # noqa: E402
import plot_loads  # noqa: E402
import plot_rao  # noqa: E402


def script(name, *args):
    return subprocess.run([sys.executable, os.path.join(SCRIPTS, name), *args], capture_output=True, text=True)


def in_process(module, *args):
    """main() in this process (each subprocess pays the numpy/xarray/matplotlib imports): (code, stderr)."""
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        code = module.main(list(args))
    return code, err.getvalue()


class PlotScripts(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if not os.path.isfile(st.BINARY):
            raise RuntimeError(f"seasweep binary not found at {st.BINARY}: build it or set SEASWEEP_BINARY")
        cls.dir = st.temp_dir("seasweep-plots-")
        st.make_hulls(cls.dir)
        config = st.write_config(cls.dir, ["wigley-1.toml"], headings=(180.0, 90.0), froude=(0.2,), steepness=(50.0,),
                                 ratios="{ start = 0.5, stop = 3.0, count = 6 }")
        cls.motions = os.path.join(cls.dir, "wigley.h5")
        st.run(["sweep", config, "--out", cls.motions, "--threads", "2", "-q"])
        cls.loads = os.path.join(cls.dir, "box-barge.h5")
        st.run(["run", os.path.join(st.SOURCE, "configs", "decks", "box-barge.dck"), "--out", cls.loads,
                "--no-tables", "--threads", "2", "-q"])

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def out(self, name):
        return os.path.join(self.dir, name)

    def assert_png(self, path):
        self.assertTrue(os.path.isfile(path), path)
        with open(path, "rb") as f:
            head = f.read(24)
        self.assertEqual(head[:8], b"\x89PNG\r\n\x1a\n", path)
        width, height = struct.unpack(">II", head[16:24])  # the IHDR chunk
        self.assertGreater(min(width, height), 200, path)
        self.assertGreater(os.path.getsize(path), 10000, path)

    def assert_bad_input(self, code, stderr, *texts):
        self.assertEqual(code, 2, stderr)
        self.assertIn("error:", stderr)
        self.assertNotIn("Traceback", stderr)
        for t in texts:
            self.assertIn(t, stderr)

    def test_plot_rao_writes_a_png(self):
        p = script("plot_rao.py", self.motions, "--out", self.out("rao.png"))
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assert_png(self.out("rao.png"))
        code, err = in_process(plot_rao, self.motions, "--hull", "wigley-1", "--heading", "90", "--froude", "0.2",
                               "--dof", "sway", "heave", "roll", "--x", "omega", "--out", self.out("rao-omega.png"))
        self.assertEqual(code, 0, err)
        self.assert_png(self.out("rao-omega.png"))

    def test_plot_loads_writes_a_png(self):
        p = script("plot_loads.py", self.loads, "--hull", "box-barge", "--out", self.out("loads.png"))
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assert_png(self.out("loads.png"))
        code, err = in_process(plot_loads, self.loads, "--hull", "box-barge", "--heading", "180", "135", "--ratio", "1", "2",
                               "--component", "V3", "V5", "--out", self.out("loads-v3-v5.png"))
        self.assertEqual(code, 0, err)
        self.assert_png(self.out("loads-v3-v5.png"))

    def test_irregular_sea_plots_a_load_on_a_real_store(self):
        code, err = in_process(irregular_sea, self.loads, "--hs", "3", "--tp", "8", "12", "--response", "V5", "heave",
                               "--spreading", "1", "--out-plot", self.out("polar.png"))
        self.assertEqual(code, 0, err)
        self.assert_png(self.out("polar.png"))
        rows, _ = irregular_sea.significant_amplitudes(self.loads, [3.0], [8.0], responses=["V5"], headings=[180.0])
        self.assertEqual(rows[0]["unit"], "N m")
        self.assertGreater(rows[0]["significant_amplitude"], 0)

    def test_a_store_without_loads_is_refused_with_the_store_named(self):
        p = script("plot_loads.py", self.motions, "--hull", "wigley-1", "--out", self.out("none.png"))
        self.assert_bad_input(p.returncode, p.stderr, self.motions, "no sectional loads")
        self.assertFalse(os.path.exists(self.out("none.png")))

    def test_bad_input_exits_2_with_a_message(self):
        missing = self.out("missing.h5")
        p = script("plot_rao.py", missing, "--out", self.out("x.png"))
        self.assert_bad_input(p.returncode, p.stderr, "missing.h5: no such file")
        png = self.out("bad.png")
        for module, store, args, texts in [
                (plot_loads, missing, [], ["missing.h5: no such file"]),
                (plot_rao, self.motions, ["--hull", "nope"], ["no hull 'nope'", "wigley-1"]),
                (plot_loads, self.loads, ["--hull", "nope"], ["no hull 'nope'", "box-barge"]),
                (plot_rao, self.motions, ["--dof", "heave", "bogus"], ["unknown dof 'bogus'"]),
                (plot_loads, self.loads, ["--component", "V1"], ["unknown load component 'V1'"]),
                (plot_rao, self.motions, ["--heading", "45"], ["heading 45 is not on the store's axis (180, 90)"]),
                (plot_loads, self.loads, ["--heading", "45"], ["heading 45 is not on the store's axis"]),
                (plot_rao, self.motions, ["--froude", "0.3"], ["Froude number 0.3 is not on the store's axis"]),
                (plot_loads, self.loads, ["--ratio", "1.25"], ["wavelength ratio 1.25 is not on the store's axis"]),
                (plot_rao, os.path.join(st.SOURCE, "README.md"), [], ["cannot open as a SeaSweep store"]),
                (plot_rao, self.motions, ["--x", "omega"], []),  # valid: a control for the loop
        ]:
            with self.subTest(module=module.__name__, args=args):
                code, err = in_process(module, store, *args, "--out", png)
                if texts:
                    self.assert_bad_input(code, err, *texts)
                else:
                    self.assertEqual(code, 0, err)
        code, err = in_process(plot_rao, self.motions, "--out", os.path.join(self.dir, "no", "such", "dir.png"))
        self.assert_bad_input(code, err, "cannot write")


if __name__ == "__main__":
    unittest.main()
