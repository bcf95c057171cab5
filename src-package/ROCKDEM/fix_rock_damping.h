/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: PFC local (non-viscous) damping.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(rock/damping,FixRockDamping);
// clang-format on
#else

#ifndef LMP_FIX_ROCK_DAMPING_H
#define LMP_FIX_ROCK_DAMPING_H

#include "fix.h"

namespace LAMMPS_NS {

class FixRockDamping : public Fix {
 public:
  FixRockDamping(class LAMMPS *, int, char **);
  ~FixRockDamping() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;

 private:
  double alpha, alpha_rot;
  // signs of vx, vy, omega_z seen by the last damped step (UNKNOWN before any):
  // setup reuses them, so a second run or a restart continues exactly
  double **vsign;
  int energy;           // keyword energy yes: tally the dissipation
  int nmax_fd;
  double **fd;          // undamped force and torque of this step (energy yes)
  double dissipated;    // this rank's share of the dissipated energy

  void damp(bool use_stored);
};

}    // namespace LAMMPS_NS

#endif
#endif
