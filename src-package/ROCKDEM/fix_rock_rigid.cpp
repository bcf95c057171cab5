/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: fix rock/rigid.

   fix ID group rock/rigid damping alpha [damping/group GROUP alpha2] <fix rigid/small arguments>
   e.g.  fix rb clumped rock/rigid damping 0.7 molecule infile clumps.rigid
         fix rb bodies rock/rigid damping 0.7 damping/group platen 0.0 molecule infile b.rigid

   Upstream fix rigid/small with one addition: after the member forces and torques are
   summed into each body, the body force and torque are damped with the PFC local law
   F - alpha |F| sign(v) per component (torque with the body's angular velocity). Use it with
   fix rock/damping on the free disks only, so that no disk is damped twice. damping/group gives
the bodies whose owning atom is in GROUP their own coefficient (e.g. an undamped loading
platen among damped clumps: LAMMPS allows only one rigid fix with a granular pair style).
------------------------------------------------------------------------- */

#include "fix_rock_rigid.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "math_extra.h"
#include "memory.h"

#include "physics/dynamics.h"
#include "rock_args.h"
#include "rock_gather.h"

#include "RIGID/rigid_const.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

static constexpr double SIGN_UNKNOWN = 2.0;

static inline double sgn(double v)
{
  return (v > 0.0) ? 1.0 : ((v < 0.0) ? -1.0 : 0.0);
}

namespace {
std::vector<char *> args_tmp;
double alpha_tmp, alpha2_tmp;
std::string group2_tmp;
bool planar_tmp;

double damping_value(const char *word, const char *what, Error *error, LAMMPS *lmp)
{
  const double a = ROCKDEM_LMP::numeric(FLERR, word, lmp, "Fix rock/rigid");
  if (a < 0.0 || a >= 1.0)
    error->all(FLERR, "Fix rock/rigid: {} must be in [0, 1), got {}", what, a);
  return a;
}

// index of the first fix rigid/small word: after "damping alpha" and the optional
// "damping/group GROUP alpha2" and "integrate STYLE" (no side effects: the base-class
// arguments may be evaluated in any order)
int first_base_word(int narg, char **arg)
{
  int i = 5;
  while (i < narg) {
    if (strcmp(arg[i], "damping/group") == 0)
      i += 3;
    else if (strcmp(arg[i], "integrate") == 0)
      i += 2;
    else
      break;
  }
  return std::min(i, narg);
}

int nstrip(int narg, char **arg)
{
  return narg > 5 ? first_base_word(narg, arg) - 3 : 2;
}

// the arguments for fix rigid/small: our keywords taken out
char **strip_damping(int narg, char **arg, Error *error, LAMMPS *lmp)
{
  if (narg < 6 || strcmp(arg[3], "damping") != 0)
    error->all(FLERR,
               "Fix rock/rigid: expected 'fix ID group rock/rigid damping alpha bodystyle ...'");
  alpha_tmp = damping_value(arg[4], "damping alpha", error, lmp);
  group2_tmp.clear();
  alpha2_tmp = alpha_tmp;
  planar_tmp = false;
  int i = 5;
  while (i < narg) {
    if (strcmp(arg[i], "damping/group") == 0) {
      if (i + 3 > narg)
        error->all(FLERR,
                   "Fix rock/rigid: expected 'damping/group GROUP alpha2' before the "
                   "bodystyle");
      group2_tmp = arg[i + 1];
      alpha2_tmp = damping_value(arg[i + 2], "damping/group alpha2", error, lmp);
      i += 3;
    } else if (strcmp(arg[i], "integrate") == 0) {
      if (i + 2 > narg)
        error->all(FLERR,
                   "Fix rock/rigid: expected 'integrate planar|quaternion' before the "
                   "bodystyle");
      if (strcmp(arg[i + 1], "planar") == 0)
        planar_tmp = true;
      else if (strcmp(arg[i + 1], "quaternion") != 0)
        error->all(FLERR, "Fix rock/rigid: integrate must be planar or quaternion, got '{}'",
                   arg[i + 1]);
      i += 2;
    } else
      break;
  }
  if (i >= narg) error->all(FLERR, "Fix rock/rigid: expected a bodystyle after the keywords");
  args_tmp.clear();
  for (int k = 0; k < narg; k++)
    if (k < 3 || k >= i) args_tmp.push_back(arg[k]);
  return args_tmp.data();
}
}    // namespace

FixRockRigid::FixRockRigid(LAMMPS *lmp, int narg, char **arg) :
    FixRigidSmall(lmp, narg - nstrip(narg, arg), strip_damping(narg, arg, lmp->error, lmp)),
    alpha(alpha_tmp), alpha2(alpha2_tmp), group2bit(0), planar(planar_tmp)
{
  if (planar && domain->dimension != 2)
    error->all(FLERR, "Fix rock/rigid: integrate planar needs a 2d simulation (dimension 2)");
  if (!group2_tmp.empty()) {
    const int ig = group->find(group2_tmp);
    if (ig < 0)
      error->all(FLERR, "Fix rock/rigid: damping/group group {} does not exist", group2_tmp);
    group2bit = group->bitmask[ig];
  }
  // the base constructor grew its own arrays only (no virtual dispatch there)
  FixRockRigid::grow_arrays(atom->nmax);
  for (int i = 0; i < atom->nlocal; i++) bsign[i][0] = bsign[i][1] = bsign[i][2] = SIGN_UNKNOWN;
  restart_global = 1;
}

FixRockRigid::~FixRockRigid()
{
  memory->destroy(bsign);
}

/* ---------------------------------------------------------------------- */

void FixRockRigid::setup(int vflag)
{
  // rigid/small sums the body forces here, before the setup of the fixes defined after it
  // (the walls) has added theirs: the first half-kick would miss the platen forces, a kick to
  // the specimen at every run start. The first step sums them again from the complete forces.
  FixRigidSmall::setup(vflag);
  apply_restart_signs();
  damp_bodies(true);
  resum_forces = true;
}

/* ----------------------------------------------------------------------
   fix_modify ID rebuild: the next run setup derives the bodies from their members and the
   infile again, as a fix made after read_restart does at its first setup. A deck that saves a
   checkpoint and runs on does this so that it continues exactly as a run resumed from that
   checkpoint (rigid/small keeps the bodies it derived once otherwise: the same to round-off)
------------------------------------------------------------------------- */

int FixRockRigid::modify_param(int narg, char **arg)
{
  if (strcmp(arg[0], "rebuild") == 0) {
    rebuild = true;
    return 1;
  }
  return FixRigidSmall::modify_param(narg, arg);
}

void FixRockRigid::setup_pre_neighbor()
{
  if (!rebuild) {
    FixRigidSmall::setup_pre_neighbor();
    return;
  }
  rebuild = false;
  setup_bodies_static();
  if (!inpfile) setup_bodies_dynamic();
  setupflag = 1;
}

/* ----------------------------------------------------------------------
   the body forces of the setup, now with every fix's contribution, damped with the signs of
   the last real step (the full-step velocity of the setup is not the half-step one it saw)
------------------------------------------------------------------------- */

void FixRockRigid::setup_forces()
{
  resum_forces = false;
  FixRigidSmall::compute_forces_and_torques();
  if (domain->dimension == 2) enforce2d();
  damp_bodies(true);
}

/* ---------------------------------------------------------------------- */

void FixRockRigid::compute_forces_and_torques()
{
  FixRigidSmall::compute_forces_and_torques();
  damp_bodies(false);
}

/* ---------------------------------------------------------------------- */

void FixRockRigid::damp_bodies(bool use_stored)
{
  for (int ibody = 0; ibody < nlocal_body; ibody++) {
    Body *b = &body[ibody];
    const double a = (group2bit && (atom->mask[b->ilocal] & group2bit)) ? alpha2 : alpha;
    double *s = bsign[b->ilocal];
    if (!use_stored || s[0] == SIGN_UNKNOWN) {
      s[0] = sgn(b->vcm[0]);
      s[1] = sgn(b->vcm[1]);
      s[2] = sgn(b->omega[2]);
    }
    b->fcm[0] = ROCKDEM::local_damping(b->fcm[0], s[0], a);
    b->fcm[1] = ROCKDEM::local_damping(b->fcm[1], s[1], a);
    b->torque[2] = ROCKDEM::local_damping(b->torque[2], s[2], a);
  }
}

/* ----------------------------------------------------------------------
   the damping signs travel with the body's owning atom (rigid/small's own arrays first)
------------------------------------------------------------------------- */

void FixRockRigid::grow_arrays(int nmax)
{
  FixRigidSmall::grow_arrays(nmax);
  memory->grow(bsign, nmax, 3, "rock/rigid:bsign");
}

void FixRockRigid::copy_arrays(int i, int j, int delflag)
{
  FixRigidSmall::copy_arrays(i, j, delflag);
  for (int k = 0; k < 3; k++) bsign[j][k] = bsign[i][k];
}

void FixRockRigid::set_arrays(int i)
{
  FixRigidSmall::set_arrays(i);
  bsign[i][0] = bsign[i][1] = bsign[i][2] = SIGN_UNKNOWN;
}

int FixRockRigid::pack_exchange(int i, double *buf)
{
  int m = FixRigidSmall::pack_exchange(i, buf);
  for (int k = 0; k < 3; k++) buf[m++] = bsign[i][k];
  return m;
}

int FixRockRigid::unpack_exchange(int nlocal, double *buf)
{
  int m = FixRigidSmall::unpack_exchange(nlocal, buf);
  for (int k = 0; k < 3; k++) bsign[nlocal][k] = buf[m++];
  return m;
}

/* ----------------------------------------------------------------------
   restart: the signs of every body by its molecule ID (a body rebuilt from a restart may get
   another owning atom, on another rank); the first setup after it gives them to the bodies
------------------------------------------------------------------------- */

void FixRockRigid::write_restart(FILE *fp)
{
  std::vector<double> mine, all;
  const tagint *molecule = atom->molecule;
  for (int ibody = 0; ibody < nlocal_body; ibody++) {
    const int i = body[ibody].ilocal;
    mine.push_back(static_cast<double>(molecule[i]));
    for (int k = 0; k < 3; k++) mine.push_back(bsign[i][k]);
  }
  const int n = ROCKDEM_LMP::gather_records(lmp, mine, 4, all);
  if (comm->me != 0) return;
  all.resize(4 * static_cast<size_t>(n));
  all.insert(all.begin(), static_cast<double>(n));    // the count first
  int size = static_cast<int>(all.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(all.data(), sizeof(double), all.size(), fp);
}

void FixRockRigid::restart(char *buf)
{
  const auto *s = reinterpret_cast<double *>(buf);
  const auto n = static_cast<bigint>(s[0]);
  restart_signs.clear();
  for (bigint b = 0; b < n; b++) {
    const double *r = s + 1 + 4 * b;
    restart_signs[static_cast<tagint>(r[0])] = {r[1], r[2], r[3]};
  }
}

// the restart's signs to the bodies now defined (once, at the first setup after it)
void FixRockRigid::apply_restart_signs()
{
  if (restart_signs.empty()) return;
  const tagint *molecule = atom->molecule;
  for (int ibody = 0; ibody < nlocal_body; ibody++) {
    const int i = body[ibody].ilocal;
    const auto it = restart_signs.find(molecule[i]);
    if (it != restart_signs.end())
      for (int k = 0; k < 3; k++) bsign[i][k] = it->second[k];
  }
  restart_signs.clear();
}

double FixRockRigid::memory_usage()
{
  return FixRigidSmall::memory_usage() + 3.0 * atom->nmax * sizeof(double);
}

/* ----------------------------------------------------------------------
   integrate planar: clumps of coplanar disks turn about z only, so the body step needs
   omega_z = L_z / I_zz and one exact rotation of the quaternion, not fix rigid/small's 3D
   Richardson iteration; the rest (members' positions and velocities, communication, virial)
   is rigid/small's own
------------------------------------------------------------------------- */

// half-step kick of L_z and the angular velocity it gives (about z only)
void FixRockRigid::planar_kick(Body *b)
{
  b->angmom[2] += dtf * b->torque[2];
  b->omega[0] = b->omega[1] = 0.0;
  b->omega[2] =
      b->angmom[2] * ROCKDEM::planar_inverse_izz(b->ex_space, b->ey_space, b->ez_space, b->inertia);
}

/* ---------------------------------------------------------------------- */

void FixRockRigid::initial_integrate(int vflag)
{
  if (resum_forces) setup_forces();
  if (!planar) {
    FixRigidSmall::initial_integrate(vflag);
    return;
  }
  for (int ibody = 0; ibody < nlocal_body; ibody++) {
    Body *b = &body[ibody];
    const double dtfm = dtf / b->mass;
    for (int d = 0; d < 3; d++) {
      b->vcm[d] += dtfm * b->fcm[d];
      b->xcm[d] += dtv * b->vcm[d];
    }
    planar_kick(b);
    ROCKDEM::planar_rotate_quat(b->quat, dtv * b->omega[2]);
    MathExtra::q_to_exyz(b->quat, b->ex_space, b->ey_space, b->ez_space);
  }
  v_init(vflag);
  commflag = RigidConst::INITIAL;
  comm->forward_comm(this, 29);
  set_xv();
}

/* ---------------------------------------------------------------------- */

void FixRockRigid::final_integrate()
{
  if (!planar) {
    FixRigidSmall::final_integrate();
    return;
  }
  if (!earlyflag) compute_forces_and_torques();
  enforce2d();
  for (int ibody = 0; ibody < nlocal_body; ibody++) {
    Body *b = &body[ibody];
    const double dtfm = dtf / b->mass;
    for (int d = 0; d < 3; d++) b->vcm[d] += dtfm * b->fcm[d];
    planar_kick(b);
  }
  commflag = RigidConst::FINAL;
  comm->forward_comm(this, 10);
  set_v();
}
