"""fix rock/peak: the first largest sample on the multiples of N with its companions, the same
as numpy's argmax over the rows fix ave/time writes; the event (until) freezes it and keeps the
largest value since; restart, 1 and 2 ranks, newton on and off; bad input is a clear error."""

import numpy as np
import pytest

from rockdem_tools.decks import header, two_disks

# a record with several local maxima and a tie: s(t) = t sin(t / 37) + 0 at t = 0
RECORD = "variable s equal (step*sin(step/37.0))\nvariable c equal step*2\n"


def base(newton="on"):
    return header(newton=newton) + two_disks() + """
pair_style rock/contact
pair_coeff * * 1.4e9 2.5 0.5
fix nve all nve/sphere disc
fix 2d all enforce2d
timestep 1e-9
""" + RECORD


def expected(last, every=10, start=0, event=None):
    steps = np.arange(0, last + 1, every)
    steps = steps[steps >= start]
    s = steps * np.sin(steps / 37.0)
    if event is None:
        k = int(np.argmax(s))
        return s[k], 2 * steps[k], steps[k], steps.size, 0, 0.0
    k = 0
    for i in range(steps.size):
        if s[i] > s[k]:
            k = i
        elif event(s[i], s[k]):
            return s[k], 2 * steps[k], steps[k], steps.size, steps[i], float(np.max(s[i:]))
    return s[k], 2 * steps[k], steps[k], steps.size, 0, 0.0


def values(res, n=6):
    line = [l for l in res.stdout.splitlines() if l.startswith("PEAK ")][-1]
    return [float(v) for v in line.split()[1:1 + n]]


PRINT = 'print "PEAK $(f_pk[1]:%.17g) $(f_pk[2]:%.17g) $(f_pk[3]) $(f_pk[4]) $(f_pk[5]) $(f_pk[6]:%.17g)"\n'


@pytest.mark.parametrize("newton,np_ranks", [("on", 1), ("off", 1), ("on", 2)])
def test_first_largest_sample_with_companions(lmp, newton, np_ranks):
    # three runs: each starts on the step the last ended on, which is not sampled twice
    deck = base(newton) + "fix pk all rock/peak 10 v_s v_c\nrun 333\nrun 400\nrun 267\n" + PRINT
    got = values(lmp(deck, np_ranks=np_ranks))
    pk, c, st, n, ev, after = expected(1000)
    assert got[0] == pytest.approx(pk, rel=1e-15)
    assert got[1:5] == [c, st, n, ev]


def test_start_skips_the_early_samples(lmp):
    got = values(lmp(base() + "fix pk all rock/peak 10 v_s v_c start 500\nrun 1000\n" + PRINT))
    pk, c, st, n, _, _ = expected(1000, start=500)
    assert got[0] == pytest.approx(pk, rel=1e-15) and got[2] == st and got[3] == n


def test_until_freezes_the_peak_and_keeps_the_largest_since(lmp):
    deck = base() + "variable ev equal \"v_s < -0.5*f_pk[1]\"\n" + \
        "fix pk all rock/peak 10 v_s v_c until v_ev\nrun 2000\n" + PRINT
    got = values(lmp(deck))
    pk, c, st, n, ev, after = expected(2000, event=lambda v, p: v < -0.5 * p)
    assert ev > 0, "the record has the event"
    assert got[0] == pytest.approx(pk, rel=1e-15) and got[1:5] == [c, st, n, ev]
    assert got[5] == pytest.approx(after, rel=1e-15)
    assert after > pk, "the record rises above the frozen peak after the event"


def test_restart_continues_the_peak(lmp):
    first = base() + "fix pk all rock/peak 10 v_s v_c until v_ev\n" + \
        "variable ev equal \"v_s < -0.5*f_pk[1]\"\nrun 700\nwrite_restart pk.restart\n"
    res = lmp(first)
    second = header() + "read_restart " + str(res.dir / "pk.restart") + "\n" + RECORD + """
pair_style rock/contact
pair_coeff * * 1.4e9 2.5 0.5
fix nve all nve/sphere disc
fix 2d all enforce2d
variable ev equal "v_s < -0.5*f_pk[1]"
fix pk all rock/peak 10 v_s v_c until v_ev
run 1300
""" + PRINT
    got = values(lmp(second, subdir="second"))
    whole = values(lmp(base() + "variable ev equal \"v_s < -0.5*f_pk[1]\"\n"
                       "fix pk all rock/peak 10 v_s v_c until v_ev\nrun 2000\n" + PRINT,
                       subdir="whole"))
    assert got == whole


def test_restart_with_other_companions_is_an_error(lmp):
    res = lmp(base() + "fix pk all rock/peak 10 v_s v_c\nrun 100\nwrite_restart pk.restart\n")
    bad = header() + "read_restart " + str(res.dir / "pk.restart") + "\n" + RECORD + \
        "fix pk all rock/peak 10 v_s\n"
    r = lmp(bad, subdir="bad", check=False)
    assert r.returncode != 0
    assert "Fix rock/peak pk: the restart holds a peak with 1 companion values, this fix has 0" \
        in r.error_message()


@pytest.mark.parametrize("args,text", [
    ("0 v_s", "N = 0 must be > 0"),
    ("10 c_x", "argument 'c_x' is neither v_NAME"),
    ("10 v_nothere", "variable nothere does not exist"),
    ("10 v_a", "variable a is not equal-style"),
    ("10 v_s start -1", "start = -1 must be >= 0"),
    ("10 v_s until s", "until s must be v_NAME"),
    ("10 start 5", "needs at least one v_NAME"),
    ("10 v_s snapshot 0 p.dump 'id x'", "snapshot K = 0 must be > 0"),
    ("10 v_s snapshot 20 p.dump ' '", "snapshot needs its columns"),
    ("10 v_s snapshot 20 p.dump", "Illegal fix rock/peak snapshot"),
])
def test_bad_input_is_a_clear_error(lmp, args, text):
    deck = base() + "variable a atom x\nfix pk all rock/peak " + args + "\nrun 10\n"
    r = lmp(deck, check=False)
    assert r.returncode != 0
    assert text in r.error_message(), r.error_message()


@pytest.mark.parametrize("k,np_ranks", [(100, 1), (35, 1), (35, 2)])
def test_snapshot_is_the_first_check_after_the_peak(lmp, tmp_path, k, np_ranks):
    """snapshot K: the dump file ends as the group on the first multiple of K at or after the
    peak's sample, written during one run (write_dump custom, sorted by ID); K need not be a
    multiple of N, and the samples stay on the multiples of N."""
    deck = base() + f"fix pk all rock/peak 10 v_s v_c snapshot {k} peak.dump \"id x y\"\nrun 400\n" + PRINT
    r = lmp(deck, np_ranks=np_ranks, subdir=f"k{k}")
    s, c, step, n, _, _ = expected(400)
    assert values(r)[:4] == pytest.approx([s, c, step, n], rel=1e-12)
    lines = (tmp_path / f"k{k}" / "peak.dump").read_text().splitlines()
    assert int(lines[3]) == 2    # both disks, gathered from every rank
    assert lines[0] == "ITEM: TIMESTEP" and int(lines[1]) == -(-int(step) // k) * k
    assert lines[lines.index("ITEM: ATOMS id x y") + 1].split()[0] == "1"
