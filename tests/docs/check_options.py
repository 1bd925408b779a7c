#!/usr/bin/env python3
"""docs.options: every command and option that `bumpview` names in its help is documented.

  check_options.py SOURCE_DIR BUMPVIEW

Reads `bumpview --help`, the usage that `bumpview` prints without arguments, and each command's
`--help` (or the usage it prints when it has none). Every command of the usage must have a
section in docs/commands.md (a heading naming `bumpview COMMAND`) and an example in the README's
Commands section; every --option in any of that text must appear in docs/commands.md."""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mdtools  # noqa: E402

OPTION = re.compile(r"(?<![\w-])(--[a-z][a-z0-9-]*)")
IGNORED = {"--help", "--version"}


def run(bumpview, *args):
    done = subprocess.run([bumpview, *args], capture_output=True, text=True, timeout=60,
                          stdin=subprocess.DEVNULL)
    return done.stdout + done.stderr


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    root, bumpview = sys.argv[1], sys.argv[2]
    usage = run(bumpview)
    commands = []
    for name in re.findall(r"^\s*(?:usage:)?\s*bumpview ([a-z]+)\b", usage, re.M):
        if name not in commands:
            commands.append(name)
    if not commands:
        print(f"docs.options: no commands found in the usage of {bumpview}:\n{usage}")
        return 1
    help_text = run(bumpview, "--help") + usage
    for name in commands:
        help_text += run(bumpview, name, "--help")
    with open(os.path.join(root, "docs", "commands.md"), encoding="utf-8") as handle:
        page = handle.read()
    with open(os.path.join(root, "README.md"), encoding="utf-8") as handle:
        readme_commands = mdtools.section(handle.read(), "Commands") or ""
    problems = []
    titles = [title for _, _, title in mdtools.headings(page)]
    for name in commands:
        if not any(re.search(rf"\bbumpview {name}\b", title) for title in titles):
            problems.append(f"docs/commands.md: no section for `bumpview {name}`")
        if not re.search(rf"^\s*build/bumpview {name}\b", readme_commands, re.M):
            problems.append(f"README.md, Commands: no example of `bumpview {name}`")
    options = sorted(set(OPTION.findall(help_text)) - IGNORED)
    for option in options:
        if not re.search(re.escape(option) + r"(?![a-z0-9-])", page):
            problems.append(f"docs/commands.md: {option} (in bumpview's help) is not documented")
    for line in problems:
        print(line)
    print(f"docs.options: {len(commands)} commands ({', '.join(commands)}), {len(options)} options, "
          f"{len(problems)} undocumented")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
