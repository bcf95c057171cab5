/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: fix rock/peak (doc/lab-procedures.md section 1). Every N steps (on the
   multiples of N, as fix print and fix ave/time write their rows) it evaluates equal-style
   variables and keeps the largest value of the first with the others at the same sample
   (physics/peak.h); with `until v_EVENT` the peak ends at the first sample, not itself a new
   peak, where EVENT is nonzero, and the largest value since is kept. With `snapshot K FILE
   COLUMNS` it writes the specimen (write_dump custom, sorted by ID) on the first multiple of K
   after each new peak: the crack map at the peak without stopping the run. The decks take their
   peak, stop rule and peak dump from it, so they see the rows of their time series in one run.
   The state is in restart files.
------------------------------------------------------------------------- */

#include "fix_rock_peak.h"

#include "comm.h"
#include "error.h"
#include "group.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <cstring>
#include <numeric>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ----------------------------------------------------------------------
   fix ID group rock/peak N v_peaked [v_companion ...] [start S] [until v_EVENT]
       [snapshot K FILE "COLUMNS"]
------------------------------------------------------------------------- */

FixRockPeak::FixRockPeak(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg), start(0), peak(0)
{
  if (narg < 5)
    utils::missing_cmd_args(
        FLERR,
        "fix rock/peak (N v_peaked [v_companion ...] [start S] [until v_EVENT] [snapshot K FILE "
        "COLUMNS])",
        error);
  every = utils::inumeric(FLERR, arg[3], false, lmp);
  if (every <= 0)
    error->all(FLERR, "Fix rock/peak: N = {} must be > 0 (steps between samples)", every);
  int iarg = 4;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "start") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rock/peak start", error);
      start = utils::bnumeric(FLERR, arg[iarg + 1], false, lmp);
      if (start < 0)
        error->all(FLERR, "Fix rock/peak: start = {} must be >= 0 (the first step sampled)", start);
      iarg += 2;
    } else if (strcmp(arg[iarg], "until") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rock/peak until", error);
      if (strncmp(arg[iarg + 1], "v_", 2) != 0 || arg[iarg + 1][2] == '\0')
        error->all(FLERR, "Fix rock/peak: until {} must be v_NAME (an equal-style variable)",
                   arg[iarg + 1]);
      until = arg[iarg + 1] + 2;
      iarg += 2;
    } else if (strcmp(arg[iarg], "snapshot") == 0) {
      if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "fix rock/peak snapshot", error);
      snap_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (snap_every <= 0)
        error->all(FLERR, "Fix rock/peak: snapshot K = {} must be > 0 (steps between checks)",
                   snap_every);
      snap_file = arg[iarg + 2];
      snap_columns = arg[iarg + 3];
      if (snap_columns.find_first_not_of(" \t") == std::string::npos)
        error->all(FLERR,
                   "Fix rock/peak: snapshot needs its columns (a quoted list for "
                   "write_dump custom)");
      iarg += 4;
    } else if (strncmp(arg[iarg], "v_", 2) == 0 && arg[iarg][2] != '\0') {
      names.emplace_back(arg[iarg] + 2);
      iarg++;
    } else {
      error->all(FLERR,
                 "Fix rock/peak: argument '{}' is neither v_NAME (an equal-style variable) "
                 "nor a keyword (start, until, snapshot)",
                 arg[iarg]);
    }
  }
  if (names.empty())
    error->all(FLERR, "Fix rock/peak needs at least one v_NAME (the variable whose peak it keeps)");
  // called on the samples and on the snapshot checks
  nevery = snap_every > 0 ? std::gcd(every, snap_every) : every;
  ivars.assign(names.size(), -1);
  values.assign(names.size(), 0.0);
  peak = ROCKDEM::RunningPeak(static_cast<int>(names.size()) - 1);

  vector_flag = 1;
  size_vector = static_cast<int>(names.size()) + 4;
  // the values hold between samples: a variable may read them on any step
  global_freq = 1;
  extvector = 0;
  restart_global = 1;
}

/* ---------------------------------------------------------------------- */

int FixRockPeak::setmask()
{
  return END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixRockPeak::init()
{
  for (size_t k = 0; k < names.size(); k++) {
    ivars[k] = input->variable->find(names[k].c_str());
    if (ivars[k] < 0) error->all(FLERR, "Fix rock/peak: variable {} does not exist", names[k]);
    if (!input->variable->equalstyle(ivars[k]))
      error->all(FLERR, "Fix rock/peak: variable {} is not equal-style", names[k]);
  }
  if (!until.empty()) {
    iuntil = input->variable->find(until.c_str());
    if (iuntil < 0) error->all(FLERR, "Fix rock/peak: until variable {} does not exist", until);
    if (!input->variable->equalstyle(iuntil))
      error->all(FLERR, "Fix rock/peak: until variable {} is not equal-style", until);
  }
  // the computes the variables may use are invoked on the next sample
  modify->addstep_compute_all(update->ntimestep % every ? next_sample() : update->ntimestep);
}

/* ---------------------------------------------------------------------- */

void FixRockPeak::setup(int)
{
  // the first step of a run is a row of the series when it is a multiple of N
  if (update->ntimestep % every == 0) sample();
}

void FixRockPeak::end_of_step()
{
  if (update->ntimestep % every == 0) sample();
  if (snap_every > 0 && update->ntimestep % snap_every == 0) snapshot();
}

bigint FixRockPeak::next_sample() const
{
  return (update->ntimestep / every) * every + every;
}

/* ----------------------------------------------------------------------
   the specimen after a new peak, with LAMMPS's own write_dump (the file is replaced)
------------------------------------------------------------------------- */

void FixRockPeak::snapshot()
{
  if (update->ntimestep < start || peak.step() <= snap_peak) return;
  snap_peak = peak.step();
  modify->clearstep_compute();
  input->one(fmt::format("write_dump {} custom {} {} modify sort id", group->names[igroup],
                         snap_file, snap_columns));
  modify->addstep_compute(next_sample());
}

void FixRockPeak::sample()
{
  const bigint step = update->ntimestep;
  if (step >= start) {
    modify->clearstep_compute();
    for (size_t k = 0; k < names.size(); k++) values[k] = input->variable->compute_equal(ivars[k]);
    const bool top = peak.add(step, values[0], values.data() + 1);
    // the event is judged against the peak as it stands after this sample
    if (!top && iuntil >= 0 && !peak.frozen() && peak.last_step() == step &&
        input->variable->compute_equal(iuntil) != 0.0)
      peak.freeze(values[0]);
  }
  modify->addstep_compute(step + every);
}

/* ----------------------------------------------------------------------
   1: the peak of the first variable, 2..n: the others at that sample, n+1: its step
   (-1 before the first sample), n+2: the samples taken, n+3: the step of the event (0 before
   it), n+4: the largest value of the first variable since the event (0 before it)
------------------------------------------------------------------------- */

double FixRockPeak::compute_vector(int i)
{
  const int n = static_cast<int>(names.size());
  if (i == 0) return peak.value();
  if (i < n) return peak.companion(i - 1);
  if (i == n) return static_cast<double>(peak.step());
  if (i == n + 1) return static_cast<double>(peak.samples());
  if (i == n + 2) return static_cast<double>(peak.freeze_step());
  return peak.after();
}

/* ---------------------------------------------------------------------- */

void FixRockPeak::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  // the count first: LAMMPS passes restart() the payload without its size
  auto s = peak.pack();
  s.insert(s.begin(), static_cast<double>(s.size()));
  s.push_back(static_cast<double>(snap_peak));
  int size = static_cast<int>(s.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(s.data(), sizeof(double), s.size(), fp);
}

void FixRockPeak::restart(char *buf)
{
  const auto *s = reinterpret_cast<double *>(buf);
  const int n = static_cast<int>(s[0]);
  if (!peak.unpack(s + 1, n))
    error->all(FLERR,
               "Fix rock/peak {}: the restart holds a peak with {} companion values, this fix "
               "has {} (the same variables are needed to resume)",
               id, n - ROCKDEM::RunningPeak::state_size(0), peak.ncompanions());
  snap_peak = static_cast<bigint>(s[1 + n]);
}
