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
#include "error.h"
#include "group.h"

#include "physics/dynamics.h"
#include "rock_args.h"

#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {
std::vector<char *> args_tmp;
double alpha_tmp, alpha2_tmp;
std::string group2_tmp;

double damping_value(const char *word, const char *what, Error *error, LAMMPS *lmp)
{
  const double a = ROCKDEM_LMP::numeric(FLERR, word, lmp, "Fix rock/rigid");
  if (a < 0.0 || a >= 1.0)
    error->all(FLERR, "Fix rock/rigid: {} must be in [0, 1), got {}", what, a);
  return a;
}

// how many words the damping keywords take (no side effects: the base-class arguments may be
// evaluated in any order)
int nstrip(int narg, char **arg)
{
  return (narg > 5 && strcmp(arg[5], "damping/group") == 0) ? 5 : 2;
}

// the arguments for fix rigid/small: the damping keywords taken out
char **strip_damping(int narg, char **arg, Error *error, LAMMPS *lmp)
{
  if (narg < 6 || strcmp(arg[3], "damping") != 0)
    error->all(FLERR,
               "Fix rock/rigid: expected 'fix ID group rock/rigid damping alpha bodystyle ...'");
  alpha_tmp = damping_value(arg[4], "damping alpha", error, lmp);
  int first = 5;
  group2_tmp.clear();
  alpha2_tmp = alpha_tmp;
  if (strcmp(arg[5], "damping/group") == 0) {
    if (narg < 9)
      error->all(FLERR, "Fix rock/rigid: expected 'damping/group GROUP alpha2' before the "
                        "bodystyle");
    group2_tmp = arg[6];
    alpha2_tmp = damping_value(arg[7], "damping/group alpha2", error, lmp);
    first = 8;
  }
  args_tmp.clear();
  for (int i = 0; i < narg; i++)
    if (i < 3 || i >= first) args_tmp.push_back(arg[i]);
  return args_tmp.data();
}
}    // namespace

FixRockRigid::FixRockRigid(LAMMPS *lmp, int narg, char **arg) :
    FixRigidSmall(lmp, narg - nstrip(narg, arg), strip_damping(narg, arg, lmp->error, lmp)),
    alpha(alpha_tmp), alpha2(alpha2_tmp), group2bit(0)
{
  if (!group2_tmp.empty()) {
    const int ig = group->find(group2_tmp);
    if (ig < 0)
      error->all(FLERR, "Fix rock/rigid: damping/group group {} does not exist", group2_tmp);
    group2bit = group->bitmask[ig];
  }
}

/* ---------------------------------------------------------------------- */

void FixRockRigid::setup(int vflag)
{
  // the setup sums feed the first half-kick of the run: damp them too
  FixRigidSmall::setup(vflag);
  damp_bodies();
}

/* ---------------------------------------------------------------------- */

void FixRockRigid::compute_forces_and_torques()
{
  FixRigidSmall::compute_forces_and_torques();
  damp_bodies();
}

/* ---------------------------------------------------------------------- */

void FixRockRigid::damp_bodies()
{
  for (int ibody = 0; ibody < nlocal_body; ibody++) {
    Body *b = &body[ibody];
    const double a = (group2bit && (atom->mask[b->ilocal] & group2bit)) ? alpha2 : alpha;
    b->fcm[0] = ROCKDEM::local_damping(b->fcm[0], b->vcm[0], a);
    b->fcm[1] = ROCKDEM::local_damping(b->fcm[1], b->vcm[1], a);
    b->torque[2] = ROCKDEM::local_damping(b->torque[2], b->omega[2], a);
  }
}
