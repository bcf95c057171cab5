/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: plugin registration. The styles keep their usual
   *Style(...) blocks, so the same sources also build into LAMMPS as a package.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "bond_rock_pbond.h"
#include "compute_rock_circle.h"
#include "fix_rock_bond_history.h"
#include "fix_rock_crack.h"
#include "fix_rock_damping.h"
#include "fix_rock_loadratio.h"
#include "fix_rock_norotate.h"
#include "fix_rock_peak.h"
#include "fix_rock_quasistatic.h"
#include "fix_rock_rigid.h"
#include "fix_rock_timestep.h"
#include "fix_rock_wall.h"
#include "pair_rock_contact.h"
#include "rock_bonds.h"
#include "rock_checkpoint.h"
#include "rock_clump.h"
#include "rock_floaters.h"

using namespace LAMMPS_NS;

template <class T> static Bond *make_bond(LAMMPS *lmp) { return new T(lmp); }
template <class T> static Pair *make_pair(LAMMPS *lmp) { return new T(lmp); }
template <class T> static Command *make_command(LAMMPS *lmp) { return new T(lmp); }
template <class T> static Compute *make_compute(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
template <class T> static Fix *make_fix(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}

static void add(lammpsplugin_regfunc reg, void *lmp, void *handle, const char *style,
                const char *name, const char *info, void *creator, bool v2)
{
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = style;
  plugin.name = name;
  plugin.info = info;
  plugin.author = "ROCKDEM developers";
  if (v2)
    plugin.creator.v2 = (lammpsplugin_factory2 *) creator;
  else
    plugin.creator.v1 = (lammpsplugin_factory1 *) creator;
  plugin.handle = handle;
  (*reg)(&plugin, lmp);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  add(reg, lmp, handle, "bond", "rock/pbond", "ROCKDEM 2D parallel bond",
      (void *) &make_bond<BondRockPBond>, false);
  add(reg, lmp, handle, "pair", "rock/contact", "ROCKDEM 2D linear contact",
      (void *) &make_pair<PairRockContact>, false);
  add(reg, lmp, handle, "fix", "ROCK_BOND_HISTORY", "ROCKDEM per-bond history (internal)",
      (void *) &make_fix<FixRockBondHistory>, true);
  add(reg, lmp, handle, "command", "rock/bonds", "ROCKDEM bond installation by surface gap",
      (void *) &make_command<RockBonds>, false);
  add(reg, lmp, handle, "command", "rock/checkpoint", "ROCKDEM checkpoint and resume",
      (void *) &make_command<RockCheckpoint>, false);
  add(reg, lmp, handle, "fix", "rock/crack", "ROCKDEM crack log",
      (void *) &make_fix<FixRockCrack>, true);
  add(reg, lmp, handle, "fix", "rock/damping", "ROCKDEM local damping",
      (void *) &make_fix<FixRockDamping>, true);
  add(reg, lmp, handle, "fix", "rock/wall", "ROCKDEM 2D polyline wall with servo",
      (void *) &make_fix<FixRockWall>, true);
  add(reg, lmp, handle, "fix", "rock/loadratio", "ROCKDEM load-ratio control",
      (void *) &make_fix<FixRockLoadRatio>, true);
  add(reg, lmp, handle, "fix", "rock/rigid", "ROCKDEM rigid clumps with body-level damping",
      (void *) &make_fix<FixRockRigid>, true);
  add(reg, lmp, handle, "fix", "rock/norotate", "ROCKDEM rotation suppression",
      (void *) &make_fix<FixRockNoRotate>, true);
  add(reg, lmp, handle, "fix", "rock/peak", "ROCKDEM peak of a sampled record",
      (void *) &make_fix<FixRockPeak>, true);
  add(reg, lmp, handle, "fix", "rock/quasistatic",
      "ROCKDEM quasi-static loading control on the mean force ratio",
      (void *) &make_fix<FixRockQuasistatic>, true);
  add(reg, lmp, handle, "command", "rock/clump", "ROCKDEM clumps and clusters by stamping",
      (void *) &make_command<RockClump>, false);
  add(reg, lmp, handle, "command", "rock/floaters", "ROCKDEM floater elimination by growth",
      (void *) &make_command<RockFloaters>, false);
  add(reg, lmp, handle, "fix", "rock/timestep", "ROCKDEM critical time step",
      (void *) &make_fix<FixRockTimestep>, true);
  add(reg, lmp, handle, "compute", "rock/circle", "ROCKDEM measurement circles",
      (void *) &make_compute<ComputeRockCircle>, true);
}
