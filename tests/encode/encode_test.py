#!/usr/bin/env python3
"""`bumpview encode` end to end: encode_test.py CASE BUMPVIEW WORK_DIR (standard library only).

Each case generates its own small normal maps (normal_maps.py), runs the command, and checks the
DDS files with the independent reader (dds_check.py), the --json figures, exit codes, messages
and that a failure leaves no file behind."""
import json
import os
import shutil
import subprocess
import sys

import dds_check
import normal_maps

FORMATS = ["rgb8", "rg8", "bc5", "bc5-driver", "oct8", "rgb16f"]
failures = []


def fail(message):
    failures.append(message)
    print("FAIL [%s]: %s" % (CASE, message), file=sys.stderr)


def run(*args):
    result = subprocess.run([BUMPVIEW, "encode"] + list(args), capture_output=True, text=True)
    return result.returncode, result.stdout, result.stderr


def encode_json(*args):
    code, out, err = run(*args, "--json")
    if code != 0:
        fail("bumpview encode %s: exit %d: %s" % (" ".join(args), code, err))
        return None
    try:
        return json.loads(out)
    except ValueError as error:
        fail("--json output is not JSON (%s): %s" % (error, out[:500]))
        return None


def make_maps():
    maps = {}
    for name, (w, h, c) in normal_maps.MAPS.items():
        path = os.path.abspath(name + ".png")
        maps[name] = (path, w, h, c, normal_maps.write_map(path, w, h, c))
    return maps


def leftovers():
    """Files a failed write may have left: temporaries beside the outputs."""
    return [f for f in os.listdir(".") if ".tmp-" in f]


def check_figures(figures, name):
    """What every format's figures must satisfy, whatever the map."""
    levels = figures["levels"]
    if not levels:
        fail("%s: no levels" % name)
        return
    for i, level in enumerate(levels):
        if not (0 <= level["mean_deg"] <= level["max_deg"] + 1e-9 and level["p99_deg"] <= level["max_deg"] + 1e-9):
            fail("%s level %d: mean %g, p99 %g, max %g out of order" % (name, i, level["mean_deg"], level["p99_deg"], level["max_deg"]))
    if sum(level["gpu_bytes"] for level in levels) != figures["gpu_bytes"]:
        fail("%s: the levels' GPU bytes do not add up to %d" % (name, figures["gpu_bytes"]))
    chain = figures["chain"]
    if chain["max_deg"] + 1e-9 < max(level["max_deg"] for level in levels):
        fail("%s: the chain's max %g is under a level's" % (name, chain["max_deg"]))


# ---- cases ----------------------------------------------------------------------------------------

def case_dds(fmt):
    """Every map in `fmt`: the file read back independently, its decode within the format's bound
    of the reference chain computed here, and the command's own figures agreeing with ours."""
    for name, (path, w, h, c, pixels) in make_maps().items():
        out = "%s.%s.dds" % (name, fmt)
        report = encode_json(path, "--format", fmt, "--output", out)
        if report is None:
            continue
        figures = report["formats"][0]
        check_figures(figures, "%s %s" % (name, fmt))
        if (report["width"], report["height"], report["channels"]) != (w, h, c):
            fail("%s: report says %dx%d, %d channels" % (name, report["width"], report["height"], report["channels"]))
        if figures["dds_bytes"] != os.path.getsize(out):
            fail("%s: dds_bytes %d, the file has %d" % (out, figures["dds_bytes"], os.path.getsize(out)))
        try:
            # Mesa's RGTC encoder (llvmpipe's, behind bc5-driver) chooses poor indices in blocks
            # that a level only partly covers: on the 3x5 map 8.4 degrees at level 0 and 17.7 at
            # its 1x2 level (an endpoint's own value decoded 39/255 off), where bumpview's encoder
            # stays under 2.5. What the driver does is measured here, not judged.
            bounds = (25.0, 25.0) if fmt == "bc5-driver" and (w % 4 or h % 4) else None
            problems, levels = dds_check.check(out, fmt, w, h, c, pixels, bounds)
        except dds_check.DdsError as error:
            fail(str(error))
            continue
        for problem in problems:
            fail("%s: %s" % (out, problem))
        if len(levels) != len(figures["levels"]):
            fail("%s: %d levels in the file, %d in the report" % (out, len(levels), len(figures["levels"])))
        # The command measures against its own chain, we against ours: the same figures.
        for (i, lw, lh, mean, worst, _), reported in zip(levels, figures["levels"]):
            if (lw, lh) != (reported["width"], reported["height"]) or abs(mean - reported["mean_deg"]) > 2e-3 \
                    or abs(worst - reported["max_deg"]) > 2e-3:
                fail("%s level %d: we measure %dx%d mean %.5f max %.5f, the command %dx%d mean %.5f max %.5f"
                     % (out, i, lw, lh, mean, worst, reported["width"], reported["height"],
                        reported["mean_deg"], reported["max_deg"]))


def case_gpu_check():
    """The GPU decodes the uncompressed formats as the CPU does (1e-3 degrees); for BC5 it may
    keep the palette in 8 bits (llvmpipe does, in fixed point), so it may stray as far as those
    models of a decoder do."""
    path, *_ = make_maps()["bumps64x48"]
    for fmt in FORMATS:
        out = "gpu.%s.dds" % fmt
        report = encode_json(path, "--format", fmt, "--output", out)
        if report is None:
            continue
        measured = report["formats"][0]["gpu_check_max_deg"]
        if measured is None:
            fail("%s: no GPU check figure" % fmt)
            continue
        if fmt.startswith("bc5"):
            allowed = dds_check.bc5_8_bit_deviation(out) + 1e-3
        else:
            allowed = 1e-3
        print("%-10s GPU decode within %.3g degrees of the CPU's (allowed %.3g)" % (fmt, measured, allowed))
        if not 0 <= measured <= allowed:
            fail("%s: the GPU decodes %.6f degrees from the CPU, more than %.6f" % (fmt, measured, allowed))


def case_json_order():
    """--format all: every format, errors in the order their precision gives."""
    path, *_ = make_maps()["bumps64x48"]
    report = encode_json(path, "--format", "all")
    if report is None:
        return
    by_name = {f["format"]: f for f in report["formats"]}
    if sorted(by_name) != sorted(FORMATS):
        fail("formats %s, expected %s" % (sorted(by_name), sorted(FORMATS)))
        return
    for name, figures in by_name.items():
        check_figures(figures, name)
    chain = {name: f["chain"] for name, f in by_name.items()}
    for name in FORMATS:
        if name != "rgb16f" and not chain["rgb16f"]["max_deg"] < chain[name]["max_deg"]:
            fail("rgb16f's chain max %g is not the smallest (%s: %g)" % (chain["rgb16f"]["max_deg"], name, chain[name]["max_deg"]))
        if name != "rgb16f" and not chain["rgb16f"]["mean_deg"] < chain[name]["mean_deg"]:
            fail("rgb16f's chain mean %g is not the smallest (%s: %g)" % (chain["rgb16f"]["mean_deg"], name, chain[name]["mean_deg"]))
    # BC5 is RG8 plus block compression; rgb8's level 0 is the source itself.
    for bc in ("bc5", "bc5-driver"):
        if not chain[bc]["mean_deg"] > chain["rg8"]["mean_deg"]:
            fail("%s's chain mean %g is under rg8's %g" % (bc, chain[bc]["mean_deg"], chain["rg8"]["mean_deg"]))
    if by_name["rgb8"]["levels"][0]["max_deg"] > 1e-3:
        fail("rgb8 level 0 is not the source: max %g" % by_name["rgb8"]["levels"][0]["max_deg"])
    bytes_of = {name: f["gpu_bytes"] for name, f in by_name.items()}
    if not (bytes_of["bc5"] == bytes_of["bc5-driver"] < bytes_of["rg8"] == bytes_of["oct8"] < bytes_of["rgb8"] < bytes_of["rgb16f"]):
        fail("GPU bytes out of order: %s" % bytes_of)
    if by_name["bc5"]["levels"][0]["gpu_bytes"] != 64 * 48:
        fail("bc5 level 0 is %d bytes, not one per texel" % by_name["bc5"]["levels"][0]["gpu_bytes"])


def case_table():
    path, *_ = make_maps()["bumps64x48"]
    code, out, err = run(path, "--format", "bc5", "--output", "t.dds")
    if code != 0:
        fail("exit %d: %s" % (code, err))
    for needle in ["64x48, 3 channels, 7 mip levels", "written to t.dds", "    0      64x48", "    6        1x1",
                   "chain        all", "time (ms", "upload", "GPU check: the GPU's decode is within"]:
        if needle not in out:
            fail("the table lacks '%s':\n%s" % (needle, out))
    code, out, err = run(path, "--format", "all")
    if code != 0:
        fail("--format all: exit %d: %s" % (code, err))
    for fmt in FORMATS:
        if "\n%-10s " % fmt not in out:
            fail("--format all lacks a line for %s:\n%s" % (fmt, out))


def case_no_gpu():
    path, *_ = make_maps()["bumps64x48"]
    report = encode_json(path, "--format", "rg8", "--no-gpu", "--threads", "1")
    if report is not None:
        figures = report["formats"][0]
        if figures["gpu_check_max_deg"] is not None or figures["timings_ms"]["upload"] is not None:
            fail("--no-gpu still reports GPU figures: %s" % figures)
    code, _, err = run(path, "--format", "bc5-driver", "--no-gpu")
    if code != 2 or "needs the GPU" not in err:
        fail("bc5-driver --no-gpu: exit %d, %s" % (code, err))
    report = encode_json(path, "--format", "all", "--no-gpu")
    if report is not None and "bc5-driver" in [f["format"] for f in report["formats"]]:
        fail("--format all --no-gpu measured bc5-driver")


def case_grey_source():
    normal_maps.write_grey("height.png", 8, 8)
    code, out, err = run("height.png", "--format", "rg8", "--json")
    if code != 0:
        fail("exit %d: %s" % (code, err))
        return
    if not json.loads(out)["source"]["grey"] or "height map" not in err:
        fail("a grey map is not reported as a height map: %s / %s" % (out[:300], err))


def expect_failure(args, code, needles, no_file=None):
    got, out, err = run(*args)
    if got != code:
        fail("%s: exit %d, expected %d; stderr: %s" % (" ".join(args), got, code, err))
    for needle in needles:
        if needle not in err:
            fail("%s: stderr lacks '%s': %s" % (" ".join(args), needle, err))
    if err.count("\n") > 3:
        fail("%s: more than one message: %s" % (" ".join(args), err))
    if no_file and os.path.exists(no_file):
        fail("%s: %s was written" % (" ".join(args), no_file))
    if leftovers():
        fail("%s: temporaries left: %s" % (" ".join(args), leftovers()))


def case_missing_file():
    expect_failure(["nothing-here.png", "--format", "rg8", "-o", "a.dds"], 3, ["nothing-here.png"], "a.dds")


def case_not_an_image():
    with open("text.png", "w") as f:
        f.write("this is not a PNG\n")
    expect_failure(["text.png", "--format", "bc5", "-o", "a.dds"], 3, ["text.png", "cannot read image"], "a.dds")


def case_unknown_format():
    path, *_ = make_maps()["single1x1"]
    expect_failure([path, "--format", "dxt1", "-o", "a.dds"], 2, ["'dxt1' is not one of", "usage:"], "a.dds")
    expect_failure([path, "-o", "a.dds"], 2, ["--format F is required"], "a.dds")
    expect_failure([path, "--format", "all", "-o", "a.dds"], 2, ["takes no --output"], "a.dds")
    expect_failure([path, "--format", "rg8", "--threads", "-1"], 2, ["--threads"])
    expect_failure(["--format", "rg8"], 2, ["needs an input IMAGE"])


def case_unwritable_output():
    path, *_ = make_maps()["single1x1"]
    expect_failure([path, "--format", "rg8", "-o", "missing-dir/a.dds"], 4, ["missing-dir/a.dds: cannot write"])
    if os.path.exists("missing-dir"):
        fail("missing-dir was created")
    os.mkdir("adir")
    expect_failure([path, "--format", "rg8", "-o", "adir"], 4, ["adir: cannot write: it is a directory"])
    # A failed run leaves an existing output as it was.
    with open("keep.dds", "wb") as f:
        f.write(b"old")
    expect_failure(["nothing-here.png", "--format", "rg8", "-o", "keep.dds"], 3, ["nothing-here.png"])
    with open("keep.dds", "rb") as f:
        if f.read() != b"old":
            fail("a failed run changed keep.dds")


def case_help():
    code, out, _ = run("--help")
    if code != 0 or "--format F" not in out or "bc5-driver" not in out:
        fail("encode --help: exit %d: %s" % (code, out))


CASES = {"dds_" + f.replace("-", "_"): (lambda f=f: case_dds(f)) for f in FORMATS}
CASES.update({
    "gpu_check": case_gpu_check, "json_order": case_json_order, "table": case_table,
    "no_gpu": case_no_gpu, "grey_source": case_grey_source, "missing_file": case_missing_file,
    "not_an_image": case_not_an_image, "unknown_format": case_unknown_format,
    "unwritable_output": case_unwritable_output, "help": case_help,
})

if __name__ == "__main__":
    if len(sys.argv) != 4 or sys.argv[1] not in CASES:
        print("usage: encode_test.py CASE BUMPVIEW WORK_DIR; cases: %s" % " ".join(CASES), file=sys.stderr)
        sys.exit(2)
    CASE, BUMPVIEW = sys.argv[1], os.path.abspath(sys.argv[2])
    work = os.path.join(sys.argv[3], CASE)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    os.chdir(work)
    CASES[CASE]()
    print("%s: %d failures" % (CASE, len(failures)))
    sys.exit(1 if failures else 0)
