/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: critical time step report.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(rock/timestep,FixRockTimestep);
// clang-format on
#else

#ifndef LMP_FIX_ROCK_TIMESTEP_H
#define LMP_FIX_ROCK_TIMESTEP_H

#include "fix.h"
#include "rock_interactions.h"

namespace LAMMPS_NS {

class FixRockTimestep : public Fix {
 public:
  FixRockTimestep(class LAMMPS *, int, char **);
  ~FixRockTimestep() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 private:
  enum { ERROR, REDUCE, WARN };
  double safety;
  double dt_crit;    // min over bodies of min(sqrt(m/kt), sqrt(I/kr)), before the safety factor
  int every;         // re-evaluate dt_crit every this many steps (0 = at setup only)
  int check;         // check the disks for non-finite values and runaways every this many steps
  int action;        // what a timestep above dt_crit does
  int warned_crit;    // action warn: the critical step was exceeded (warned once a run)
  int nmax;
  double **k;    // per atom: ROCKDEM::StiffnessSum sums of its contacts and bonds
  int nbodies;   // rigid clumps in the last evaluation
  RockInteractionSources sources;    // the styles that report their stiffness

  void evaluate(bool report);
  void check_disks();
  void reset_timestep(double);
  double clumps_critical_dt(int clumpbits);
};

}    // namespace LAMMPS_NS

#endif
#endif
