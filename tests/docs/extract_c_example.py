#!/usr/bin/env python3
"""Writes the first ```c block of the README's "The C API" section to OUT.c (for docs.api_example).

  extract_c_example.py README.md OUT.c"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mdtools  # noqa: E402


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(sys.argv[1], encoding="utf-8") as handle:
        section = mdtools.section(handle.read(), "The C API")
    blocks = [lines for info, _, lines in mdtools.fenced_blocks(section or "") if info == "c"]
    if not blocks:
        print(f"{sys.argv[1]}: no ```c block in a '## The C API' section", file=sys.stderr)
        return 1
    text = "/* Extracted from README.md, \"The C API\", by tests/docs/extract_c_example.py. */\n"
    text += "\n".join(blocks[0]) + "\n"
    old = None
    if os.path.exists(sys.argv[2]):
        with open(sys.argv[2], encoding="utf-8") as handle:
            old = handle.read()
    if old != text:
        with open(sys.argv[2], "w", encoding="utf-8") as handle:
            handle.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
