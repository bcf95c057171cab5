"""rockdem_tools: readers, crack statistics, plots and the demo driver for ROCKDEM runs.

Layout: `io` reads files (crack logs of fix rock/crack, LAMMPS thermo logs, text dumps, the
lab-test time series and RESULT lines), `cracks` holds pure functions on crack records
(counts, rose binning), `labtests` the derivations of the lab tests (peak, E, nu, sigma_ci,
lateral strain, post-peak, stop rule, Brazilian sigma_t), `envelope` the Mohr-Coulomb and
Hoek-Brown fits, `report` the calibration report (ensemble statistics, targets, JSON,
Markdown), `progress` progress lines for long runs, `plots` draws PNGs (matplotlib, Agg),
`demo` runs the main job, `runner` runs LAMMPS (the lab-test decks with logs and checkpoints,
run_deck; short deck texts with the screen output captured, run_lammps), `decks`,
`wall_decks` and `circle_decks` write the small decks the tests and benchmarks share.
`io.result_line` is the one reader of the decks' RESULT lines. Command line: `tools/rockdem
SUBCOMMAND` or `python3 -m rockdem_tools -h`; pyproject.toml describes the package.
"""

__version__ = "0.1.0"

MODE_NAMES = {1: "tension", 2: "shear"}


class ToolError(Exception):
    """An error meant for the user: printed as one clear line, exit status 1."""
