/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: quasi-static loading control on the mean force ratio.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(rock/quasistatic,FixRockQuasistatic);
// clang-format on
#else

#ifndef LMP_FIX_ROCK_QUASISTATIC_H
#define LMP_FIX_ROCK_QUASISTATIC_H

#include "fix.h"

#include "physics/loadrate.h"
#include "rock_interactions.h"

namespace LAMMPS_NS {

class FixRockQuasistatic : public Fix {
 public:
  FixRockQuasistatic(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 private:
  double measure();

  ROCKDEM::RateParams params;
  double factor;    // current speed factor (the scalar)
  double last;      // force ratio at the last check
  double checks;    // checks so far
  int rigidbits;    // groups of the rigid fixes: their members are summed per clump
  RockInteractionSources sources;
};

}    // namespace LAMMPS_NS

#endif
#endif
