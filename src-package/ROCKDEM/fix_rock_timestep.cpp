/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: critical time step (doc/physics.md section 6).
   For each free disk: kt = sum over its contacts and bonds of max(normal, shear) stiffness,
   kr = sum of bond rotational stiffness kn I plus the shear springs' lever-arm terms
   ks a^2; dt_b = min(sqrt(m/kt), sqrt(I/kr)) with the disc inertia I = m R^2 / 2.
   For each rigid clump (the atoms of a rigid-body fix, by molecule ID) the same with the
   body's mass, its disc inertia about the centroid and its members' external contacts and
   bonds, the rotational stiffness taken about the centroid.
   The recommended step is safety x min dt_b. A timestep above the critical step is an error
   (or, if asked, reduced to the recommended one, or only warned about); every `check` steps
   the disks are checked for non-finite values and for a runaway (a disk that moves more than
   a tenth of its radius in one step: contact detection and the explicit scheme have failed).
------------------------------------------------------------------------- */

#include "fix_rock_timestep.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "output.h"
#include "pair.h"
#include "update.h"

#include "physics/clump.h"
#include "physics/dynamics.h"
#include "rock_clump_bodies.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ----------------------------------------------------------------------
   fix ID group rock/timestep [safety f] [every N] [action error|reduce|warn] [check N]
------------------------------------------------------------------------- */

FixRockTimestep::FixRockTimestep(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), safety(0.8), dt_crit(0.0), every(0), check(1), action(ERROR),
    warned_crit(0), nmax(0), k(nullptr), nbodies(0)
{
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  comm_reverse = ROCKDEM::K_NUM;
  nevery = 0;

  int iarg = 3;
  while (iarg < narg) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, fmt::format("fix rock/timestep {}", arg[iarg]), error);
    if (strcmp(arg[iarg], "safety") == 0) {
      safety = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (safety <= 0.0 || safety > 1.0)
        error->all(FLERR, "Fix rock/timestep: safety must be in (0, 1], got {}", safety);
    } else if (strcmp(arg[iarg], "every") == 0) {
      every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (every < 0)
        error->all(FLERR, "Fix rock/timestep: every must be >= 0 (0 = at setup only), got {}",
                   every);
    } else if (strcmp(arg[iarg], "check") == 0) {
      check = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (check < 0)
        error->all(FLERR, "Fix rock/timestep: check must be >= 0 (0 = no check), got {}", check);
    } else if (strcmp(arg[iarg], "action") == 0) {
      if (strcmp(arg[iarg + 1], "error") == 0)
        action = ERROR;
      else if (strcmp(arg[iarg + 1], "reduce") == 0)
        action = REDUCE;
      else if (strcmp(arg[iarg + 1], "warn") == 0)
        action = WARN;
      else
        error->all(FLERR, "Fix rock/timestep action: expected error, reduce or warn, got '{}'",
                   arg[iarg + 1]);
    } else {
      error->all(FLERR,
                 "Fix rock/timestep: unknown keyword '{}' (valid: safety, every, action, check)",
                 arg[iarg]);
    }
    iarg += 2;
  }
  // LAMMPS calls end_of_step on multiples of nevery: the gcd of the two periods
  nevery = std::gcd(every, check);
}

/* ---------------------------------------------------------------------- */

FixRockTimestep::~FixRockTimestep()
{
  memory->destroy(k);
}

/* ---------------------------------------------------------------------- */

int FixRockTimestep::setmask()
{
  return nevery > 0 ? END_OF_STEP : 0;
}

/* ---------------------------------------------------------------------- */

void FixRockTimestep::init()
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "Fix rock/timestep requires atom attributes radius and rmass");
  sources = find_rock_interactions(lmp);
  if (!sources.contacts && !sources.bonds)
    error->all(FLERR, "Fix rock/timestep needs pair_style rock/contact or bond_style rock/pbond");
  // every warning that applies is given in every run
  warned_crit = 0;
}

/* ---------------------------------------------------------------------- */

void FixRockTimestep::setup(int)
{
  if (check > 0) check_disks();
  evaluate(true);
}

/* ---------------------------------------------------------------------- */

void FixRockTimestep::end_of_step()
{
  const bigint step = update->ntimestep;
  if (check > 0 && step % check == 0) check_disks();
  if (every > 0 && step % every == 0) evaluate(false);
}

/* ----------------------------------------------------------------------
   a run gone wrong stops here: non-finite position, velocity, spin, force or torque, or a disk
   that moves more than a tenth of its radius in one step (in a quasi-static test disks move
   1e-5..1e-3 radii a step; a run past its critical step reaches 0.1 within tens of steps)
------------------------------------------------------------------------- */

void FixRockTimestep::check_disks()
{
  const int nlocal = atom->nlocal;
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double **omega = atom->omega_flag ? atom->omega : nullptr;
  double **torque = atom->torque_flag ? atom->torque : nullptr;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  const double dt = update->dt;
  // screening pass, without branches in the loop: a non-finite value makes the sum non-finite,
  // and a NaN speed fails the comparison, so a clean rank skips the exact pass below
  int suspect = 0;
  // |v| dt > 0.1 R  <=>  100 v.v dt^2 > R^2; screened a little wider than the exact test
  const double dt2 = 100.0 * dt * dt * (1.0 + 1e-9);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double sum = x[i][0] + x[i][1] + x[i][2] + f[i][0] + f[i][1] + f[i][2];
    if (omega) sum += omega[i][0] + omega[i][1] + omega[i][2];
    if (torque) sum += torque[i][0] + torque[i][1] + torque[i][2];
    const double v2 = v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2];
    suspect |= !std::isfinite(sum) | !(v2 * dt2 <= radius[i] * radius[i]);
  }
  // worst offence on this rank: 2 = non-finite, 1 = runaway; the lowest tag among the worst
  int kind = 0;
  tagint who = 0;
  double what = 0.0;
  const char *field = "";
  for (int i = 0; suspect && i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const char *bad = nullptr;
    for (int d = 0; d < 3 && !bad; d++) {
      if (!std::isfinite(x[i][d]))
        bad = "position";
      else if (!std::isfinite(v[i][d]))
        bad = "velocity";
      else if (!std::isfinite(f[i][d]))
        bad = "force";
      else if (omega && !std::isfinite(omega[i][d]))
        bad = "angular velocity";
      else if (torque && !std::isfinite(torque[i][d]))
        bad = "torque";
    }
    if (bad) {
      if (kind < 2 || tag[i] < who) {
        kind = 2;
        who = tag[i];
        field = bad;
      }
      continue;
    }
    if (kind == 2) continue;
    const double speed = std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    if (speed * dt > 0.1 * radius[i] && (kind == 0 || tag[i] < who)) {
      kind = 1;
      who = tag[i];
      what = speed;
    }
  }
  int allkind = 0;
  MPI_Allreduce(&kind, &allkind, 1, MPI_INT, MPI_MAX, world);
  if (allkind == 0) return;
  // the rank that holds the lowest offending tag writes the message, every rank stops with it
  tagint mine = kind == allkind ? who : MAXTAGINT, first = 0;
  MPI_Allreduce(&mine, &first, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  int root = (kind == allkind && who == first) ? comm->me : comm->nprocs, from = 0;
  MPI_Allreduce(&root, &from, 1, MPI_INT, MPI_MIN, world);
  std::string msg;
  if (comm->me == from) {
    if (allkind == 2)
      msg = fmt::format("atom {} has a non-finite {} at step {}: the run went wrong (coincident "
                        "disks, an overflowing stiffness or an unstable step)",
                        who, field, update->ntimestep);
    else
      msg = fmt::format("atom {} moves {:.3g} of its radius in one step at step {} (speed "
                        "{:.6g}, timestep {:.6g}; valid: below 0.1): the run is running away",
                        who, what * dt / radius[atom->map(who)], update->ntimestep, what, dt);
  }
  int n = msg.size();
  MPI_Bcast(&n, 1, MPI_INT, from, world);
  msg.resize(n);
  MPI_Bcast(&msg[0], n, MPI_CHAR, from, world);
  error->all(FLERR, "Fix rock/timestep: {}", msg);
}

/* ---------------------------------------------------------------------- */

void FixRockTimestep::evaluate(bool report)
{
  const int nall = atom->nlocal + atom->nghost;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(k);
    memory->create(k, nmax, ROCKDEM::K_NUM, "rock/timestep:k");
  }
  for (int i = 0; i < nall; i++)
    for (int m = 0; m < ROCKDEM::K_NUM; m++) k[i][m] = 0.0;
  // contacts, bonds and walls (rock/wall's kn is often 2 Ec: a disk pressed on one is stiffer)
  sources.each([&](RockInteractions &src) {
    src.add_stiffness(k);
  });
  comm->reverse_comm(this);

  // atoms of rigid-body fixes with a molecule ID are clump members: timed as bodies
  int clumpbits = 0;
  if (atom->molecule_flag)
    for (const auto &ifix : modify->get_fix_list())
      if (ifix->rigid_flag) clumpbits |= ifix->groupbit;

  const double *rmass = atom->rmass;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const tagint *mol = atom->molecule;
  double dtmin = std::numeric_limits<double>::infinity();
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if ((mask[i] & clumpbits) && mol[i] > 0) continue;
    const double inertia = 0.5 * rmass[i] * radius[i] * radius[i];
    dtmin = std::fmin(dtmin, ROCKDEM::body_critical_dt(rmass[i], inertia, k[i][ROCKDEM::K_T],
                                                       k[i][ROCKDEM::K_R]));
  }
  nbodies = 0;
  if (clumpbits) dtmin = std::fmin(dtmin, clumps_critical_dt(clumpbits));
  MPI_Allreduce(&dtmin, &dt_crit, 1, MPI_DOUBLE, MPI_MIN, world);

  const double dt = update->dt;
  if (comm->me == 0 && report)
    utils::logmesg(lmp,
                   "rock/timestep: critical time step {:.6g} (body estimate{}), safety {} -> "
                   "recommended {:.6g}; timestep {:.6g} = {:.3f} x critical\n",
                   dt_crit, nbodies ? fmt::format(", {} rigid clumps as bodies", nbodies) : "",
                   safety, safety * dt_crit, dt, dt / dt_crit);
  // past the critical step itself the central-difference scheme grows every mode faster than
  // the step: stop (or reduce, or warn) before the energy has grown (at setup, or on the check
  // where the critical step fell below the timestep with every N). A run of 0 steps takes no
  // step: decks probe f_ts with one before they set the timestep from it
  if (dt > dt_crit && update->nsteps == 0) {
    if (comm->me == 0 && report)
      utils::logmesg(lmp,
                     "rock/timestep: timestep above the critical step in a run of 0 steps "
                     "(no step is taken)\n");
  } else if (dt > dt_crit) {
    if (action == ERROR)
      error->all(FLERR,
                 "Fix rock/timestep: timestep {:.6g} exceeds the critical step {:.6g} ({:.3f} x "
                 "critical) at step {}: the run would be unstable (valid: timestep <= {:.6g}; "
                 "'action reduce' sets the recommended {:.6g})",
                 dt, dt_crit, dt / dt_crit, update->ntimestep, dt_crit, safety * dt_crit);
    if (action == REDUCE) {
      reset_timestep(safety * dt_crit);
      if (comm->me == 0)
        error->warning(FLERR,
                       "Fix rock/timestep: timestep {:.6g} exceeded the critical step {:.6g} at "
                       "step {}: reduced to {:.6g} ({} x critical)",
                       dt, dt_crit, update->ntimestep, update->dt, safety);
    } else if (!warned_crit) {
      warned_crit = 1;
      if (comm->me == 0)
        error->warning(FLERR,
                       "Fix rock/timestep: timestep {:.6g} exceeds the critical step {:.6g} "
                       "({:.3f} x critical) at step {}: the run is unstable",
                       dt, dt_crit, dt / dt_crit, update->ntimestep);
    }
  } else if (report && dt > safety * dt_crit && comm->me == 0) {
    // between the safe and the critical step the scheme is stable; the margin is for the
    // estimate (contacts that form during the run): a note, not an alarm
    utils::logmesg(lmp,
                   "rock/timestep: timestep above the safe step {:.6g} ({} x critical), below "
                   "the critical step\n",
                   safety * dt_crit, safety);
  }
}

/* ----------------------------------------------------------------------
   as fix dt/reset: the elapsed time is brought up to date before the step changes
------------------------------------------------------------------------- */

void FixRockTimestep::reset_timestep(double dt)
{
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  if (force->pair) force->pair->reset_dt();
  for (auto &ifix : modify->get_fix_list()) ifix->reset_dt();
  output->reset_dt();
}

/* ----------------------------------------------------------------------
   min over the rigid clumps with a member in the group of the body's critical step: mass M,
   disc inertia about the mass centroid X, kt of all members' external interactions (those
   inside a clump are excluded from the neighbor list and never bonded), kr about X
------------------------------------------------------------------------- */

double FixRockTimestep::clumps_critical_dt(int clumpbits)
{
  const int nlocal = atom->nlocal;
  double **x = atom->x;
  const double *rmass = atom->rmass;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const tagint *mol = atom->molecule;
  const imageint *image = atom->image;

  tagint mymax = 0, maxmol = 0;
  for (int i = 0; i < nlocal; i++)
    if ((mask[i] & clumpbits) && mol[i] > mymax) mymax = mol[i];
  MPI_Allreduce(&mymax, &maxmol, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (maxmol <= 0) return std::numeric_limits<double>::infinity();
  const size_t n = (size_t) maxmol + 1;

  // mass and centroid (unwrapped) of each clump, its members in the group
  const ROCKDEM_LMP::ClumpCentroids c =
      ROCKDEM_LMP::clump_centroids(lmp, mol, maxmol, clumpbits, groupbit);

  // inertia about the centroid, kt, kr about the centroid
  std::vector<double> loc2(3 * n, 0.0), sum2(3 * n, 0.0);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & clumpbits) || mol[i] <= 0) continue;
    const size_t m = (size_t) mol[i];
    double xu[3];
    domain->unmap(x[i], image[i], xu);
    const double dx = xu[0] - c.xc[m];
    const double dy = xu[1] - c.yc[m];
    loc2[3 * m] += ROCKDEM::disc_member_izz(rmass[i], radius[i], dx, dy);
    loc2[3 * m + 1] += k[i][ROCKDEM::K_T];
    loc2[3 * m + 2] += ROCKDEM::rotational_stiffness_about(k[i], dx, dy);
  }
  MPI_Allreduce(loc2.data(), sum2.data(), (int) (3 * n), MPI_DOUBLE, MPI_SUM, world);

  double dtmin = std::numeric_limits<double>::infinity();
  for (size_t m = 1; m < n; m++) {
    if (c.mass[m] <= 0.0) continue;
    nbodies++;
    if (c.counted[m] <= 0.0) continue;
    dtmin = std::fmin(
        dtmin, ROCKDEM::body_critical_dt(c.mass[m], sum2[3 * m], sum2[3 * m + 1], sum2[3 * m + 2]));
  }
  return dtmin;
}

/* ---------------------------------------------------------------------- */

double FixRockTimestep::compute_scalar()
{
  return safety * dt_crit;
}

/* ----------------------------------------------------------------------
   1 = critical step before the safety factor, 2 = timestep / critical step
------------------------------------------------------------------------- */

double FixRockTimestep::compute_vector(int n)
{
  if (n == 0) return dt_crit;
  return dt_crit > 0.0 ? update->dt / dt_crit : 0.0;
}

/* ---------------------------------------------------------------------- */

int FixRockTimestep::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int c = 0; c < ROCKDEM::K_NUM; c++) buf[m++] = k[i][c];
  return m;
}

/* ---------------------------------------------------------------------- */

void FixRockTimestep::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int c = 0; c < ROCKDEM::K_NUM; c++) k[list[i]][c] += buf[m++];
}

/* ---------------------------------------------------------------------- */

double FixRockTimestep::memory_usage()
{
  return (double) ROCKDEM::K_NUM * nmax * sizeof(double);
}
