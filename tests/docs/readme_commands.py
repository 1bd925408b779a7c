#!/usr/bin/env python3
"""docs.readme_commands: the README's command examples run as written.

  readme_commands.py SOURCE_DIR BUMPVIEW ASSETS_DIR WORK_DIR

Takes every line of the fenced sh blocks in the README's "Commands" section; each must be a
`build/bumpview ...` command (a `# comment` after it is dropped). They run in order in WORK_DIR
(emptied first), so that a later example may read what an earlier one wrote, with
`build/bumpview` replaced by BUMPVIEW, `../shared/assets` by ASSETS_DIR, and other relative
paths that name no file in WORK_DIR but one of the source tree (tests/golden/jobs.json) made
absolute. Each must exit 0 and leave every output it names (-o, --output, --summary, --diff,
--output-dir, > FILE) non-empty. Lines that open a window (`view`, or `bumpview FILE`) cannot
run headless and are skipped, saying so. Exit 77 (skipped) when the shared assets are missing."""
import os
import shlex
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mdtools  # noqa: E402

OUTPUT_OPTIONS = {"-o", "--output", "--summary", "--diff", "--output-dir"}
HEADLESS = {"shot", "batch", "diff", "encode", "inspect", "export"}
ASSETS = "../shared/assets"


def example_lines(readme):
    section = mdtools.section(readme, "Commands")
    if section is None:
        raise SystemExit("docs.readme_commands: README.md has no '## Commands' section")
    lines = []
    for info, _, block in mdtools.fenced_blocks(section):
        if info not in ("sh", "bash", "shell"):
            continue
        pending = ""
        for line in block:
            if line.rstrip().endswith("\\"):
                pending += line.rstrip()[:-1] + " "
                continue
            line = pending + line
            pending = ""
            words = shlex.split(line, comments=True)
            if words:
                lines.append((line.strip(), words))
    return lines


def main():
    if len(sys.argv) != 5:
        print(__doc__, file=sys.stderr)
        return 2
    root, bumpview, assets, work = (os.path.abspath(a) for a in sys.argv[1:])
    with open(os.path.join(root, "README.md"), encoding="utf-8") as handle:
        lines = example_lines(handle.read())
    if not lines:
        print("docs.readme_commands: no command examples in the README's Commands section")
        return 1
    bad = [text for text, words in lines if words[0] != "build/bumpview"]
    if bad:
        for text in bad:
            print(f"not a build/bumpview command (the test runs only those): {text}")
        return 1
    if any(w.startswith(ASSETS) for _, words in lines for w in words) and not os.path.isdir(assets):
        print(f"docs.readme_commands: skipped: the shared assets are missing ({assets})")
        return 77
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    failures = ran = skipped = 0
    for text, words in lines:
        command = words[1] if len(words) > 1 else ""
        if command == "view" or command.endswith((".gltf", ".glb")):
            print(f"skipped (opens a window, which this headless test cannot): {text}")
            skipped += 1
            continue
        if command not in HEADLESS:
            print(f"FAILED (not a command this test knows: {command!r}): {text}")
            failures += 1
            continue
        argv, outputs, stdout_path = [bumpview], [], None
        i = 1
        while i < len(words):
            word = words[i]
            if word == ">" and i + 1 < len(words):
                stdout_path = words[i + 1]
                outputs.append(stdout_path)
                i += 2
                continue
            if word.startswith(ASSETS):
                word = assets + word[len(ASSETS):]
            elif i > 1 and not word.startswith("-") and not os.path.isabs(word) \
                    and not os.path.exists(os.path.join(work, word)) \
                    and os.path.exists(os.path.join(root, word)) and words[i - 1] not in OUTPUT_OPTIONS:
                word = os.path.join(root, word)
            if words[i - 1] in OUTPUT_OPTIONS:
                outputs.append(word)
            argv.append(word)
            i += 1
        start = time.monotonic()
        stdout = open(os.path.join(work, stdout_path), "w") if stdout_path else subprocess.PIPE
        try:
            done = subprocess.run(argv, cwd=work, stdout=stdout, stderr=subprocess.PIPE, text=True,
                                  timeout=180, stdin=subprocess.DEVNULL)
        except subprocess.TimeoutExpired:
            print(f"FAILED (over 180 s): {text}")
            failures += 1
            continue
        finally:
            if stdout_path:
                stdout.close()
        ran += 1
        seconds = time.monotonic() - start
        problems = []
        if done.returncode != 0:
            problems.append(f"exit {done.returncode}")
        for output in outputs:
            path = os.path.join(work, output)
            if not os.path.exists(path):
                problems.append(f"no {output} written")
            elif os.path.isdir(path) and not os.listdir(path):
                problems.append(f"{output} is empty")
            elif os.path.isfile(path) and os.path.getsize(path) == 0:
                problems.append(f"{output} is empty")
        if problems:
            failures += 1
            print(f"FAILED ({', '.join(problems)}): {text}")
            print("  ran: " + " ".join(shlex.quote(a) for a in argv))
            for stream in (done.stdout, done.stderr):
                if stream:
                    print("  " + stream.rstrip().replace("\n", "\n  "))
        else:
            print(f"ok ({seconds:.1f} s, {', '.join(outputs) or 'no output file'}): {text}")
    print(f"docs.readme_commands: {len(lines)} examples, {ran} run, {failures} failed, "
          f"{skipped} skipped (view)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
