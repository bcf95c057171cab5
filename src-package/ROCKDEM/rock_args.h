/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: numeric arguments of the styles and commands.
------------------------------------------------------------------------- */

#ifndef LMP_ROCK_ARGS_H
#define LMP_ROCK_ARGS_H

#include "error.h"
#include "lammps.h"
#include "utils.h"

#include "physics/contact.h"

#include <cmath>
#include <string>

namespace ROCKDEM_LMP {

// utils::numeric (which refuses nan, inf and words), refusing magnitudes above
// ROCKDEM::ARG_MAX too: 1e308 passes the parser and overflows forces, energies and the
// critical step to inf, and the run goes on to NaN. `style` names the style in the error.
inline double numeric(const char *file, int line, const char *str, LAMMPS_NS::LAMMPS *lmp,
                      const char *style)
{
  // LAMMPS's own message for nan, inf or a word names neither the style nor the range
  if (!str || !LAMMPS_NS::utils::is_double(str))
    lmp->error->all(file, line, "{}: argument '{}' is not a number (valid: a finite number, "
                    "magnitude <= {:g})", style, str ? str : "(missing)", ROCKDEM::ARG_MAX);
  const double v = LAMMPS_NS::utils::numeric(file, line, str, false, lmp);
  if (std::fabs(v) > ROCKDEM::ARG_MAX)
    lmp->error->all(file, line, "{}: argument '{}' is out of range (valid: magnitude <= {:g})",
                    style, str, ROCKDEM::ARG_MAX);
  return v;
}

}    // namespace ROCKDEM_LMP

#endif
