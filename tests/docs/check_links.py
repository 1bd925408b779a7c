#!/usr/bin/env python3
"""docs.links: every relative link and anchor of README.md and docs/*.md resolves.

  check_links.py SOURCE_DIR     check the tree's documentation; exit 1 naming each broken link
  check_links.py --self-test    check a made-up tree with known broken links: exit 0 when
                                exactly those are found (the checker can fail)

A link's file must exist inside the repository (a folder will do); `#anchor`, alone or after a
Markdown file, must be a heading of that file by GitHub's slug rules (or an HTML anchor). Links
with a scheme (https:, mailto:) are not followed. Files named in tests/docs/pending_files.txt are
written on another branch: a link to one that is not here yet is reported, not failed."""
import os
import sys
import tempfile
from urllib.parse import unquote

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mdtools  # noqa: E402


def documents(root):
    files = ["README.md"]
    docs = os.path.join(root, "docs")
    if os.path.isdir(docs):
        files += sorted(os.path.join("docs", name) for name in os.listdir(docs) if name.endswith(".md"))
    return [f for f in files if os.path.isfile(os.path.join(root, f))]


def pending_files(root):
    path = os.path.join(root, "tests", "docs", "pending_files.txt")
    if not os.path.isfile(path):
        return set()
    with open(path, encoding="utf-8") as handle:
        return {line.split("#")[0].strip() for line in handle if line.split("#")[0].strip()}


def check(root):
    """(problems, notes, link count): problems and notes as 'file:line: text'."""
    root = os.path.realpath(root)
    pending = pending_files(root)
    anchor_cache = {}
    problems, notes = [], []
    count = 0

    def anchors_of(path):
        if path not in anchor_cache:
            with open(path, encoding="utf-8") as handle:
                anchor_cache[path] = mdtools.anchors(handle.read())
        return anchor_cache[path]

    for document in documents(root):
        source = os.path.join(root, document)
        with open(source, encoding="utf-8") as handle:
            text = handle.read()
        for line, destination in mdtools.links(text):
            count += 1
            where = f"{document}:{line}"
            if not destination:
                problems.append(f"{where}: empty link")
                continue
            if ":" in destination.split("/")[0].split("#")[0] or destination.startswith("//"):
                continue  # https:, mailto:, ...
            path_part, _, anchor = destination.partition("#")
            path_part = unquote(path_part)
            if path_part.startswith("/"):
                problems.append(f"{where}: '{destination}' is absolute; links must be relative")
                continue
            target = os.path.realpath(os.path.join(os.path.dirname(source), path_part)) if path_part else source
            relative = os.path.relpath(target, root)
            if relative == ".." or relative.startswith(".." + os.sep):
                problems.append(f"{where}: '{destination}' leaves the repository")
                continue
            if not os.path.exists(target):
                if relative in pending:
                    notes.append(f"{where}: '{destination}': {relative} is not here yet "
                                 f"(pending_files.txt: written on another branch)")
                else:
                    problems.append(f"{where}: '{destination}': no such file {relative}")
                continue
            if anchor:
                if os.path.isdir(target) or not target.endswith(".md"):
                    continue  # anchors into code (#L10) or folders are GitHub's business
                if unquote(anchor) not in anchors_of(target):
                    problems.append(f"{where}: '{destination}': {relative} has no heading "
                                    f"with the anchor #{anchor}")
    for name in sorted(pending):
        if os.path.exists(os.path.join(root, name)):
            notes.append(f"pending_files.txt: {name} exists now and is checked; the entry can go")
    return problems, notes, count


def self_test():
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "docs"))
        os.makedirs(os.path.join(root, "tests", "docs"))
        with open(os.path.join(root, "tests", "docs", "pending_files.txt"), "w") as f:
            f.write("docs/later.md  # another branch\n")
        with open(os.path.join(root, "README.md"), "w") as f:
            f.write("# Top\n\n## Viewing: `bumpview view`\n\n## Repeated\n\n## Repeated\n\n"
                    "[ok](docs/a.md) [ok](docs/a.md#the-c-api) [ok](#viewing-bumpview-view)\n"
                    "[ok](#repeated-1) ![ok](docs/a.md) [ok](https://example.com/x#y)\n"
                    "[pending](docs/later.md)\n"
                    "`[not a link](nowhere.md)`\n"
                    "```sh\n[not a link](nowhere.md)\n# not a heading\n```\n"
                    "[bad file](docs/missing.md)\n"
                    "[bad anchor](#normal-map-storage-formats)\n"
                    "[bad anchor elsewhere](docs/a.md#time-to-screenshot)\n"
                    "[code heading](#not-a-heading)\n"
                    "[outside](../elsewhere.md)\n")
        with open(os.path.join(root, "docs", "a.md"), "w") as f:
            f.write("# The C API\n\n[back](../README.md#top) [bad](../README.md#repeated-2)\n")
        problems, notes, count = check(root)
        expected = [
            "README.md:17: 'docs/missing.md': no such file docs/missing.md",
            "README.md:18: '#normal-map-storage-formats': README.md has no heading with the anchor #normal-map-storage-formats",
            "README.md:19: 'docs/a.md#time-to-screenshot': docs/a.md has no heading with the anchor #time-to-screenshot",
            "README.md:20: '#not-a-heading': README.md has no heading with the anchor #not-a-heading",
            "README.md:21: '../elsewhere.md' leaves the repository",
            "docs/a.md:3: '../README.md#repeated-2': README.md has no heading with the anchor #repeated-2",
        ]
        ok = problems == expected and len(notes) == 1 and count == 14
        for line in problems:
            print("found:", line)
        for line in notes:
            print("note:", line)
        if not ok:
            print("self-test FAILED: expected exactly these problems:")
            for line in expected:
                print("  ", line)
            print(f"and one note and 14 links (got {len(notes)} and {count})")
            return 1
        print(f"self-test: the {len(expected)} broken links were found, and nothing else")
        return 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = sys.argv[1]
    problems, notes, count = check(root)
    for line in notes:
        print("note:", line)
    for line in problems:
        print(line)
    print(f"docs.links: {count} links in {len(documents(root))} files, {len(problems)} broken")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
