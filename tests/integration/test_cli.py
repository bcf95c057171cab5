"""The one command line: `tools/rockdem --help` lists every subcommand (its own, every tool of
the Python package, every benchmark), and each of them, given an argument it does not know,
stops with a one-line error and a non-zero exit status, never a traceback."""
import re
import subprocess

import pytest

from conftest import ROOT

FRONT = ROOT / "tools" / "rockdem"
BAD = "--no-such-option"
OWN = ["build", "lmp", "test", "demo", "bench", "sweep", "env"]
BENCHES = sorted(p.stem for p in (ROOT / "bench").glob("*.py"))


def tool_subcommands():
    from rockdem_tools.__main__ import build_parser
    parser = build_parser()
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    return sorted(sub.choices)


def run(*args, cwd):
    return subprocess.run([str(FRONT), *args], cwd=cwd, capture_output=True, text=True,
                          timeout=300)


def test_help_lists_every_subcommand(tmp_path):
    r = run("--help", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    words = set(re.findall(r"[\w-]+", r.stdout))
    missing = [c for c in OWN + tool_subcommands() + BENCHES if c not in words]
    assert not missing, f"tools/rockdem --help does not list {missing}"


def test_front_door_reaches_every_tool_subcommand(tmp_path):
    # each tool subcommand answers -h through the front door (none is left unreachable)
    for cmd in tool_subcommands():
        r = run(cmd, "-h", cwd=tmp_path)
        assert r.returncode == 0 and "usage:" in r.stdout, (cmd, r.stderr)


def assert_one_line_error(r, what):
    out = r.stdout + r.stderr
    assert r.returncode != 0, f"{what}: exit status 0 with a bad argument"
    assert "Traceback" not in out, f"{what}: a traceback\n{out}"
    # one error line (argparse and pytest print a usage besides, which is not an error line)
    lines = [l for l in out.splitlines() if re.search(r"error:", l, re.I) and "usage:" not in l]
    assert len(lines) == 1, f"{what}: expected one error line, got\n{out}"


@pytest.mark.parametrize("cmd", [c for c in OWN if c != "bench"] + ["TOOLS"])
def test_bad_argument_is_a_one_line_error(cmd, tmp_path):
    cmds = tool_subcommands() if cmd == "TOOLS" else [cmd]
    for c in cmds:
        assert_one_line_error(run(c, BAD, cwd=tmp_path), c)


@pytest.mark.parametrize("name", BENCHES)
def test_bench_bad_argument_is_a_one_line_error(name, tmp_path):
    before = {p: p.stat().st_mtime for p in (ROOT / "bench" / "results").glob("*")}
    assert_one_line_error(run("bench", name, BAD, cwd=tmp_path), f"bench {name}")
    after = {p: p.stat().st_mtime for p in (ROOT / "bench" / "results").glob("*")}
    assert before == after, f"bench {name} wrote results although its argument was refused"


def test_unknown_subcommand_and_bench(tmp_path):
    r = run("no-such-command", cwd=tmp_path)
    assert r.returncode != 0 and "unknown command 'no-such-command'" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    r = run("bench", "no-such-bench", cwd=tmp_path)
    assert r.returncode != 0 and "no benchmark 'no-such-bench'" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
