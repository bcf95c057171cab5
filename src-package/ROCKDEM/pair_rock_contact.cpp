/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: 2D PFC linear contact (doc/physics.md section 2).

   Normal force Kn x overlap (compression only), incremental shear force limited by
   mu Fn, no viscous damping. Ball stiffnesses kn = 2 t Ec, ks = kn / (kn/ks) combine in
   series, so equal balls give Kn = t Ec. The law is in physics/contact.h.

   Shear history is one scalar per contact: the shear force on atom i along e, where e is
   the tangent of the normal taken from the lower to the higher tag. Seen from j it is
   the negative, which is the antisymmetric transfer FixNeighHistory applies by default.
------------------------------------------------------------------------- */

#include "pair_rock_contact.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include "physics/dynamics.h"
#include "physics/interaction.h"
#include "rock_args.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

PairRockContact::PairRockContact(LAMMPS *lmp) :
    PairGranHookeHistory(lmp), thickness(1.0), overlap_max(0.5), balls(nullptr), given(nullptr),
    law(nullptr)
{
  size_history = 1;
  single_extra = 2;
  writedata = 1;
  no_virial_fdotr_compute = 1;
  // compute pair rock/contact: 1 = energy dissipated by friction slip so far (this rank's share)
  nextra = 1;
  pvector = new double[nextra];
  pvector[0] = 0.0;

  // The contact-history fix is named after the pair instance, a counter that `clear` does not
  // reset: a deck that clears and reads a restart in the same process (rock/checkpoint resume)
  // would get NEIGH_HISTORY_HH1, miss the restart's NEIGH_HISTORY_HH0 and lose every shear
  // spring. Use instance 0 whenever no other granular pair holds it.
  if (instance_me != 0 && !modify->get_fix_by_id("NEIGH_HISTORY_HH_DUMMY0") &&
      !modify->get_fix_by_id("NEIGH_HISTORY_HH0")) {
    // the placeholder was just added last, so replacing it keeps its place in the fix list
    modify->delete_fix("NEIGH_HISTORY_HH_DUMMY" + std::to_string(instance_me));
    instance_me = 0;
    fix_dummy = dynamic_cast<FixDummy *>(modify->add_fix("NEIGH_HISTORY_HH_DUMMY0 all DUMMY"));
  }
}

/* ---------------------------------------------------------------------- */

PairRockContact::~PairRockContact()
{
  delete[] pvector;
  memory->destroy(balls);
  memory->destroy(given);
  memory->destroy(law);
}

/* ---------------------------------------------------------------------- */

void PairRockContact::allocate_rock()
{
  if (!allocated) allocate();
  if (law) return;
  const int n = atom->ntypes;
  memory->create(balls, n + 1, "pair:balls");
  memory->create(given, n + 1, n + 1, "pair:given");
  memory->create(law, n + 1, n + 1, "pair:law");
  for (int i = 0; i <= n; i++) {
    balls[i] = ROCKDEM::Ball();
    for (int j = 0; j <= n; j++) given[i][j] = Given();
  }
}

/* ----------------------------------------------------------------------
   pair_style rock/contact [thickness t] [overlap f]
------------------------------------------------------------------------- */

void PairRockContact::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "thickness") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style rock/contact thickness", error);
      thickness = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "Pair style rock/contact");
      if (thickness <= 0.0)
        error->all(FLERR, "Pair style rock/contact: thickness must be > 0, got {}", thickness);
      iarg += 2;
    } else if (strcmp(arg[iarg], "overlap") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style rock/contact overlap", error);
      overlap_max = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "Pair style rock/contact");
      if (overlap_max <= 0.0 || overlap_max > 2.0)
        error->all(FLERR,
                   "Pair style rock/contact: overlap must be in (0, 2] (a fraction of the "
                   "smaller radius), got {}",
                   overlap_max);
      iarg += 2;
    } else {
      error->all(FLERR, "Pair style rock/contact: unknown keyword '{}' (valid: thickness, overlap)",
                 arg[iarg]);
    }
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J Ec kn/ks mu
   I = J sets the ball properties of type I; I != J sets that contact directly
------------------------------------------------------------------------- */

void PairRockContact::coeff(int narg, char **arg)
{
  if (narg != 5)
    error->all(FLERR,
               "Pair style rock/contact: pair_coeff needs 5 arguments (I J Ec kn/ks mu), got {}",
               narg);
  allocate_rock();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  const double emod = ROCKDEM_LMP::numeric(FLERR, arg[2], lmp, "Pair style rock/contact");
  const double ratio = ROCKDEM_LMP::numeric(FLERR, arg[3], lmp, "Pair style rock/contact");
  const double mu = ROCKDEM_LMP::numeric(FLERR, arg[4], lmp, "Pair style rock/contact");
  if (emod <= 0.0)
    error->all(FLERR, "Pair style rock/contact: Ec (argument 3) must be > 0, got {}", emod);
  if (ratio <= 0.0)
    error->all(FLERR, "Pair style rock/contact: kn/ks (argument 4) must be > 0, got {}", ratio);
  if (mu < 0.0)
    error->all(FLERR, "Pair style rock/contact: mu (argument 5) must be >= 0, got {}", mu);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      const ROCKDEM::Ball b{emod, ratio, mu};
      if (i == j) balls[i] = b;
      given[i][j].law = ROCKDEM::contact_from_balls(thickness, b, b);
      given[i][j].set = 1;
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "Pair style rock/contact: pair_coeff {} {} sets no type pair", arg[0], arg[1]);
}

/* ---------------------------------------------------------------------- */

void PairRockContact::init_style()
{
  if (domain->dimension != 2)
    error->all(FLERR, "Pair style rock/contact requires a 2d simulation (dimension 2)");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "Pair style rock/contact requires atom attributes radius, rmass, omega and torque");
  if (comm->ghost_velocity == 0)
    error->all(FLERR,
               "Pair style rock/contact requires ghost atoms to store velocity (comm_modify vel yes)");
  PairGranHookeHistory::init_style();
}

/* ----------------------------------------------------------------------
   unset I != J pairs mix by PFC's rule: ball stiffnesses in series, mu = min
------------------------------------------------------------------------- */

double PairRockContact::init_one(int i, int j)
{
  if (!given[i][j].set) {
    if (balls[i].emod <= 0.0 || balls[j].emod <= 0.0)
      error->all(FLERR, "Pair style rock/contact: pair_coeff {} {} or {} {} and {} {} must be set",
                 i, j, i, i, j, j);
    given[i][j].law = ROCKDEM::contact_from_balls(thickness, balls[i], balls[j]);
  }
  law[i][j] = law[j][i] = given[i][j].law;
  return PairGranHookeHistory::init_one(i, j);
}

/* ---------------------------------------------------------------------- */

void PairRockContact::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  const bool shearupdate = !update->setupflag;
  const double dt = update->dt;

  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;

  const bool setup_check = update->setupflag;
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firstshear = fix_history->firstvalue;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double xi = x[i][0], yi = x[i][1], radi = radius[i];
    const int itype = type[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    int *touch = firsttouch[i];
    double *shear = firstshear[i];
    const ROCKDEM::ContactLaw *lawi = law[itype];

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[j][0] - xi, dy = x[j][1] - yi;
      const double rsq = dx * dx + dy * dy;
      const double radj = radius[j];
      const double radsum = radi + radj;
      if (!ROCKDEM::disks_touch(rsq, radi, radj)) {
        touch[jj] = 0;
        shear[jj] = 0.0;
        continue;
      }
      touch[jj] = 1;
      const ROCKDEM::ContactLaw &c = lawi[type[j]];
      const double r = sqrt(rsq);
      // coincident disks have no contact normal (NaN forces); a deep overlap at the setup of
      // a run is a packing or input error, not a contact
      if (r <= 1e-12 * radsum || (setup_check && radsum - r > overlap_max * MIN(radi, radj)))
        overlap_error(i, j, r);
      const ROCKDEM::DiskPair g = ROCKDEM::contact_geometry(dx, dy, r, radi, radj);
      const double overlap = radsum - r;
      const double fn = ROCKDEM::contact_normal_force(c, overlap);
      const double sgn = tag[i] < tag[j] ? 1.0 : -1.0;

      // shear force on j along t from the stored scalar (see header comment)
      double fs = -sgn * shear[jj];
      double dus = 0.0;
      if (shearupdate)
        dus = ROCKDEM::shear_velocity(g, v[i][0], v[i][1], omega[i][2], v[j][0], v[j][1],
                                      omega[j][2]) *
            dt;
      const double ftrial = fs - c.ks * dus;
      if (ROCKDEM::contact_shear_update(c, fn, dus, fs))
        pvector[0] += (newton_pair || j < nlocal ? 1.0 : 0.5) *
            ROCKDEM::contact_slip_dissipation(c, ftrial, fs);
      shear[jj] = -sgn * fs;

      const double fjx = fn * g.nx + fs * g.tx, fjy = fn * g.ny + fs * g.ty;
      f[i][0] -= fjx;
      f[i][1] -= fjy;
      torque[i][2] -= g.ai * fs;
      if (newton_pair || j < nlocal) {
        f[j][0] += fjx;
        f[j][1] += fjy;
        torque[j][2] -= g.aj * fs;
      }
      if (evflag) {
        const double evdwl = eflag ? ROCKDEM::contact_energy(c, overlap, fs) : 0.0;
        ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, -fjx, -fjy, 0.0, -dx, -dy, 0.0);
      }
    }
  }
}

/* ----------------------------------------------------------------------
   each current contact of the neighbor list once: f(i, j, jj, geometry, overlap, law)
------------------------------------------------------------------------- */

template <class F> void PairRockContact::for_each_contact(F &&f)
{
  if (!list) return;    // before the first run: no neighbor list, no contacts
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *type = atom->type;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1];
      const double rsq = dx * dx + dy * dy;
      if (!ROCKDEM::disks_touch(rsq, radius[i], radius[j])) continue;
      const double r = sqrt(rsq);
      const ROCKDEM::DiskPair g = ROCKDEM::contact_geometry(dx, dy, r, radius[i], radius[j]);
      f(i, j, jj, g, radius[i] + radius[j] - r, law[type[i]][type[j]]);
    }
  }
}

/* ---------------------------------------------------------------------- */

void PairRockContact::add_stiffness(double **k)
{
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  for_each_contact(
      [&](int i, int j, int, const ROCKDEM::DiskPair &g, double, const ROCKDEM::ContactLaw &c) {
        ROCKDEM::add_interaction_stiffness(k[i], c.kn, c.ks, g.nx, g.ny, g.ai, 0.0);
        if (newton_pair || j < nlocal)
          ROCKDEM::add_interaction_stiffness(k[j], c.kn, c.ks, -g.nx, -g.ny, g.aj, 0.0);
      });
}

/* ----------------------------------------------------------------------
   forces of the current state: normal from the overlap, shear from the stored history
   (already updated this step), the same numbers compute() applied
------------------------------------------------------------------------- */

void PairRockContact::visit_forces(RockForceVisitor &vis)
{
  double **x = atom->x;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  double **firstshear = fix_history->firstvalue;
  for_each_contact([&](int i, int j, int jj, const ROCKDEM::DiskPair &g, double overlap,
                       const ROCKDEM::ContactLaw &c) {
    const double fn = ROCKDEM::contact_normal_force(c, overlap);
    const double sgn = tag[i] < tag[j] ? 1.0 : -1.0;
    const double fs = -sgn * firstshear[i][jj];
    const double fjx = fn * g.nx + fs * g.tx, fjy = fn * g.ny + fs * g.ty;
    const double cx = g.cx(x[i][0]), cy = g.cy(x[i][1]);
    vis.interaction(RockInteraction::CONTACT, i, j, -fjx, -fjy, 0.0, cx, cy);
    if (newton_pair || j < nlocal)
      vis.interaction(RockInteraction::CONTACT, j, i, fjx, fjy, 0.0, cx, cy);
  });
}

/* ---------------------------------------------------------------------- */

void PairRockContact::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  const int n = atom->ntypes;
  for (int i = 1; i <= n; i++) {
    fwrite(&balls[i].emod, sizeof(double), 1, fp);
    fwrite(&balls[i].ratio, sizeof(double), 1, fp);
    fwrite(&balls[i].mu, sizeof(double), 1, fp);
    for (int j = i; j <= n; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      fwrite(&given[i][j].set, sizeof(int), 1, fp);
      fwrite(&given[i][j].law, sizeof(ROCKDEM::ContactLaw), 1, fp);
    }
  }
}

/* ---------------------------------------------------------------------- */

void PairRockContact::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate_rock();
  const int n = atom->ntypes;
  for (int i = 1; i <= n; i++) {
    if (comm->me == 0) {
      utils::sfread(FLERR, &balls[i].emod, sizeof(double), 1, fp, nullptr, error);
      utils::sfread(FLERR, &balls[i].ratio, sizeof(double), 1, fp, nullptr, error);
      utils::sfread(FLERR, &balls[i].mu, sizeof(double), 1, fp, nullptr, error);
      for (int j = i; j <= n; j++) {
        utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
        utils::sfread(FLERR, &given[i][j].set, sizeof(int), 1, fp, nullptr, error);
        utils::sfread(FLERR, &given[i][j].law, sizeof(ROCKDEM::ContactLaw), 1, fp, nullptr, error);
      }
    }
  }
  // one broadcast per table: the balls, the set flags, the given laws
  MPI_Bcast(&balls[0], (n + 1) * (int) sizeof(ROCKDEM::Ball), MPI_CHAR, 0, world);
  MPI_Bcast(&setflag[0][0], (n + 1) * (n + 1), MPI_INT, 0, world);
  MPI_Bcast(&given[0][0], (n + 1) * (n + 1) * (int) sizeof(Given), MPI_CHAR, 0, world);
}

/* ---------------------------------------------------------------------- */

void PairRockContact::write_restart_settings(FILE *fp)
{
  fwrite(&thickness, sizeof(double), 1, fp);
  fwrite(&overlap_max, sizeof(double), 1, fp);
}

/* ---------------------------------------------------------------------- */

void PairRockContact::overlap_error(int i, int j, double r) const
{
  const double *radius = atom->radius;
  const tagint *tag = atom->tag;
  if (r <= 1e-12 * (radius[i] + radius[j]))
    error->one(FLERR,
               "Pair style rock/contact: atoms {} and {} are at the same position at step "
               "{}: a contact needs two centres (remove one, or move them apart)",
               tag[i], tag[j], update->ntimestep);
  error->one(FLERR,
             "Pair style rock/contact: atoms {} and {} overlap by {:.3g} of the smaller "
             "radius at the setup of the run at step {} (valid: <= {}, pair_style keyword "
             "overlap): check the packing or the radii",
             tag[i], tag[j], (radius[i] + radius[j] - r) / MIN(radius[i], radius[j]),
             update->ntimestep, overlap_max);
}

/* ---------------------------------------------------------------------- */

void PairRockContact::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &thickness, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &overlap_max, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(&thickness, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&overlap_max, 1, MPI_DOUBLE, 0, world);
}

/* ---------------------------------------------------------------------- */

void PairRockContact::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    fprintf(fp, "%d %.17g %.17g %.17g\n", i, balls[i].emod, balls[i].ratio, balls[i].mu);
}

/* ---------------------------------------------------------------------- */

void PairRockContact::write_data_all(FILE *fp)
{
  // an explicit I J contact is written as the equal-ball modulus that reproduces it
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      const ROCKDEM::ContactLaw &c = law[i][j];
      fprintf(fp, "%d %d %.17g %.17g %.17g\n", i, j, c.kn / thickness, c.kn / c.ks, c.mu);
    }
}

/* ----------------------------------------------------------------------
   normal force (fforce, repulsive positive) and energy of one pair; svector = Fn, Fs
------------------------------------------------------------------------- */

double PairRockContact::single(int i, int j, int itype, int jtype, double rsq, double, double,
                               double &fforce)
{
  fforce = svector[0] = svector[1] = 0.0;
  const double radsum = atom->radius[i] + atom->radius[j];
  if (!ROCKDEM::disks_touch(rsq, atom->radius[i], atom->radius[j])) return 0.0;
  const ROCKDEM::ContactLaw &c = law[itype][jtype];
  const double r = sqrt(rsq);
  const double overlap = radsum - r;
  const double fn = ROCKDEM::contact_normal_force(c, overlap);

  // find the stored shear force of this pair in i's neighbor list
  double fs = 0.0;
  const int jnum = list->numneigh[i];
  const int *jlist = list->firstneigh[i];
  const double *allshear = fix_history->firstvalue[i];
  for (int jj = 0; jj < jnum; jj++) {
    neighprev++;
    if (neighprev >= jnum) neighprev = 0;
    if ((jlist[neighprev] & NEIGHMASK) == j) {
      fs = allshear[neighprev];
      break;
    }
  }
  fforce = fn / r;
  svector[0] = fn;
  svector[1] = fs;
  return ROCKDEM::contact_energy(c, overlap, fs);
}

/* ---------------------------------------------------------------------- */

void *PairRockContact::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "thickness") == 0) return (void *) &thickness;
  if (strcmp(str, RockInteractions::EXTRACT) == 0) return interactions_handle();
  // the balls per type (ROCKDEM::Ball, emod 0 where pair_coeff I I was not given)
  dim = 1;
  if (strcmp(str, "rock/balls") == 0) return (void *) balls;
  return PairGranHookeHistory::extract(str, dim);
}
