"""The command blocks of README.md and doc/Howto_*.rst run as written, or in a short version
where a block is long (smaller specimens, fewer seeds and steps; the same commands and options
otherwise). Every block has an entry below: a block that the docs gain without one fails
here, so a new example is run before it is published."""
import os
import re
import subprocess

import pytest

from conftest import ROOT

FRONT = str(ROOT / "tools" / "rockdem")


def blocks():
    """(file, line, language, text) of every code block of README.md and the Howtos."""
    out = []
    lines = (ROOT / "README.md").read_text().splitlines()
    k = 0
    while k < len(lines):
        m = re.match(r"```(\w*)", lines[k])
        if m:
            j = k + 1
            while not lines[j].startswith("```"):
                j += 1
            out.append(("README.md", k + 1, m.group(1) or "block", "\n".join(lines[k + 1:j])))
            k = j
        k += 1
    for f in sorted((ROOT / "doc").glob("Howto_*.rst")):
        lines = f.read_text().splitlines()
        k = 0
        while k < len(lines):
            m = re.match(r"\.\. code-block::\s*(\S+)", lines[k].strip())
            if m:
                j = k + 1
                body = []
                while j < len(lines) and (not lines[j].strip() or lines[j].startswith("   ")):
                    body.append(lines[j][3:])
                    j += 1
                out.append((f"doc/{f.name}", k + 1, m.group(1), "\n".join(body).strip("\n")))
                k = j
            else:
                k += 1
    return out


def first(text):
    """A block's key: its first line without a trailing comment or line continuation (a
    comment line: its first 40 characters)."""
    line = text.strip().splitlines()[0].strip()
    if line.startswith("#"):
        return line[:40]
    return re.sub(r"\s+#.*$", "", line).rstrip("\\").strip()


def shell(cmd, cwd, timeout=900):
    """Run a bash command line in cwd with the front door on PATH as the docs write it."""
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    cmd = cmd.replace("tools/rockdem", FRONT)
    # the docs run from the repository's root; here in a folder of the test's own
    cmd = re.sub(r"(?<![\w/.])(inputs|examples)/", str(ROOT) + r"/\1/", cmd)
    r = subprocess.run(["bash", "-e", "-c", cmd], cwd=cwd, env=env, capture_output=True,
                       text=True, timeout=timeout)
    assert r.returncode == 0, f"`{cmd}` failed:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    return r


def joined(text):
    """The block's commands: continuation lines joined, comments and blank lines dropped."""
    text = re.sub(r"\s*\\\n\s*", " ", text)
    cmds = []
    for line in text.splitlines():
        line = re.sub(r"\s+#.*$", "", line).strip()
        if line and not line.startswith("#"):
            cmds.append(line)
    return cmds


def short(cmd, subs):
    for a, b in subs:
        cmd = cmd.replace(a, b)
    return cmd


# first line of a block -> what the test does with it
#   ("run", subs): each command, with the substitutions (the short version)
#   ("deck", name, subs[, False]): the LAMMPS deck, written to name (before any block runs)
#       and run by tools/rockdem lmp where it stands (False: a bash block runs it)
#   ("python", subs): the Python block, run with the interpreter of the tools
#   ("skip", why): not run here, and why
SMALL_SPEC = [("-var W 0.015 -var H 0.03", "-var W 0.0075 -var H 0.015")]
HANDLED = {
    "tools/rockdem demo": ("run", [("tools/rockdem demo",
                                    "tools/rockdem demo --width 0.0075 --height 0.015 "
                                    "--outdir demo"),
                                   ("tools/rockdem test", "true")]),
    "dimension 2": ("deck", "in.short", [("run 20000", "run 2000")]),
    "tools/rockdem build": ("run", []),
    "$ROCKDEM_LMP -in in.plate": ("run", [("$ROCKDEM_LMP", "tools/rockdem lmp")]),
    "# in.plate: a bonded 2D plate of 519 dis": (
        "deck", "in.plate", [], False),
    "import numpy as np": ("python", []),
    "read_restart    plate.restart": ("deck", "in.continue", []),
    "dimension       2": ("deck", "in.fromdata", []),
    'eval "$(tools/rockdem env)"': ("run", SMALL_SPEC + [
        ("-var sigma3 2e6", "-var sigma3 2e6 -var speed 0.2"),
        ("-var out braz", "-var out braz -var speed 0.2"),
        ("--width 0.0508 --jobs 2", "--width 0.0127 --sigmas 0.5 --jobs 1"),
        ("-var W 0.0508 -var sigma_n 1e6", "-var W 0.0127 -var sigma_n 1e6"),
        ("-var spec results/ds/specimen/specimen.restart ...",
         "-var spec results/ds_1MPa/specimen.restart -var W 0.0127 -var sigma_n 5e5 "
         "-var out results/ds_spec")]),
    "tools/rockdem calibrate --set sulfaset-clumped": ("run", [
        ("--seeds 1,2,3,4,5 --sigma3 0,2,3", "--seeds 1 --sigma3 0,2 --width 0.0075 "
                                             "--height 0.015 --speed 0.2")]),
    "tools/rockdem lmp -in inputs/beam.lmp -var set sulfaset-clumped -var L 0.1 -var h 0.022": (
        "run", [("-var L 0.1 -var h 0.022", "-var L 0.03 -var h 0.008 -var notch_h 1e-3 "
                                            "-var dsig 2e4"),
                ("--run --L 0.03 --h 0.008", "--run --L 0.03 --h 0.008 --dsig 2e4"),
                ("tools/rockdem bench beam", "true")]),
    "tools/rockdem lmp -in examples/labtests/in.ucs": ("run", []),
    "def read_local(path):": ("python", []),
    "variable xmid equal 0.5*(${xl0}+${xr0})": (
        "skip", "a piece of inputs/beam.lmp (its gauges), run by the beam blocks"),
    "compute dtop gtop displace/atom": ("skip", "a piece of inputs/beam.lmp"),
    "variable L0    equal $(xcm(gtop,y)-xcm(gbot,y))": (
        "skip", "a piece of inputs/beam.lmp"),
    "variable gap   equal f_top[4]-f_bot[4]": (
        "skip", "a piece of inputs/compression.lmp"),
}


def test_every_block_has_an_entry():
    missing = [(f, n, first(t)) for f, n, lang, t in blocks()
               if lang != "parsed-literal" and first(t) not in HANDLED]
    assert not missing, "docs blocks that no test runs: " + "; ".join(
        f"{f}:{n} {line!r}" for f, n, line in missing)


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    """One folder for all blocks, in the docs' order: later blocks use earlier outputs
    (in.plate's restart, the Brazilian's crack dump)."""
    return tmp_path_factory.mktemp("docs")


# the substitutions that matched a command, per entry: one that matches nothing would leave
# the full-size command to run (minutes instead of seconds), a test bug
MATCHED = {}


def _run_block(f, n, lang, text, work):
    kind = HANDLED[first(text)]
    if kind[0] == "skip":
        return
    if kind[0] == "deck":
        if len(kind) < 4 or kind[3]:
            shell(f"tools/rockdem lmp -in {kind[1]} -log log.{kind[1]}", work)
    elif kind[0] == "python":
        src = short(text, kind[1])
        if "read_local" in src:
            src += "\nprint(sum(len(v) for v in read_local('results/example-ucs/cracks.local')" \
                   ".values()))\n"
        r = subprocess.run(["/usr/bin/python3", "-c", src], cwd=work, capture_output=True,
                           text=True, timeout=120)
        assert r.returncode == 0, f"{f}:{n}: {r.stderr[-2000:]}"
    else:
        cmds = joined(text)
        MATCHED.setdefault(first(text), set()).update(
            a for a, _ in kind[1] if any(a in c for c in cmds))
        for cmd in cmds:
            shell(short(cmd, kind[1]), work)


def test_the_blocks_run(work):
    """Each block in the docs' order, README first (the plate of Howto_rockdem before the
    blocks that read its restart)."""
    order = blocks()
    # the outputs Howto's Python reader reads the crack dump local of the UCS example run
    # with a dump series
    HANDLED["tools/rockdem lmp -in examples/labtests/in.ucs"] = (
        "run", [("in.ucs", "in.ucs -var dumpevery 5000")])
    for f, n, lang, text in order:
        kind = HANDLED.get(first(text)) if lang != "parsed-literal" else None
        if kind and kind[0] == "deck":
            (work / kind[1]).write_text(short(text, kind[2]) + "\n")
    ran, later = 0, []
    for f, n, lang, text in order:
        if lang == "parsed-literal":
            continue
        if first(text) == "def read_local(path):":
            later.append((f, n, lang, text))    # it reads what the next block writes
            continue
        _run_block(f, n, lang, text, work)
        ran += 1
    for f, n, lang, text in later:
        _run_block(f, n, lang, text, work)
        ran += 1
    assert ran >= 12
    unused = {k: [a for a, _ in v[1] if a not in MATCHED.get(k, set())]
              for k, v in HANDLED.items() if v[0] == "run"}
    unused = {k: v for k, v in unused.items() if v}
    assert not unused, f"substitutions that match no command of their blocks: {unused}"
    # what the blocks promise is there
    for p in ("demo/report.md", "demo/demo.json", "plate.restart", "spec/specimen.restart",
              "braz/timeseries.txt", "bx2/timeseries.txt", "out/report.md",
              "results/beam/beam.md", "results/example-ucs/curve.png",
              "results/directshear/direct-shear.json"):
        assert (work / p).exists(), p
