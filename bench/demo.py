#!/usr/bin/env python3
"""bench demo: the main job (`tools/rockdem demo`) timed into a temporary folder; writes
bench/results/demo.json (seconds, disks, set, specimen size). The demo itself writes its
timing into its own output folder only, so that running it leaves the repository as it was.

Run with `tools/rockdem bench demo` (the environment of `tools/rockdem env` is set)."""
import argparse
import json
import shutil
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

from rockdem_tools import calibrate  # noqa: E402


def main():
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="rockdem-bench-demo-"))
    try:
        calibrate.demo(out=tmp / "demo")
        rec = json.loads((tmp / "demo" / "demo.json").read_text())
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    rec["benchmark"] = "demo"
    res = ROOT / "bench" / "results" / "demo.json"
    res.write_text(json.dumps(rec, indent=2) + "\n")
    print(f"wrote {res}: {rec['seconds']:.0f} s")


if __name__ == "__main__":
    main()
