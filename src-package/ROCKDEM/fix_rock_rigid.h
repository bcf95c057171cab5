/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: rigid clumps with body-level local damping.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(rock/rigid,FixRockRigid);
// clang-format on
#else

#ifndef LMP_FIX_ROCK_RIGID_H
#define LMP_FIX_ROCK_RIGID_H

#include "RIGID/fix_rigid_small.h"

#include <array>
#include <unordered_map>

namespace LAMMPS_NS {

// fix rigid/small whose body force and torque get PFC local damping (doc/physics.md section 6:
// "for a clump it acts on the body, not on member disks one by one")
class FixRockRigid : public FixRigidSmall {
 public:
  FixRockRigid(class LAMMPS *, int, char **);
  ~FixRockRigid() override;
  void setup(int) override;
  void setup_pre_neighbor() override;
  int modify_param(int, char **) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

 protected:
  void compute_forces_and_torques() override;

 private:
  double alpha, alpha2;    // all bodies; those whose owning atom is in group2bit
  int group2bit;
  bool planar;    // integrate planar: turn about z only (no quaternion iteration)
  // on each body's owning atom: the signs of vcm_x, vcm_y, omega_z that the last damped step
  // used (unknown before any); setup damps with them, so a second run continues exactly, and
  // restart files keep them by molecule ID, so a run read from one does too
  double **bsign = nullptr;
  std::unordered_map<tagint, std::array<double, 3>> restart_signs;    // read, not yet applied
  void apply_restart_signs();
  bool resum_forces = false;    // the first step of a run sums the body forces again
  bool rebuild = false;         // fix_modify rebuild: the next setup derives the bodies anew
  void damp_bodies(bool use_stored);
  void setup_forces();
  void planar_kick(Body *);
};

}    // namespace LAMMPS_NS

#endif
#endif
