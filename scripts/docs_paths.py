#!/usr/bin/python3
"""Checks that every path the docs name exists (README.md, models/README.md, docs/*.md: the
model, the analysis and every other doc).

A path is a Markdown link target (relative to the doc), or any token that starts with one of the
repository's folders (src/, tests/, render/, bench/, scripts/, models/, docs/, python/, assets/,
.ci/), taken from the repository root; a glob (`models/*.xml`) must match something. Outputs
(build/, out/) are not in the tree and are not checked. A bare file name in backquotes
(`delay_system.h`) must name a file somewhere in the tree.

    scripts/docs_paths.py              exit 1, listing doc:line: path, where one is missing
    scripts/docs_paths.py --self-test  show that a missing path fails the check (the twin)
"""

import argparse
import glob
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FOLDERS = "src|tests|render|bench|scripts|models|docs|python|assets|\\.ci"
TREE_PATH = re.compile(r"(?<![\w./-])(?<!--out )((?:\.\./)*(?:%s)/[\w./*+-]*)" % FOLDERS)
LINK = re.compile(r"\]\(([^)#\s]+)(?:#[^)]*)?\)")
# A placeholder in a synopsis (models/FILE), not a path.
PLACEHOLDER = re.compile(r"[A-Z_]+")
BARE_FILE = re.compile(r"`([\w-]+\.(?:h|cc|py|sh|xml|md))`")


def docs(root):
    names = ["README.md", "models/README.md"] + sorted(
        os.path.relpath(p, root) for p in glob.glob(os.path.join(root, "docs", "*.md")))
    return [n for n in names if os.path.exists(os.path.join(root, n))]


def file_names(root):
    names = set()
    for dirpath, dirnames, files in os.walk(root):
        dirnames[:] = [d for d in dirnames if not d.startswith((".git", "build", "out"))]
        names.update(files)
    return names


def exists(root, doc_dir, path, relative_to_doc):
    path = path.rstrip(".,:;")
    base = os.path.join(root, doc_dir) if relative_to_doc or path.startswith("../") else root
    full = os.path.normpath(os.path.join(base, path))
    return bool(glob.glob(full)) if "*" in path else os.path.exists(full)


def check_lines(root, doc, lines, known):
    """(doc, line number, path) of every path in `lines` of `doc` that does not exist."""
    doc_dir = os.path.dirname(doc)
    found = []
    for number, line in enumerate(lines, 1):
        links = set(LINK.findall(line))
        for target in links:
            if re.match(r"[a-z]+:", target):  # https:, mailto:
                continue
            if not exists(root, doc_dir, target, relative_to_doc=True):
                found.append((doc, number, target))
        for path in TREE_PATH.findall(line):
            last = path.rstrip("/.,:;").rsplit("/", 1)[-1]
            if path in links or path.rstrip(".,:;") in links or PLACEHOLDER.fullmatch(last):
                continue
            if not exists(root, doc_dir, path, relative_to_doc=False):
                found.append((doc, number, path))
        for name in BARE_FILE.findall(line):
            if name not in known:
                found.append((doc, number, name))
    return found


def missing(root):
    known = file_names(root)
    found = []
    for doc in docs(root):
        found += check_lines(root, doc, open(os.path.join(root, doc)).readlines(), known)
    return found


def self_test():
    """The twin: a doc line naming a file that is not there fails, and one naming files that are
    passes."""
    known = file_names(ROOT)
    for doc in ("README.md", "models/README.md", "docs/model.md", "docs/analysis.md"):
        if doc not in docs(ROOT):
            sys.exit(f"docs_paths: --self-test: {doc} is not among the checked docs")
    good = "See `src/fleet/model.h`, [the errata](docs/errata.md) and `delay_system.h`.\n"
    if check_lines(ROOT, "README.md", [good], known):
        sys.exit("docs_paths: --self-test: paths that exist failed the check")
    for stale in ("The loop lives in `src/simulation_loop_that_moved.cc`.\n",
                  "See [the loop](src/flight/no_such_stage.h).\n",
                  "Its test is `no_such_test.cc`.\n"):
        if not check_lines(ROOT, "README.md", [stale], known):
            sys.exit(f"docs_paths: --self-test: a missing path passed the check: {stale}")
    print("docs_paths: --self-test: a missing path is caught")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--self-test", action="store_true",
                        help="show that the check fails on a missing path")
    args = parser.parse_args()
    if args.self_test:
        self_test()
        return
    found = missing(ROOT)
    for doc, number, path in found:
        print(f"{doc}:{number}: {path}: no such file or folder")
    if found:
        sys.exit(f"docs_paths: {len(found)} paths the docs name do not exist")
    print(f"docs_paths: every path named in {len(docs(ROOT))} docs exists")


if __name__ == "__main__":
    main()
