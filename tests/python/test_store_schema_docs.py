"""The Python examples of docs/store-schema.md and docs/post-processing.md run as written, on stores
of the sample hulls: `sweep.h5` (wigley-1 and box-barge, with coefficients) and `box-barge.h5`
(box-barge with loads), in the working directory the examples assume."""
import os
import re
import shutil
import subprocess
import sys
import unittest

import seasweep_testing as st

DOCS = ["store-schema.md", "post-processing.md"]


def python_blocks(doc):
    with open(os.path.join(st.SOURCE, "docs", doc)) as f:
        return re.findall(r"```python\n(.*?)```", f.read(), flags=re.S)


class DocumentedExamples(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = st.temp_dir("seasweep-schema-docs-")
        st.make_hulls(cls.dir)
        conditions = dict(headings=(180.0, 90.0), froude=(0.0, 0.2), steepness=(50.0,), ratios="[0.5, 1.0, 2.0]",
                          frequency_count=16)
        sweep = st.write_config(cls.dir, ["wigley-1.toml", "box-barge.toml"], store="sweep.h5", name="sweep.toml",
                                **conditions)
        barge = st.write_config(cls.dir, ["box-barge.toml"], store="box-barge.h5", name="box-barge-sweep.toml",
                                **conditions)
        with open(sweep, "a") as f:
            f.write("\n[outputs]\nmotions = true\ncoefficients = true\n")
        with open(barge, "a") as f:
            f.write("\n[outputs]\nmotions = true\nloads = true\n")
        for config in (sweep, barge):
            st.run(["sweep", config, "-q"])

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_every_python_block_runs(self):
        env = dict(os.environ, PYTHONPATH=os.path.join(st.SOURCE, "scripts", "python"))
        ran = 0
        for doc in DOCS:
            for i, code in enumerate(python_blocks(doc)):
                with self.subTest(doc=doc, block=i):
                    p = subprocess.run([sys.executable, "-c", code], cwd=self.dir, env=env, capture_output=True,
                                       text=True)
                    self.assertEqual(p.returncode, 0, f"{doc} block {i}:\n{code}\n{p.stderr}")
                    ran += 1
        self.assertGreaterEqual(ran, 2, "the examples were not found")


if __name__ == "__main__":
    unittest.main()
