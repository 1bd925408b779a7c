#!/usr/bin/env python3
"""docs.paths: the repository files that README.md and docs/*.md name in code spans exist.

  check_paths.py SOURCE_DIR

A code span (outside fenced blocks) whose first word is a path under one of the tracked top
folders (viewer/, tests/, scripts/, shaders/, samples/, third_party_glue/, docs/, .ci/) must
name a file or folder of the tree. A bare source file name (`normal_direct.c`, `pbr.glsl`) must
be the name of some file of the tree: the pages name viewer/src files by name alone, so that
moving one between the stage folders leaves them right, and renaming one is caught here."""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mdtools  # noqa: E402
from check_links import documents  # noqa: E402

TOP = ("viewer", "tests", "scripts", "shaders", "samples", "third_party_glue", "docs", ".ci")
PATH = re.compile(r"^(?:%s)(?:/[\w.+-]*)*$" % "|".join(re.escape(t) for t in TOP))
BARE = re.compile(r"^[\w+-]+\.(?:c|h|cpp|hpp|glsl|vert|frag|cmake|py|sh)$")
SKIP_DIRS = {".git", "node_modules"}


def tree_names(root):
    names = set()
    for folder, dirs, files in os.walk(root):
        dirs[:] = [d for d in dirs if d not in SKIP_DIRS and not d.startswith("build")]
        names.update(files)
    return names


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = os.path.realpath(sys.argv[1])
    names = tree_names(root)
    problems = []
    checked = 0
    for document in documents(root):
        with open(os.path.join(root, document), encoding="utf-8") as handle:
            text = handle.read()
        for line, content in mdtools.code_spans(text):
            word = content.split()[0] if content.split() else ""
            word = word.rstrip(",;:")
            where = f"{document}:{line}"
            if PATH.match(word):
                checked += 1
                if not os.path.exists(os.path.join(root, word)):
                    problems.append(f"{where}: `{content}`: no {word} in the tree")
            elif BARE.match(word):
                checked += 1
                if word not in names:
                    problems.append(f"{where}: `{content}`: no file named {word} in the tree")
    for line in problems:
        print(line)
    print(f"docs.paths: {checked} paths named, {len(problems)} missing")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
