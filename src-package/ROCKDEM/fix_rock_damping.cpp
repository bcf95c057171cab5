/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: PFC local damping (doc/physics.md section 6).
   Per degree of freedom F <- F - alpha |F| sign(v), sign(0) = 0, and the same for the
   torque with omega. Unlike upstream fix damping/cundall, a disk at rest is not damped,
   and a second run or a restarted run continues exactly (setup reuses the last signs).
   With energy yes the scalar is the energy dissipated so far (the energy balance of bench/stability.py): the
   damping force of each step, kept from post_force, times the full-step velocity at the end
   of the step (the pairing for which velocity Verlet's work sums are exact).
------------------------------------------------------------------------- */

#include "fix_rock_damping.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "update.h"

#include "physics/dynamics.h"
#include "rock_args.h"
#include "rock_peratom.h"

#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr double UNKNOWN = 2.0;

static inline double sgn(double v)
{
  return (v > 0.0) ? 1.0 : ((v < 0.0) ? -1.0 : 0.0);
}

/* ----------------------------------------------------------------------
   fix ID group rock/damping alpha [rotation alpha_rot]
------------------------------------------------------------------------- */

FixRockDamping::FixRockDamping(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), vsign(nullptr), energy(0), nmax_fd(0), fd(nullptr), dissipated(0.0)
{
  restart_peratom = 1;
  restart_global = 1;
  create_attribute = 1;
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix rock/damping (alpha)", error);
  alpha = ROCKDEM_LMP::numeric(FLERR, arg[3], lmp, "Fix rock/damping");
  if (alpha < 0.0 || alpha >= 1.0)
    error->all(FLERR, "Fix rock/damping: alpha must be in [0, 1), got {}", alpha);
  alpha_rot = alpha;
  int iarg = 4;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "rotation") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rock/damping rotation", error);
      alpha_rot = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "Fix rock/damping");
      if (alpha_rot < 0.0 || alpha_rot >= 1.0)
        error->all(FLERR, "Fix rock/damping: rotation alpha must be in [0, 1), got {}", alpha_rot);
      iarg += 2;
    } else if (strcmp(arg[iarg], "energy") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rock/damping energy", error);
      const std::string val = arg[iarg + 1];
      if (val != "yes" && val != "no")
        error->all(FLERR, "Fix rock/damping energy: expected yes or no, got '{}'", val);
      energy = val == "yes" ? 1 : 0;
      iarg += 2;
    } else {
      error->all(FLERR, "Fix rock/damping: unknown keyword '{}' (valid: rotation, energy)",
                 arg[iarg]);
    }
  }
  if (energy) {
    scalar_flag = 1;
    global_freq = 1;
    extscalar = 1;
  }
  if (!atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix rock/damping requires atom attributes omega and torque");

  FixRockDamping::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

/* ---------------------------------------------------------------------- */

FixRockDamping::~FixRockDamping()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(vsign);
  memory->destroy(fd);
}

/* ---------------------------------------------------------------------- */

int FixRockDamping::setmask()
{
  return energy ? (POST_FORCE | END_OF_STEP) : POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixRockDamping::init()
{
  if (domain->dimension != 2)
    error->all(FLERR, "Fix rock/damping requires a 2d simulation (dimension 2)");
}

/* ---------------------------------------------------------------------- */

void FixRockDamping::setup(int)
{
  damp(true);
}

/* ---------------------------------------------------------------------- */

void FixRockDamping::post_force(int)
{
  damp(false);
}

/* ----------------------------------------------------------------------
   on real steps the velocity is the half-step one; at setup it is the full-step one,
   so setup damps with the signs the last real step used, where they are known
------------------------------------------------------------------------- */

void FixRockDamping::damp(bool use_stored)
{
  double **f = atom->f;
  double **v = atom->v;
  double **torque = atom->torque;
  double **omega = atom->omega;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  if (energy && atom->nmax > nmax_fd) {
    nmax_fd = atom->nmax;
    memory->destroy(fd);
    memory->create(fd, nmax_fd, 3, "rock/damping:fd");
  }
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) {
      if (energy) fd[i][0] = fd[i][1] = fd[i][2] = 0.0;
      continue;
    }
    double *s = vsign[i];
    if (!use_stored || s[0] == UNKNOWN) {
      s[0] = sgn(v[i][0]);
      s[1] = sgn(v[i][1]);
      s[2] = sgn(omega[i][2]);
    }
    if (energy) {
      // the undamped values: end_of_step pairs them with the full-step velocity
      fd[i][0] = f[i][0];
      fd[i][1] = f[i][1];
      fd[i][2] = torque[i][2];
    }
    f[i][0] = ROCKDEM::local_damping(f[i][0], s[0], alpha);
    f[i][1] = ROCKDEM::local_damping(f[i][1], s[1], alpha);
    torque[i][2] = ROCKDEM::local_damping(torque[i][2], s[2], alpha_rot);
  }
}

/* ----------------------------------------------------------------------
   energy yes: the work the damping forces of this step took out (full-step velocities)
------------------------------------------------------------------------- */

void FixRockDamping::end_of_step()
{
  double **v = atom->v;
  double **omega = atom->omega;
  const int *mask = atom->mask;
  const double dt = update->dt;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double *s = vsign[i];
    dissipated += ROCKDEM::local_damping_dissipation(fd[i][0], s[0], alpha, v[i][0], dt) +
        ROCKDEM::local_damping_dissipation(fd[i][1], s[1], alpha, v[i][1], dt) +
        ROCKDEM::local_damping_dissipation(fd[i][2], s[2], alpha_rot, omega[i][2], dt);
  }
}

/* ---------------------------------------------------------------------- */

double FixRockDamping::compute_scalar()
{
  double all = 0.0;
  MPI_Allreduce(&dissipated, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ----------------------------------------------------------------------
   global state: the dissipated energy (kept on rank 0 after a restart)
------------------------------------------------------------------------- */

void FixRockDamping::write_restart(FILE *fp)
{
  double all = 0.0;
  MPI_Allreduce(&dissipated, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me != 0) return;
  int size = sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(&all, sizeof(double), 1, fp);
}

void FixRockDamping::restart(char *buf)
{
  dissipated = comm->me == 0 ? ((double *) buf)[0] : 0.0;
}

/* ---------------------------------------------------------------------- */

void FixRockDamping::grow_arrays(int nmax)
{
  memory->grow(vsign, nmax, 3, "rock/damping:vsign");
}

/* ---------------------------------------------------------------------- */

void FixRockDamping::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < 3; k++) vsign[j][k] = vsign[i][k];
}

/* ---------------------------------------------------------------------- */

void FixRockDamping::set_arrays(int i)
{
  vsign[i][0] = vsign[i][1] = vsign[i][2] = UNKNOWN;
}

/* ---------------------------------------------------------------------- */

int FixRockDamping::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < 3; k++) buf[k] = vsign[i][k];
  return 3;
}

/* ---------------------------------------------------------------------- */

int FixRockDamping::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < 3; k++) vsign[nlocal][k] = buf[k];
  return 3;
}

/* ---------------------------------------------------------------------- */

int FixRockDamping::pack_restart(int i, double *buf)
{
  return ROCKDEM_LMP::pack_peratom_restart(buf, vsign[i], 3);
}

/* ---------------------------------------------------------------------- */

void FixRockDamping::unpack_restart(int nlocal, int nth)
{
  ROCKDEM_LMP::unpack_peratom_restart(atom->extra[nlocal], nth, vsign[nlocal], 3);
}

/* ---------------------------------------------------------------------- */

int FixRockDamping::size_restart(int)
{
  return 4;
}

/* ---------------------------------------------------------------------- */

int FixRockDamping::maxsize_restart()
{
  return 4;
}

/* ---------------------------------------------------------------------- */

double FixRockDamping::memory_usage()
{
  return 3.0 * atom->nmax * sizeof(double) + 3.0 * nmax_fd * sizeof(double);
}
