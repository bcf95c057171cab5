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

namespace LAMMPS_NS {

// fix rigid/small whose body force and torque get PFC local damping (doc/physics.md section 6:
// "for a clump it acts on the body, not on member disks one by one")
class FixRockRigid : public FixRigidSmall {
 public:
  FixRockRigid(class LAMMPS *, int, char **);
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;

 protected:
  void compute_forces_and_torques() override;

 private:
  double alpha, alpha2;    // all bodies; those whose owning atom is in group2bit
  int group2bit;
  bool planar;    // integrate planar: turn about z only (no quaternion iteration)
  void damp_bodies();
  void planar_kick(Body *);
};

}    // namespace LAMMPS_NS

#endif
#endif
