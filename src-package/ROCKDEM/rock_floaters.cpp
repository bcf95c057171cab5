/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: each floater (a disk of the group with fewer than N contacts)
   becomes the largest circle that fits its cage, touching its neighbours by a small overlap
   (physics/floaters.h).

   A one-off setup command of specimen genesis. All disks are gathered on rank 0 and sorted
   by tag, the kernel grows the floaters of the group in tag order, and rank 0 broadcasts the
   new radii: the result does not depend on the rank count. The mass of a grown disk scales
   with its area (the density of a disc is kept).
------------------------------------------------------------------------- */

#include "rock_floaters.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "input.h"
#include "rock_gather.h"
#include "rock_variables.h"
#include "variable.h"

#include "physics/floaters.h"
#include "rock_args.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

using namespace LAMMPS_NS;

namespace {
enum { G_TAG, G_X, G_Y, G_R, G_IN, NG };
enum { S_FOUND, S_GROWN, S_LEFT, S_MAXG, S_AFTER, NS };

/* ----------------------------------------------------------------------
   on rank 0: the gathered disks in tag order through the kernel; result = tag, x, y, radius
   per disk, summary = the counts
------------------------------------------------------------------------- */

void grow_on_root(const std::vector<double> &all, int n, const ROCKDEM::FloaterParams &fp,
                  const ROCKDEM::Box2D &box, std::vector<double> &result,
                  std::vector<double> &summary)
{
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return all[(size_t) a * NG + G_TAG] < all[(size_t) b * NG + G_TAG];
  });
  std::vector<double> px(n), py(n), pr(n);
  std::vector<char> grow(n);
  for (int k = 0; k < n; k++) {
    const double *g = &all[(size_t) order[k] * NG];
    px[k] = g[G_X];
    py[k] = g[G_Y];
    pr[k] = g[G_R];
    grow[k] = g[G_IN] > 0.0;
    result[4 * k] = g[G_TAG];
  }
  const auto res = ROCKDEM::grow_floaters(n, px.data(), py.data(), pr.data(), grow, fp, box);
  summary[S_FOUND] = res.floaters;
  summary[S_GROWN] = res.grown;
  summary[S_LEFT] = res.left;
  summary[S_MAXG] = res.max_rel_growth;
  summary[S_AFTER] = ROCKDEM::count_floaters(n, px.data(), py.data(), pr.data(), grow, fp, box);
  for (int k = 0; k < n; k++) {
    result[4 * k + 1] = px[k];
    result[4 * k + 2] = py[k];
    result[4 * k + 3] = pr[k];
  }
}

}    // namespace

RockFloaters::RockFloaters(LAMMPS *lmp) : Command(lmp) {}

/* ----------------------------------------------------------------------
   the keywords after the group: contacts N, overlap F, max F, box xlo xhi ylo yhi
------------------------------------------------------------------------- */

ROCKDEM::FloaterParams RockFloaters::parse(int narg, char **arg)
{
  ROCKDEM::FloaterParams fp;
  int iarg = 1;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "contacts") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "rock/floaters contacts", error);
      fp.contacts = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (fp.contacts < 1 || fp.contacts > 12)
        error->all(FLERR, "Rock/floaters: contacts must be in [1, 12], got {}", fp.contacts);
      iarg += 2;
    } else if (key == "overlap") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "rock/floaters overlap", error);
      fp.overlap = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "rock/floaters");
      if (!(fp.overlap >= 0.0 && fp.overlap <= 0.1))
        error->all(FLERR,
                   "Rock/floaters: overlap must be in [0, 0.1] (a fraction of the radius), got {}",
                   fp.overlap);
      iarg += 2;
    } else if (key == "max") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "rock/floaters max", error);
      fp.max_growth = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "rock/floaters");
      if (!(fp.max_growth > 0.0 && fp.max_growth <= 1.0))
        error->all(FLERR, "Rock/floaters: max must be in (0, 1] (a fraction of the radius), got {}",
                   fp.max_growth);
      iarg += 2;
    } else if (key == "box") {
      if (iarg + 5 > narg) utils::missing_cmd_args(FLERR, "rock/floaters box", error);
      fp.have_box = true;
      fp.xlo = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "rock/floaters");
      fp.xhi = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 2], lmp, "rock/floaters");
      fp.ylo = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 3], lmp, "rock/floaters");
      fp.yhi = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 4], lmp, "rock/floaters");
      if (!(fp.xhi > fp.xlo && fp.yhi > fp.ylo) ||
          !std::isfinite(fp.xlo + fp.xhi + fp.ylo + fp.yhi))
        error->all(FLERR,
                   "Rock/floaters: box needs finite xlo < xhi and ylo < yhi, got {} {} {} {}",
                   fp.xlo, fp.xhi, fp.ylo, fp.yhi);
      iarg += 5;
    } else {
      error->all(FLERR, "Rock/floaters: unknown keyword '{}' (valid: contacts overlap max box)",
                 key);
    }
  }

  return fp;
}

/* ----------------------------------------------------------------------
   rock/floaters group-ID [contacts N] [overlap F] [max G] [box xlo xhi ylo yhi]
------------------------------------------------------------------------- */

void RockFloaters::command(int narg, char **arg)
{
  if (domain->box_exist == 0)
    error->all(FLERR, "Rock/floaters command before simulation box is defined");
  if (narg < 1) utils::missing_cmd_args(FLERR, "rock/floaters", error);
  if (domain->dimension != 2)
    error->all(FLERR, "Rock/floaters requires a 2d simulation (dimension 2)");
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR,
               "Rock/floaters requires atom attributes radius and rmass (atom_style sphere)");
  const int igroup = group->find(arg[0]);
  if (igroup < 0) error->all(FLERR, "Rock/floaters: group {} does not exist", arg[0]);
  const int groupbit = group->bitmask[igroup];

  const ROCKDEM::FloaterParams fp = parse(narg, arg);

  // gather every disk on rank 0 (all disks are neighbours; only the group's grow)
  const int nlocal = atom->nlocal;
  std::vector<double> mine;
  int bad = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(atom->radius[i] > 0.0) || !(atom->rmass[i] > 0.0)) bad++;
    const double rec[NG] = {(double) atom->tag[i], atom->x[i][0], atom->x[i][1], atom->radius[i],
                            (atom->mask[i] & groupbit) ? 1.0 : 0.0};
    mine.insert(mine.end(), rec, rec + NG);
  }
  int badall = 0;
  MPI_Allreduce(&bad, &badall, 1, MPI_INT, MPI_SUM, world);
  if (badall) error->all(FLERR, "Rock/floaters: {} disks have radius or mass <= 0", badall);

  const int me = comm->me;
  std::vector<double> all;
  const int n = ROCKDEM_LMP::gather_records(lmp, mine, NG, all);

  // per disk in tag order: tag, new centre and radius
  std::vector<double> result(4 * (size_t) n, 0.0), summary(NS, 0.0);
  if (me == 0) { grow_on_root(all, n, fp, ROCKDEM_LMP::box2d(lmp), result, summary); }
  MPI_Bcast(result.data(), 4 * n, MPI_DOUBLE, 0, world);
  MPI_Bcast(summary.data(), NS, MPI_DOUBLE, 0, world);

  // apply: radius, and the mass of a disc of the same density
  for (int i = 0; i < nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const int k = ROCKDEM_LMP::find_tag(result, n, 4, 0, (double) atom->tag[i]);
    if (k < 0)
      error->one(FLERR, "Rock/floaters: internal error, atom {} not gathered", atom->tag[i]);
    const double rn = result[4 * (size_t) k + 3];
    if (rn != atom->radius[i]) {
      const double f = rn / atom->radius[i];
      atom->rmass[i] *= f * f;
      atom->radius[i] = rn;
    }
    // a placed floater may have moved without growing (its cage was smaller than it); the
    // positions are the local ones gathered, moved by less than a radius: no image change
    atom->x[i][0] = result[4 * (size_t) k + 1];
    atom->x[i][1] = result[4 * (size_t) k + 2];
  }

  const std::vector<std::pair<const char *, double>> vars = {
      {"rock_floaters_found", summary[S_FOUND]},
      {"rock_floaters_grown", summary[S_GROWN]},
      {"rock_floaters_left", summary[S_LEFT]},
      {"rock_floaters_after", summary[S_AFTER]},
      {"rock_floaters_max_growth", summary[S_MAXG]}};
  for (const auto &kv : vars) ROCKDEM_LMP::set_internal(lmp, kv.first, kv.second);
  if (me == 0)
    utils::logmesg(lmp,
                   "rock/floaters: {} disks, {} floaters (fewer than {} contacts{}) in group {}: "
                   "{} made the largest circle of their cage, overlapping its neighbours by "
                   "{:.3g} R (largest growth {:.4g} R), {} left (open cage, or beyond the cap of "
                   "{:.3g} R); {} floaters after\n",
                   n, (bigint) summary[S_FOUND], fp.contacts,
                   fp.have_box ? ", box sides counted" : "", arg[0], (bigint) summary[S_GROWN],
                   fp.overlap, summary[S_MAXG], (bigint) summary[S_LEFT], fp.max_growth,
                   (bigint) summary[S_AFTER]);
}
