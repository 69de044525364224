#!/usr/bin/env python3
"""Checks that the code's citations of the project's documents resolve.

* Every `§n` in a source file of engine/, io/, apps/ or tests/ follows, on the same line, a document
  it belongs to: a Markdown path of the repository (`docs/theory/sea-loads.md §4`, `§4 and §6`,
  `§4-§6`, `§1-2`), whose file must exist and have a heading numbered n, or one of the external
  documents in EXTERNAL (`FIPS 180-4 §5.1.1`).
* Every Markdown file a comment names is a path from the repository root that exists
  (`docs/theory/hull.md`, not `hull.md` or `../shared/theory/...`).
* In the documents (README.md, docs/), every `§n` after a Markdown path on the same line names an
  existing heading of that file (the path from the root or from the document's folder).
* No file under docs/theory/ has two headings with the same number.

Usage: check_citations.py [ROOT]. Prints one line per fault, `file:line: what`, and exits 1 if there
is any (0 otherwise).
"""
import os
import re
import sys

SOURCE_DIRS = ("engine", "io", "apps", "tests")
SOURCE_SUFFIXES = (".hpp", ".cpp", ".h", ".py", ".sh", ".cmake", "CMakeLists.txt")
# Documents outside the repository that code may cite by section: the name must stand right before the §.
EXTERNAL = ("FIPS 180-4", "WAMIT manual")

MD_PATH = re.compile(r"[A-Za-z0-9_./-]*[A-Za-z0-9_-]\.md\b")
SECTION = re.compile(r"§\s?(\d+(?:\.\d+)*)(?:\s?[-–]\s?§?(\d+(?:\.\d+)*))?")
NAMED_SECTION = re.compile(r"§\s?[A-Za-z]\w*")
# `## 3.2 Title`, `## 3. Title`, `### §6 Title`.
HEADING = re.compile(r"^#{1,6}\s+§?(\d+(?:\.\d+)*)\.?(?=\s)")


def headings(path, cache={}):
    """The heading numbers of a Markdown file, each with the lines it stands on."""
    if path not in cache:
        numbers = {}
        in_code = False
        with open(path, encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                if line.startswith("```"):
                    in_code = not in_code
                    continue
                m = None if in_code else HEADING.match(line)
                if m:
                    numbers.setdefault(m.group(1), []).append(number)
        cache[path] = numbers
    return cache[path]


def comment_part(path, line):
    """The comment of a source line (approximate: from the first // or #), or '' if it has none."""
    marker = "#" if path.endswith((".py", ".sh", ".cmake", "CMakeLists.txt")) else "//"
    at = line.find(marker)
    return line[at:] if at >= 0 else ""


def check_line(root, rel, number, line, faults):
    def fault(what):
        faults.append(f"{rel}:{number}: {what}")

    for m in MD_PATH.finditer(comment_part(rel, line)):
        target = m.group(0)
        if not os.path.isfile(os.path.join(root, target)):
            fault(f"`{target}` is not a file of the repository (cite it by its path from the root, e.g. docs/theory/<file>.md)")
    for m in NAMED_SECTION.finditer(line):
        fault(f"`{m.group(0)}`: cite a section by its number (`§3.2`), not by its title")
    for m in SECTION.finditer(line):
        before = line[: m.start()]
        docs = list(MD_PATH.finditer(before))
        if any(before.rstrip().endswith(name) for name in EXTERNAL):
            continue
        if not docs:
            fault(f"`{m.group(0).strip()}` names no document: write `docs/theory/<file>.md §n` or the paper and equation")
            continue
        target = docs[-1].group(0)
        path = os.path.join(root, target)
        if not os.path.isfile(path):
            fault(f"`{target} {m.group(0).strip()}`: no such file")
            continue
        numbers = headings(path)
        for section in filter(None, m.groups()):
            if section not in numbers:
                fault(f"`{target} §{section}`: {target} has no heading numbered {section}")


def check_document_line(root, rel, number, line, faults):
    for m in SECTION.finditer(line):
        docs = list(MD_PATH.finditer(line[: m.start()]))
        if not docs:
            continue  # a section of a paper or manual, named in prose
        target = docs[-1].group(0)
        candidates = [os.path.join(root, target), os.path.join(root, os.path.dirname(rel), target)]
        path = next((c for c in candidates if os.path.isfile(c)), None)
        if path is None:
            faults.append(f"{rel}:{number}: `{target} {m.group(0).strip()}`: no such file")
            continue
        for section in filter(None, m.groups()):
            if section not in headings(path):
                faults.append(f"{rel}:{number}: `{target} §{section}`: {target} has no heading numbered {section}")


def check_documents(root, faults):
    paths = [p for p in [os.path.join(root, "README.md")] if os.path.isfile(p)]
    for directory, _, files in os.walk(os.path.join(root, "docs")):
        paths += [os.path.join(directory, name) for name in sorted(files) if name.endswith(".md")]
    for path in paths:
        rel = os.path.relpath(path, root)
        with open(path, encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                if "§" in line:
                    check_document_line(root, rel, number, line, faults)


def check_theory_headings(root, faults):
    theory = os.path.join(root, "docs", "theory")
    for name in sorted(os.listdir(theory)):
        if name.endswith(".md"):
            for section, lines in headings(os.path.join(theory, name)).items():
                if len(lines) > 1:
                    faults.append(f"docs/theory/{name}:{lines[1]}: heading §{section} repeats the one on line {lines[0]}")


def main(argv):
    root = os.path.abspath(argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(__file__), ".."))
    faults = []
    for top in SOURCE_DIRS:
        for directory, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if not name.endswith(SOURCE_SUFFIXES):
                    continue
                path = os.path.join(directory, name)
                rel = os.path.relpath(path, root)
                with open(path, encoding="utf-8", errors="replace") as f:
                    for number, line in enumerate(f, 1):
                        if "§" in line or ".md" in line:
                            check_line(root, rel, number, line, faults)
    check_documents(root, faults)
    check_theory_headings(root, faults)
    for f in faults:
        print(f)
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
