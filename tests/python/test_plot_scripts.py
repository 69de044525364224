"""scripts/python/plot_rao.py, plot_loads.py and the polar plot of irregular_sea.py on real stores made
by the seasweep binary (a coarse Wigley I sweep without loads, the box barge deck with loads): the curves
they draw are the store's numbers (read here with h5py, independently of the scripts' xarray reader), they
write PNG files, and bad input exits with code 2 and a message, never a traceback."""
import contextlib
import io
import os
import shutil
import struct
import subprocess
import sys
import unittest

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seasweep_testing as st  # noqa: E402

SCRIPTS = os.path.join(st.SOURCE, "scripts", "python")
sys.path.insert(0, SCRIPTS)
import irregular_sea  # noqa: E402
import plot_loads  # noqa: E402
import plot_rao  # noqa: E402


def captured_figures(module):
    """Replaces `module.save_figure` so that each saved figure's curves are recorded before the original
    writes and closes it: a list with, per figure, per axes (in order), the (label, x, y) of each line
    that has a label (axvline markers have none)."""
    figures = []
    original = module.save_figure

    def save(fig, path, *args, **kw):
        figures.append([[(line.get_label(), np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float))
                         for line in ax.get_lines() if not line.get_label().startswith("_")] for ax in fig.axes])
        return original(fig, path, *args, **kw)

    return figures, save


@contextlib.contextmanager
def recording(module):
    figures, save = captured_figures(module)
    original = module.save_figure
    module.save_figure = save
    try:
        yield figures
    finally:
        module.save_figure = original


def axis_index(f, name, value):
    """The index of `value` on the store's axis `name` (exact: the scripts select stored values)."""
    values = f[name][()]
    if values.dtype.kind in "OS":
        values = np.array([v.decode() if isinstance(v, bytes) else v for v in values])
    hits = np.flatnonzero(values == value) if values.dtype.kind in "OUS" else np.flatnonzero(np.isclose(values, value))
    assert len(hits) == 1, (name, value, values)
    return int(hits[0])


# The plotted values are the stored doubles through abs/angle; only float rounding can differ.
PLOTTED = 1e-12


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

    def test_plot_rao_draws_the_stored_amplitude_and_phase_lag(self):
        dofs = ["sway", "heave", "roll"]
        with recording(plot_rao) as figures:
            code, err = in_process(plot_rao, self.motions, "--hull", "wigley-1", "--heading", "90", "--froude", "0.2",
                                   "--dof", *dofs, "--x", "omega", "--out", self.out("rao-omega.png"))
        self.assertEqual(code, 0, err)
        self.assert_png(self.out("rao-omega.png"))
        self.assertEqual(len(figures), 1)
        axes = figures[0]
        self.assertEqual(len(axes), 2 * len(dofs))  # amplitude and phase lag per dof
        with h5py.File(self.motions, "r") as f:
            h, hd, fn = axis_index(f, "hull", "wigley-1"), axis_index(f, "heading", 90.0), axis_index(f, "froude_number", 0.2)
            omega = f["wave_frequency"][h, :]
            for row, dof in enumerate(dofs):
                m = f["motion"][h, hd, fn, 0, :, axis_index(f, "dof", dof), :]
                z = m[:, 0] + 1j * m[:, 1]
                self.assertTrue(np.all(np.isfinite(z)), dof)
                for col, expected in ((0, np.abs(z)), (1, -np.degrees(np.angle(z)))):
                    with self.subTest(dof=dof, panel=("amplitude", "phase")[col]):
                        (label, x, y), = axes[2 * row + col]
                        self.assertEqual(label, "heading 90, Fn 0.2")
                        np.testing.assert_allclose(x, omega, rtol=PLOTTED)
                        np.testing.assert_allclose(y, expected, rtol=PLOTTED, atol=PLOTTED * np.max(np.abs(expected)))
        self.assertGreater(np.max(axes[2][0][2]), 0.5, "beam-sea heave tends to 1 in long waves")

    def test_plot_loads_writes_a_png(self):
        p = script("plot_loads.py", self.loads, "--hull", "box-barge", "--out", self.out("loads.png"))
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assert_png(self.out("loads.png"))

    def test_plot_loads_draws_the_stored_load_amplitudes_along_the_hull(self):
        components, headings, ratios = ["V3", "V5"], [180.0, 135.0], [1.0, 2.0]
        with recording(plot_loads) as figures:
            code, err = in_process(plot_loads, self.loads, "--hull", "box-barge", "--heading", "180", "135", "--ratio", "1",
                                   "2", "--component", *components, "--out", self.out("loads-v3-v5.png"))
        self.assertEqual(code, 0, err)
        self.assert_png(self.out("loads-v3-v5.png"))
        axes = figures[0]
        self.assertEqual(len(axes), len(components))
        with h5py.File(self.loads, "r") as f:
            g = f["hulls/box-barge"]
            x = g["cut_x"][()] / g.attrs["Lpp"]
            for ax, comp in zip(axes, components):
                self.assertEqual(len(ax), len(headings) * len(ratios), comp)
                lines = {label: (lx, ly) for label, lx, ly in ax}
                for hd in headings:
                    for r in ratios:
                        with self.subTest(component=comp, heading=hd, ratio=r):
                            v = g["sectional_load"][axis_index(f, "heading", hd), 0, 0, axis_index(f, "wavelength_ratio", r), :,
                                          axis_index(g, "load_component", comp), :]
                            expected = np.abs(v[:, 0] + 1j * v[:, 1])
                            lx, ly = lines[f"lambda/Lpp {r:g}, heading {hd:g}, Fn 0"]
                            np.testing.assert_allclose(lx, x, rtol=PLOTTED)
                            np.testing.assert_allclose(ly, expected, rtol=PLOTTED, atol=PLOTTED * np.max(expected))
                            self.assertGreater(np.max(ly), 0.0)

    def test_irregular_sea_plots_a_load_on_a_real_store(self):
        with recording(irregular_sea) as figures:
            code, err = in_process(irregular_sea, self.loads, "--hs", "3", "--tp", "8", "12", "--response", "V5", "heave",
                                   "--spreading", "1", "--out-plot", self.out("polar.png"))
        self.assertEqual(code, 0, err)
        self.assert_png(self.out("polar.png"))
        rows, _ = irregular_sea.significant_amplitudes(self.loads, [3.0], [8.0], responses=["V5"], headings=[180.0])
        self.assertEqual(rows[0]["unit"], "N m")
        self.assertGreater(rows[0]["significant_amplitude"], 0)
        # The polar curve of Tp 8 s holds, at each starboard heading mu (drawn at 180 - mu), the table's value.
        table, _ = irregular_sea.significant_amplitudes(self.loads, [3.0], [8.0], responses=["V5"], spreading=1.0)
        (polar,) = figures[0]
        (label, theta, radius), = [line for line in polar if "Tp 8 s" in line[0]]
        drawn = dict(zip(np.round(np.degrees(theta), 9) % 360, radius))
        self.assertGreater(len(table), 1)
        for row in table:
            with self.subTest(heading=row["heading_deg"]):
                self.assertAlmostEqual(drawn[round(180.0 - row["heading_deg"], 9) % 360], row["significant_amplitude"],
                                       delta=PLOTTED * row["significant_amplitude"])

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
