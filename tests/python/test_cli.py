"""The command line: every --help example runs, the --json outputs are valid JSON for hostile names,
hydrostatics --json keys, exit codes and messages."""
import json
import os
import shlex
import shutil
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seasweep_testing as st  # noqa: E402

SUBCOMMANDS = ["run", "sweep", "sections", "inspect", "section", "hydrostatics", "convert", "merge", "bench", "export", "plot", "plot body-plan", "operability"]
HYDROSTATICS_KEYS = {"volume", "displacement_mass", "lcb", "kb", "waterplane_area", "lcf", "bm_t", "bm_l", "gm_t", "gm_l",
                     "c33", "c35", "c55", "c44", "mass", "lcg", "zg", "origin_from_fp"}


# Dependencies first: `sweep` makes the quickstart store that `inspect` and `export` read.
RUN_ORDER = ["section", "hydrostatics", "convert", "plot", "plot body-plan", "run", "sections", "sweep", "inspect", "export", "operability", "merge",
             "bench"]
HOSTILE_NAMES = ['say "hi"', "back\\slash", "caf\u00e9 \u8239 \u00fc\u00df", "tab\there", "new\nline", "bell\u0007", "\u00e9\t\"\\"]
HOSTILE_PATH = "q\"uote b\\ack t\tab n\nl \u00e9\u8239"


def help_examples(sub):
    """The example command lines of `seasweep SUB --help`: the lines that start with '  seasweep '."""
    text = st.run(sub.split() + ["--help"]).stdout
    return [line.strip() for line in text.splitlines() if line.startswith("  seasweep ")]


class CommandLine(unittest.TestCase):
    def test_every_subcommand_has_help_with_an_example(self):
        for sub in SUBCOMMANDS:
            with self.subTest(sub=sub):
                self.assertTrue(help_examples(sub), sub)

    def test_every_help_example_runs_from_a_copy_of_the_repository_root(self):
        """Each example line of each --help, run as printed (a comment or a pipe into a pager dropped) in a
        scratch folder holding a copy of configs/. The files an example only names (a store, a shard, a
        user's offsets file) are made first, as the user would have them."""
        with tempfile.TemporaryDirectory() as d:
            shutil.copytree(os.path.join(st.SOURCE, "configs"), os.path.join(d, "configs"),
                            ignore=shutil.ignore_patterns("*.h5"))
            with open(os.path.join(d, "midship.txt"), "w") as f:  # the box the section footer describes
                f.write("1.0  0.0\n1.0 -1.0\n0.0 -1.0\n")
            st.write_config(d, [os.path.join(st.SOURCE, "configs", "hulls", "box-barge.toml")], headings=(180.0, 90.0),
                            froude=(0.0,), steepness=(50.0,), ratios="[0.5, 1.0, 2.0]", frequency_count=8,
                            store="big.h5", name="big.toml")
            for shard in ("1/3", "3/3"):
                st.run(["sweep", "big.toml", "--shard", shard, "--out", f"big.shard-{shard[0]}.h5", "-q"], cwd=d)
            ran = set()
            for sub in RUN_ORDER:
                for example in help_examples(sub):
                    if sub == "export" and not os.path.exists(os.path.join(d, "sweep.h5")):
                        shutil.copy(os.path.join(d, "configs", "sweeps", "quickstart.h5"), os.path.join(d, "sweep.h5"))
                    with self.subTest(example=example):
                        args = shlex.split(example.split(" | ")[0], comments=True)
                        self.assertEqual(args[0], "seasweep", example)
                        p = st.run(args[1:], check=False, cwd=d)
                        self.assertEqual(p.returncode, 0, f"{example}\n{p.stderr}")
                        ran.add(sub)
            self.assertEqual(ran, set(SUBCOMMANDS))

    def test_every_json_output_is_valid_json_for_hostile_names_and_paths(self):
        """hydrostatics --json and inspect --json with names and paths holding quotes, backslashes, tabs,
        newlines, other control characters and non-ASCII text: Python parses them and reads the same text back."""
        with open(os.path.join(st.SOURCE, "configs", "hulls", "box-barge.toml")) as f:
            barge = f.read()
        self.assertIn('name = "box-barge"', barge)
        with tempfile.TemporaryDirectory() as d:
            accepted = []
            for i, name in enumerate(HOSTILE_NAMES):
                with self.subTest(name=name):
                    hull = os.path.join(d, f"hull-{i}.toml")
                    with open(hull, "w", encoding="utf-8") as f:  # a TOML basic string takes JSON's escapes
                        f.write(barge.replace('name = "box-barge"', "name = " + json.dumps(name, ensure_ascii=False), 1))
                    p = st.run(["hydrostatics", hull, "--json"], check=False)
                    if p.returncode == 2 and any(ord(c) < 32 for c in name):
                        self.assertIn(hull, p.stderr)  # a reader may refuse control characters in a name
                        continue
                    self.assertEqual(p.returncode, 0, p.stderr)
                    self.assertEqual(json.loads(p.stdout)["name"], name)
                    accepted.append((name, hull))
            self.assertGreaterEqual(len(accepted), 3, "quotes, backslashes and non-ASCII are always accepted")
            folder = os.path.join(d, f"store {HOSTILE_PATH}")
            os.makedirs(folder)
            store = os.path.join(folder, "s.h5")
            config = st.write_config(d, [h for _, h in accepted], headings=(180.0,), froude=(0.0,), steepness=(50.0,),
                                     ratios="[0.5, 1.0, 2.0]", frequency_count=8)
            st.run(["sweep", config, "--out", store, "-q"])
            summary = json.loads(st.run(["inspect", store, "--json"]).stdout)
            self.assertEqual(summary["path"], store)
            self.assertEqual(summary["hulls"], [n for n, _ in accepted])

    def test_hydrostatics_json_has_the_documented_keys_in_si(self):
        p = st.run(["hydrostatics", os.path.join(st.SOURCE, "configs", "hulls", "box-barge.toml"), "--json"])
        h = json.loads(p.stdout)
        self.assertTrue(HYDROSTATICS_KEYS <= set(h), HYDROSTATICS_KEYS - set(h))
        self.assertAlmostEqual(h["volume"], 100.0 * 20.0 * 5.0, places=6)
        self.assertAlmostEqual(h["origin_from_fp"], 50.0, places=9)

    def test_a_deck_and_its_toml_give_the_same_hydrostatics(self):
        toml = json.loads(st.run(["hydrostatics", os.path.join(st.SOURCE, "configs", "hulls", "series60-cb070.toml"), "--json"]).stdout)
        deck = json.loads(st.run(["hydrostatics", os.path.join(st.SOURCE, "configs", "decks", "series60-cb070.dck"), "--json"]).stdout)
        for key in ("volume", "kb", "bm_t", "gm_l", "c55"):
            self.assertAlmostEqual(toml[key], deck[key], delta=1e-6 * abs(toml[key]))

    def test_run_stores_coefficients_for_a_deck_and_a_resume_without_the_flag_is_refused(self):
        with tempfile.TemporaryDirectory() as d:
            store = os.path.join(d, "barge.h5")
            deck = os.path.join(st.SOURCE, "configs", "decks", "box-barge.dck")
            st.run(["run", deck, "--out", store, "--coefficients", "--no-tables", "-q"])
            self.assertTrue(json.loads(st.run(["inspect", store, "--json"]).stdout)["coefficients"])
            st.run(["export", store, "--format", "wamit", "--out", d + "/"])
            self.assertTrue(os.path.getsize(os.path.join(d, "box-barge.1")) > 0)
            p = st.run(["run", deck, "--out", store, "--resume", "--no-tables", "-q"], check=False)
            self.assertEqual(p.returncode, 3, p.stderr)
            self.assertIn("refusing to resume", p.stderr)

    def test_bad_input_exits_2_with_the_file_and_line_first(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.dck")
            with open(bad, "w") as f:
                f.write("SEASWEEP\n     GOGO\nTITLE\nMETERSNEWTONN-M\n8         21    21     0\n")
            p = st.run(["hydrostatics", bad], check=False)
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertTrue(p.stderr.startswith(bad + ":5:"), p.stderr)
            self.assertIn("Data Card Set 5", p.stderr)

    def test_internal_errors_have_their_own_exit_code_in_the_documentation(self):
        """Exit code 4 (apps/seasweep/exit_codes.hpp; its mapping is unit-tested in tests/unit/apps) is documented
        with the others."""
        for doc in ("README.md", os.path.join("docs", "user-guide.md")):
            with open(os.path.join(st.SOURCE, doc)) as f:
                text = " ".join(f.read().split())
            self.assertIn("4 internal error", text, doc)

    def test_a_missing_store_exits_3(self):
        p = st.run(["inspect", "/nonexistent/store.h5"], check=False)
        self.assertEqual(p.returncode, 3, p.stderr)
        self.assertIn("/nonexistent/store.h5", p.stderr)


if __name__ == "__main__":
    unittest.main()
