"""Visible progress for long runs: elapsed steps, rate and estimated time left.

A driver that streams LAMMPS output feeds each line to a ThermoStream (which parses thermo
rows and `RESULT key value` lines) and passes the step (and, when the end is not a fixed step
count, a fraction done from labtests.StopCriterion.fraction_done) to a Progress, which prints
at most one line every `interval` seconds:

    prog = Progress(total_steps=None, label="ucs seed 1")
    ts = ThermoStream()
    for line in proc.stdout:
        row = ts.feed(line)
        if row is not None:
            stop.update(row["v_ea"], row["v_sa"])
            prog.update(int(row["Step"]), fraction=stop.fraction_done(0.006))
    prog.finish()
"""
import math
import sys
import time

from .io import result_line


def format_duration(seconds):
    """'42 s', '3 min 05 s', '1 h 02 min'; '?' for None/inf/nan."""
    if seconds is None or not math.isfinite(seconds):
        return "?"
    seconds = max(0.0, float(seconds))
    if seconds < 60:
        return f"{seconds:.0f} s"
    m, s = divmod(int(round(seconds)), 60)
    if m < 60:
        return f"{m} min {s:02d} s"
    h, m = divmod(m, 60)
    return f"{h} h {m:02d} min"


class Progress:
    """Progress of a run by step count.

    total_steps: the step at which the run ends, if known (ETA from the step rate); else
    update() takes `fraction` (0..1, e.g. strain / expected final strain) and the ETA is
    elapsed x (1 - f) / f. `clock` is injectable for tests. update() returns the line it
    printed, or None when it stayed quiet (rate limit `interval` seconds; 0 prints always).
    """

    def __init__(self, total_steps=None, start_step=0, label="", interval=5.0,
                 stream=sys.stdout, clock=time.monotonic, quiet=False):
        self.total_steps = total_steps
        self.start_step = start_step
        self.label = label
        self.interval = interval
        self.stream = stream
        self.clock = clock
        self.quiet = quiet
        self.t0 = clock()
        self.t_last = -math.inf
        self.step = start_step
        self.fraction = None
        self.lines = 0

    def elapsed(self):
        return self.clock() - self.t0

    def rate(self):
        """Steps per second so far (None before any step)."""
        el = self.elapsed()
        done = self.step - self.start_step
        return done / el if el > 0 and done > 0 else None

    def fraction_done(self):
        if self.total_steps:
            span = self.total_steps - self.start_step
            return min(max((self.step - self.start_step) / span, 0.0), 1.0) if span > 0 \
                else 1.0
        return self.fraction

    def eta(self):
        """Estimated seconds left, or None when unknown."""
        el = self.elapsed()
        if self.total_steps:
            r = self.rate()
            return (self.total_steps - self.step) / r if r else None
        f = self.fraction
        if f is None or f <= 0:
            return None
        return el * (1.0 - f) / f

    def message(self, extra=""):
        parts = [self.label] if self.label else []
        st = f"step {self.step}"
        if self.total_steps:
            st += f"/{self.total_steps}"
        parts.append(st)
        f = self.fraction_done()
        if f is not None:
            parts.append(f"{100 * f:.0f} %")
        r = self.rate()
        if r:
            parts.append(f"{r:.0f} steps/s")
        parts.append(f"elapsed {format_duration(self.elapsed())}")
        parts.append(f"left ~{format_duration(self.eta())}")
        if extra:
            parts.append(extra)
        return "  ".join(parts)

    def update(self, step, fraction=None, extra="", force=False):
        self.step = int(step)
        if fraction is not None:
            self.fraction = float(fraction)
        now = self.clock()
        if not force and now - self.t_last < self.interval:
            return None
        self.t_last = now
        line = self.message(extra)
        if not self.quiet and self.stream is not None:
            print(line, file=self.stream, flush=True)
        self.lines += 1
        return line

    def finish(self, extra="done"):
        if self.total_steps is None:
            self.fraction = 1.0
        return self.update(self.step, extra=extra, force=True)


class ThermoStream:
    """Line-by-line parser of LAMMPS screen/log output.

    feed(line) returns a dict column -> float for a thermo data row (one-line thermo style,
    under the latest 'Step ...' header), else None. `RESULT key value` lines are collected
    in .results, ERROR lines in .errors, warnings in .warnings.
    """

    def __init__(self):
        self.header = None
        self.results = {}
        self.errors = []
        self.warnings = []
        self.rows = 0

    def feed(self, line):
        s = line.strip()
        if not s:
            return None
        words = s.split()
        if words[0] == "Step":
            self.header = words
            return None
        if s.startswith("Loop time"):
            self.header = None
            return None
        kv = result_line(s)
        if kv:
            self.results[kv[0]] = kv[1]
            return None
        if s.startswith("ERROR"):
            self.errors.append(s)
            return None
        if s.startswith("WARNING"):
            self.warnings.append(s)
            return None
        if self.header is None or len(words) != len(self.header):
            return None
        try:
            vals = [float(w) for w in words]
        except ValueError:
            return None
        self.rows += 1
        return dict(zip(self.header, vals))
