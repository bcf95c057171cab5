/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: fix rock/quasistatic (doc/fix_rock_quasistatic.rst).

   Every N steps, in post_force (after the walls, before fix rock/damping when defined before
   it), the mean force ratio of the group: the mean |net force| of its bodies (a free disk, or
   a rigid clump: the sum over its members) over the mean |force| of the interactions the
   contact, bond and wall styles report. The speed factor (the fix's scalar) then moves by
   the rule of physics/loadrate.h; decks drive their platens with it (fix rock/wall ...
   variable, v = base speed x f_ID).
------------------------------------------------------------------------- */

#include "fix_rock_quasistatic.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "modify.h"
#include "update.h"

#include "rock_args.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
// sums |f| and counts the interactions reported (each contact and bond twice, once per atom)
class SumVisitor : public RockForceVisitor {
 public:
  double sum = 0.0, count = 0.0;
  void interaction(RockInteraction, int, int, double fx, double fy, double, double, double) override
  {
    sum += std::sqrt(fx * fx + fy * fy);
    count += 1.0;
  }
};
}    // namespace

/* ----------------------------------------------------------------------
   fix ID group rock/quasistatic N [ratio R] [up U] [down D] [min F] [max F]
------------------------------------------------------------------------- */

FixRockQuasistatic::FixRockQuasistatic(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), factor(1.0), last(0.0), checks(0.0), rigidbits(0)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix rock/quasistatic", error);
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery <= 0)
    error->all(FLERR, "Fix rock/quasistatic: N = {} must be > 0 (steps between checks)", nevery);
  int iarg = 4;
  while (iarg < narg) {
    const char *kw = arg[iarg];
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, fmt::format("fix rock/quasistatic {}", kw), error);
    const double v = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "Fix rock/quasistatic");
    if (strcmp(kw, "ratio") == 0) {
      if (!(v > 0.0 && v < 1.0))
        error->all(FLERR, "Fix rock/quasistatic: ratio must be in (0, 1), got {}", v);
      params.ratio = v;
    } else if (strcmp(kw, "up") == 0) {
      if (!(v > 1.0 && v <= 10.0))
        error->all(FLERR, "Fix rock/quasistatic: up must be in (1, 10], got {}", v);
      params.up = v;
    } else if (strcmp(kw, "down") == 0) {
      if (!(v > 0.0 && v < 1.0))
        error->all(FLERR, "Fix rock/quasistatic: down must be in (0, 1), got {}", v);
      params.down = v;
    } else if (strcmp(kw, "min") == 0) {
      if (!(v > 0.0)) error->all(FLERR, "Fix rock/quasistatic: min must be > 0, got {}", v);
      params.fmin = v;
    } else if (strcmp(kw, "max") == 0) {
      if (!(v > 0.0)) error->all(FLERR, "Fix rock/quasistatic: max must be > 0, got {}", v);
      params.fmax = v;
    } else {
      error->all(FLERR,
                 "Fix rock/quasistatic: unknown keyword '{}' (valid: ratio, up, down, min, max)",
                 kw);
    }
    iarg += 2;
  }
  if (params.fmin > params.fmax)
    error->all(FLERR, "Fix rock/quasistatic: min {} must not exceed max {}", params.fmin,
               params.fmax);
  factor = params.fmin;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  restart_global = 1;
}

/* ---------------------------------------------------------------------- */

int FixRockQuasistatic::setmask()
{
  return POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixRockQuasistatic::init()
{
  sources = find_rock_interactions(lmp);
  if (sources.empty())
    error->all(FLERR,
               "Fix rock/quasistatic {}: no pair rock/contact, bond rock/pbond or fix rock/wall "
               "reports interaction forces",
               id);
  rigidbits = 0;
  if (atom->molecule_flag)
    for (const auto &ifix : modify->get_fix_list())
      if (ifix->rigid_flag) rigidbits |= ifix->groupbit;
}

/* ----------------------------------------------------------------------
   the mean force ratio of the group now
------------------------------------------------------------------------- */

double FixRockQuasistatic::measure()
{
  double **f = atom->f;
  const int *mask = atom->mask;
  const tagint *mol = atom->molecule;
  const int nlocal = atom->nlocal;

  // free disks: their own net force; clump members: summed per clump over all ranks
  double local[4] = {0.0, 0.0, 0.0, 0.0}, all[4];
  tagint mymax = 0, maxmol = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if ((mask[i] & rigidbits) && mol[i] > 0) {
      mymax = std::max(mymax, mol[i]);
      continue;
    }
    local[0] += std::sqrt(f[i][0] * f[i][0] + f[i][1] * f[i][1]);
    local[1] += 1.0;
  }
  MPI_Allreduce(&mymax, &maxmol, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (maxmol > 0) {
    std::vector<double> mine(3 * (maxmol + 1), 0.0), sum(3 * (maxmol + 1), 0.0);
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit) || !(mask[i] & rigidbits) || mol[i] <= 0) continue;
      double *s = &mine[3 * mol[i]];
      s[0] += f[i][0];
      s[1] += f[i][1];
      s[2] = 1.0;
    }
    MPI_Allreduce(mine.data(), sum.data(), (int) mine.size(), MPI_DOUBLE, MPI_SUM, world);
    // rank 0 adds the clumps (once), the others only their disks
    if (comm->me == 0)
      for (tagint m = 1; m <= maxmol; m++) {
        const double *s = &sum[3 * m];
        if (s[2] <= 0.0) continue;
        local[0] += std::sqrt(s[0] * s[0] + s[1] * s[1]);
        local[1] += 1.0;
      }
  }

  SumVisitor vis;
  sources.each([&](RockInteractions &src) {
    src.visit_forces(vis);
  });
  local[2] = vis.sum;
  local[3] = vis.count;
  MPI_Allreduce(local, all, 4, MPI_DOUBLE, MPI_SUM, world);
  return ROCKDEM::force_ratio(all[0], all[1], all[2], all[3]);
}

/* ---------------------------------------------------------------------- */

void FixRockQuasistatic::post_force(int)
{
  if (update->setupflag || update->ntimestep % nevery) return;
  last = measure();
  factor = ROCKDEM::next_rate(params, last, factor);
  checks += 1.0;
}

/* ---------------------------------------------------------------------- */

double FixRockQuasistatic::compute_scalar()
{
  return factor;
}

/* ----------------------------------------------------------------------
   1 = speed factor, 2 = force ratio at the last check, 3 = checks so far
------------------------------------------------------------------------- */

double FixRockQuasistatic::compute_vector(int n)
{
  if (n == 0) return factor;
  if (n == 1) return last;
  return checks;
}

/* ---------------------------------------------------------------------- */

void FixRockQuasistatic::write_restart(FILE *fp)
{
  const double list[3] = {factor, last, checks};
  const int size = sizeof(list);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 3, fp);
}

/* ---------------------------------------------------------------------- */

void FixRockQuasistatic::restart(char *buf)
{
  const auto *list = reinterpret_cast<const double *>(buf);
  factor = std::min(params.fmax, std::max(params.fmin, list[0]));
  last = list[1];
  checks = list[2];
}
