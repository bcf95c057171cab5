/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: rock/bonds command.

   rock/bonds group1 group2 btype gap G [clumps yes/no] [balance yes/no]

   Bonds every pair of disks (one in each group) whose surface gap r - R1 - R2 is below G
   (doc/physics.md section 9, step 5: "a small fraction of Rmin"), unless the two are already
   bonded or, with clumps yes (the default when atoms carry molecule IDs), belong to one
   clump (same molecule ID > 0). With balance yes (newton_bond on) a bond is stored on the disk
   from which it points into the upper half plane, not on the lower tag, so each disk stores
   about half its bonds (3 on a hex lattice) and extra/bond/per/atom can be halved. Unlike
   create_bonds many, the criterion is the gap between surfaces, so disks of any radii are
   treated alike, and it runs with any special weights.
------------------------------------------------------------------------- */

#include "rock_bonds.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "rock_args.h"
#include "special.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   a full neighbor list of the current positions, built outside a run
------------------------------------------------------------------------- */

NeighList *RockBonds::full_list(double gap)
{
  neighbor->add_request(this, "rock/bonds", NeighConst::REQ_FULL);
  lmp->init();
  if (gap > neighbor->skin)
    error->all(FLERR, "rock/bonds: gap {} exceeds the neighbor skin {}; raise the skin", gap,
               neighbor->skin);

  if (domain->triclinic) domain->x2lamda(atom->nlocal);
  domain->pbc();
  domain->reset_box();
  comm->setup();
  if (neighbor->style) neighbor->setup_bins();
  comm->exchange();
  comm->borders();
  if (domain->triclinic) domain->lamda2x(atom->nlocal + atom->nghost);
  neighbor->build(1);
  auto list = neighbor->find_list(this);
  neighbor->build_one(list);
  return list;
}

/* ----------------------------------------------------------------------
   a bond for every pair of the two groups closer than the gap, stored on its owner
------------------------------------------------------------------------- */

void RockBonds::add_bonds(NeighList *list, int bit1, int bit2, int btype, double gap, bool clumps,
                          bool balance)
{
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  const tagint *mol = atom->molecule;
  double **x = atom->x;
  const double *radius = atom->radius;
  int *num_bond = atom->num_bond;
  int **bond_type = atom->bond_type;
  tagint **bond_atom = atom->bond_atom;
  int **nspecial = atom->nspecial;
  tagint **special = atom->special;
  const int newton_bond = force->newton_bond;

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (tag[i] == tag[j]) continue;
      if (!(((mask[i] & bit1) && (mask[j] & bit2)) || ((mask[i] & bit2) && (mask[j] & bit1))))
        continue;
      if (clumps && mol[i] > 0 && mol[i] == mol[j]) continue;
      // the same arithmetic on both owners of a cross-boundary pair
      const int a = tag[i] < tag[j] ? i : j, b = tag[i] < tag[j] ? j : i;
      const double dx = x[b][0] - x[a][0], dy = x[b][1] - x[a][1], dz = x[b][2] - x[a][2];
      const double r = sqrt(dx * dx + dy * dy + dz * dz);
      if (r - radius[a] - radius[b] >= gap) continue;
      // a bond between coincident disks has no direction: its forces would be NaN
      if (r <= 1e-12 * (radius[a] + radius[b]))
        error->one(FLERR,
                   "rock/bonds: atoms {} and {} are at the same position: they cannot "
                   "be bonded (remove one, or move them apart)",
                   tag[a], tag[b]);
      bool bonded = false;
      for (int k = 0; k < nspecial[i][0]; k++)
        if (special[i][k] == tag[j]) bonded = true;
      if (bonded) continue;
      // the owner: the lower tag, or (balance) the end from which the bond points up; both
      // ranks of a cross-boundary pair see the same signs (a tie dy = 0 is an unshifted y)
      bool a_owns = true;
      if (balance)
        a_owns = dz > 0.0 || (dz == 0.0 && (dy > 0.0 || (dy == 0.0 && dx > 0.0)));
      if (!newton_bond || ((i == a) == a_owns)) {
        if (num_bond[i] == atom->bond_per_atom)
          error->one(FLERR,
                     "rock/bonds: atom {} would exceed {} bonds per atom; raise extra/bond/per/atom",
                     tag[i], atom->bond_per_atom);
        bond_type[i][num_bond[i]] = btype;
        bond_atom[i][num_bond[i]] = tag[j];
        num_bond[i]++;
      }
    }
  }
}

/* ---------------------------------------------------------------------- */

void RockBonds::command(int narg, char **arg)
{
  if (narg < 5) utils::missing_cmd_args(FLERR, "rock/bonds (group1 group2 btype gap G)", error);
  if (domain->box_exist == 0)
    error->all(FLERR, "rock/bonds command before simulation box is defined");
  if (atom->molecular != Atom::MOLECULAR)
    error->all(FLERR, "rock/bonds requires an atom style with bonds");
  if (!atom->radius_flag) error->all(FLERR, "rock/bonds requires atom attribute radius");

  const int g1 = group->find(arg[0]), g2 = group->find(arg[1]);
  if (g1 < 0) error->all(FLERR, "rock/bonds: group {} does not exist", arg[0]);
  if (g2 < 0) error->all(FLERR, "rock/bonds: group {} does not exist", arg[1]);
  const int bit1 = group->bitmask[g1], bit2 = group->bitmask[g2];
  const int btype = utils::inumeric(FLERR, arg[2], false, lmp);
  if (btype <= 0 || btype > atom->nbondtypes)
    error->all(FLERR, "rock/bonds: bond type must be in [1, {}], got {}", atom->nbondtypes, btype);
  if (strcmp(arg[3], "gap") != 0)
    error->all(FLERR, "rock/bonds: expected keyword 'gap' as argument 4, got '{}'", arg[3]);
  const double gap = ROCKDEM_LMP::numeric(FLERR, arg[4], lmp, "rock/bonds");
  if (gap < 0.0) error->all(FLERR, "rock/bonds: gap must be >= 0, got {}", gap);
  int clumps = atom->molecule_flag;
  int balance = 0;
  int iarg = 5;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "clumps") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "rock/bonds clumps", error);
      clumps = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      if (clumps && !atom->molecule_flag)
        error->all(FLERR, "rock/bonds clumps yes needs molecule IDs (atom_style with molecule)");
      iarg += 2;
    } else if (strcmp(arg[iarg], "balance") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "rock/bonds balance", error);
      balance = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else {
      error->all(FLERR, "rock/bonds: unknown keyword '{}' (valid: clumps, balance)", arg[iarg]);
    }
  }
  if (!force->pair) error->all(FLERR, "rock/bonds requires a pair style (for the neighbor list)");

  const bigint nbonds_before = atom->nbonds;
  add_bonds(full_list(gap), bit1, bit2, btype, gap, clumps != 0, balance != 0);
  neighbor->init();

  bigint nb = 0;
  for (int i = 0; i < atom->nlocal; i++) nb += atom->num_bond[i];
  MPI_Allreduce(&nb, &atom->nbonds, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (!force->newton_bond) atom->nbonds /= 2;

  Special sp(lmp);
  sp.build();
  if (comm->me == 0)
    utils::logmesg(lmp, "rock/bonds: added {} bonds (surface gap < {}), total {}\n",
                   atom->nbonds - nbonds_before, gap, atom->nbonds);
}
