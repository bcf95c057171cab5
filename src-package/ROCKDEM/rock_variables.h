/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: results of the setup commands as internal variables.
------------------------------------------------------------------------- */

#ifndef LMP_ROCK_VARIABLES_H
#define LMP_ROCK_VARIABLES_H

#include "input.h"
#include "lammps.h"
#include "variable.h"

#include <string>

namespace ROCKDEM_LMP {

// define an internal variable, or give an existing one a new value: LAMMPS 4Feb2025's
// "variable NAME internal VALUE" on an existing internal variable stores the value in the
// wrong slot, so a command called twice would report its first result again
inline void set_internal(LAMMPS_NS::LAMMPS *lmp, const std::string &name, double value)
{
  auto *var = lmp->input->variable;
  const int ivar = var->find(name.c_str());
  if (ivar >= 0 && var->internalstyle(ivar))
    var->internal_set(ivar, value);
  else
    var->set(fmt::format("{} internal {:.17g}", name, value));
}

}    // namespace ROCKDEM_LMP

#endif
