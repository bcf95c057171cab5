/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: finding the styles that report interactions
   (rock_interactions.h) through extract(), the sub-styles of hybrid styles included.
------------------------------------------------------------------------- */

#include "rock_interactions.h"

#include "bond.h"
#include "bond_hybrid.h"
#include "fix.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "pair.h"

#include <cstring>

using namespace LAMMPS_NS;

namespace {
template <class Style> RockInteractions *handle(Style *s)
{
  int dim = 0;
  return s ? static_cast<RockInteractions *>(s->extract(RockInteractions::EXTRACT, dim)) : nullptr;
}
}    // namespace

RockInteractionSources LAMMPS_NS::find_rock_interactions(LAMMPS *lmp)
{
  RockInteractionSources out;
  Force *force = lmp->force;
  // pair hybrid's extract asks its sub-styles; bond hybrid's does not, so ask them here
  out.contacts = handle(force->pair);
  if (force->bond && force->bond_style && strcmp(force->bond_style, "hybrid") == 0) {
    auto *hybrid = static_cast<BondHybrid *>(force->bond);
    for (int m = 0; m < hybrid->nstyles && !out.bonds; m++) out.bonds = handle(hybrid->styles[m]);
  } else {
    out.bonds = handle(force->bond);
  }
  for (auto *ifix : lmp->modify->get_fix_list())
    if (auto *src = handle(ifix)) out.fixes.push_back(src);
  return out;
}
