"""Shared section tables (docs/architecture.md "Shared section tables"): `seasweep sections CONFIG
--cache DIR` solves each hull's table once, and shards run with `--sections-cache DIR` give stores
byte-identical to shards that solve their own; a cache of another hull file or other numerics, a
damaged one or a missing one is refused with its reason, before any store is written."""
import os
import shutil
import unittest

import seasweep_testing as st


class SectionsCache(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = st.temp_dir("seasweep-sections-cache-")
        st.make_hulls(cls.dir, stations=13, offsets=7)
        cls.config = st.write_config(cls.dir, ["wigley-1.toml", "box-barge.toml"], headings=(180.0, 135.0, 90.0),
                                     froude=(0.0, 0.2), steepness=(50.0,), ratios="[0.5, 1.0, 1.5, 2.0]",
                                     frequency_count=12)
        cls.cache = os.path.join(cls.dir, "cache")
        cls.built = st.run(["sections", cls.config, "--cache", cls.cache, "--threads", "2"]).stdout

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def store(self, name):
        return os.path.join(self.dir, name)

    def test_one_file_per_hull_and_a_second_run_keeps_them(self):
        self.assertEqual(sorted(os.listdir(self.cache)), ["box-barge.sections", "wigley-1.sections"])
        self.assertIn("wigley-1: 132 cells (11 sections x 12 frequencies)", self.built)  # the 13 stations less the ends
        again = st.run(["sections", self.config, "--cache", self.cache]).stdout
        self.assertEqual(again.count("is up to date"), 2, again)

    def test_shards_reading_the_cache_equal_shards_solving_their_own_byte_for_byte(self):
        for k in (1, 2, 3):
            own, shared = self.store(f"own-{k}.h5"), self.store(f"shared-{k}.h5")
            st.run(["sweep", self.config, "--shard", f"{k}/3", "--out", own, "-q"])
            st.run(["sweep", self.config, "--shard", f"{k}/3", "--out", shared, "--sections-cache", self.cache, "-q"])
            st.assert_same_data(own, shared)
        whole = self.store("whole.h5")
        st.run(["sweep", self.config, "--out", whole, "-q"])
        merged = self.store("merged.h5")
        st.run(["merge", *[self.store(f"shared-{k}.h5") for k in (1, 2, 3)], "--out", merged])
        st.assert_same_data(whole, merged)

    def refused(self, config, cache, *expected):
        out = self.store("refused.h5")
        p = st.run(["sweep", config, "--out", out, "--sections-cache", cache, "-q"], check=False)
        self.assertEqual(p.returncode, 2, p.stderr)
        for text in expected:
            self.assertIn(text, p.stderr)
        self.assertFalse(os.path.exists(out), "a refused cache leaves no store")

    def test_other_numerics_or_another_hull_file_are_refused(self):
        with open(self.config) as f:
            text = f.read()
        numerics = os.path.join(self.dir, "numerics.toml")
        with open(numerics, "w") as f:
            f.write(text.replace("frequency_count = 12", "frequency_count = 14"))
        self.refused(numerics, self.cache, "wigley-1.sections: this section cache was built for hull 'wigley-1' with key",
                     "(the hull file, the [numerics] or the program version differ)",
                     "rebuild it with `seasweep sections CONFIG --cache DIR`")
        folder = os.path.join(self.dir, "changed")
        os.makedirs(folder)
        for name in ("wigley-1.toml", "box-barge.toml"):
            shutil.copy(os.path.join(self.dir, name), folder)
        with open(os.path.join(folder, "wigley-1.toml"), "a") as f:
            f.write("\n# the same hull, another file\n")
        changed = st.write_config(folder, ["wigley-1.toml", "box-barge.toml"], headings=(180.0, 135.0, 90.0),
                                  froude=(0.0, 0.2), steepness=(50.0,), ratios="[0.5, 1.0, 1.5, 2.0]", frequency_count=12)
        self.refused(changed, self.cache, "this section cache was built for hull 'wigley-1' with key")

    def test_a_missing_or_damaged_cache_is_refused(self):
        self.refused(self.config, os.path.join(self.dir, "nowhere"),
                     "no section cache for hull 'wigley-1'", "build it with `seasweep sections CONFIG --cache DIR` first")
        damaged = os.path.join(self.dir, "damaged")
        shutil.copytree(self.cache, damaged)
        path = os.path.join(damaged, "box-barge.sections")
        with open(path, "r+b") as f:
            f.seek(os.path.getsize(path) // 2)
            byte = f.read(1)
            f.seek(-1, os.SEEK_CUR)
            f.write(bytes([byte[0] ^ 0xFF]))
        self.refused(self.config, damaged, "box-barge.sections: the section cache is damaged")
        with open(path, "r+b") as f:
            f.truncate(os.path.getsize(path) - 8)
        self.refused(self.config, damaged, "box-barge.sections: the section cache is damaged")


if __name__ == "__main__":
    unittest.main()
