"""Every `§` citation in the code resolves to a heading of a document in the repository
(scripts/check_citations.py), and the check fails on each kind of bad citation."""
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import seasweep_testing as st  # noqa: E402

# The section sign written as an escape, so that this file's own sample citations are not checked.
S = "\u00a7"
CHECKER = os.path.join(st.SOURCE, "scripts", "check_citations.py")
THEORY = "# A page\n\n## 1. First\n\n### 1.1 Detail\n\n## 2. Second\n"


def check(root):
    return subprocess.run([sys.executable, CHECKER, root], capture_output=True, text=True)


class Repository(unittest.TestCase):
    def test_every_citation_of_the_repository_resolves(self):
        result = check(st.SOURCE)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)


class Faults(unittest.TestCase):
    """A tree with one good page and one source line per case."""

    def tree(self, source_line, theory=THEORY):
        root = tempfile.mkdtemp()
        self.addCleanup(lambda: subprocess.run(["rm", "-rf", root]))
        os.makedirs(os.path.join(root, "docs", "theory"))
        os.makedirs(os.path.join(root, "engine"))
        with open(os.path.join(root, "docs", "theory", "page.md"), "w", encoding="utf-8") as f:
            f.write(theory)
        with open(os.path.join(root, "engine", "code.cpp"), "w", encoding="utf-8") as f:
            f.write(source_line + "\n")
        return root

    def assert_fails(self, source_line, expected, theory=THEORY):
        result = check(self.tree(source_line, theory))
        self.assertEqual(result.returncode, 1, result.stdout)
        self.assertIn(expected, result.stdout)

    def test_good_citations_pass(self):
        line = f"// (docs/theory/page.md {S}1, {S}1.1 and {S}2; docs/theory/page.md {S}1-2; FIPS 180-4 {S}5.1.1; STF70 eq. 27)"
        result = check(self.tree(line))
        self.assertEqual(result.returncode, 0, result.stdout)

    def test_a_section_that_does_not_exist_fails(self):
        self.assert_fails(f"// (docs/theory/page.md {S}3)", f"engine/code.cpp:1: `docs/theory/page.md {S}3`: docs/theory/page.md has no heading numbered 3")

    def test_the_far_end_of_a_range_must_exist_too(self):
        self.assert_fails(f"// (docs/theory/page.md {S}1-{S}4)", "has no heading numbered 4")

    def test_a_file_outside_the_repository_fails(self):
        self.assert_fails(f"// (../shared/theory/page.md {S}1)", "`../shared/theory/page.md` is not a file of the repository")

    def test_a_bare_file_name_fails(self):
        self.assert_fails(f"// (page.md {S}1)", "`page.md` is not a file of the repository")

    def test_a_section_without_a_document_fails(self):
        self.assert_fails(f"// as in {S}2 above", f"`{S}2` names no document")

    def test_a_section_named_by_its_title_fails(self):
        self.assert_fails(f"// (docs/theory/page.md {S}Second)", "cite a section by its number")

    def test_a_repeated_heading_number_fails(self):
        self.assert_fails(f"// (docs/theory/page.md {S}2)", f"docs/theory/page.md:9: heading {S}2 repeats the one on line 7",
                          theory=THEORY + "\n## 2. Again\n")


if __name__ == "__main__":
    unittest.main()
