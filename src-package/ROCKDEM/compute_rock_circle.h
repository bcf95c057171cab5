/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: measurement circles (PFC 3.x style).
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(rock/circle,ComputeRockCircle);
// clang-format on
#else

#ifndef LMP_COMPUTE_ROCK_CIRCLE_H
#define LMP_COMPUTE_ROCK_CIRCLE_H

#include "compute.h"
#include "rock_clump_bodies.h"
#include "rock_interactions.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeRockCircle : public Compute {
 public:
  // columns of the global array, one row per circle
  enum {
    C_SXX,
    C_SYY,
    C_SXY,
    C_S1,
    C_S3,
    C_ANGLE,
    C_POROSITY,
    C_COORD,
    C_DVXDX,
    C_DVXDY,
    C_DVYDX,
    C_DVYDY,
    C_NBODY,
    NCOL
  };
  // per-atom accumulators: branch-force tensor, net force, interaction count
  enum { A_BXX, A_BXY, A_BYX, A_BYY, A_FX, A_FY, A_COUNT, NACC };
  // bodies: every atom a free disk; clumps by molecule ID; clumps of rigid fixes (default)
  enum { BODY_ATOM, BODY_MOLECULE, BODY_AUTO };

  ComputeRockCircle(class LAMMPS *, int, char **);
  ~ComputeRockCircle() override;
  void init() override;
  void compute_array() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // called by the force visitor (public for it; not an interface for others)
  void accumulate(RockInteraction kind, int i, int j, double fx, double fy, double cx, double cy);

 private:
  struct Circle {
    double x, y, r;
  };
  std::vector<Circle> circles;
  int bodystyle;
  double thickness;    // < 0: from pair rock/contact (or 1)
  double tvalue;       // thickness in use

  RockInteractionSources sources;                  // the styles that report their forces
  int clumpbits;                                   // groupbits of the rigid fixes (auto)

  int nmax;
  double **acc;
  tagint *body;    // per atom (owned + ghost): 0 free disk, else clump molecule ID

  // per clump (index = molecule ID), filled at each evaluation
  ROCKDEM_LMP::ClumpCentroids clumps;    // per clump: centroid, velocity, first member

  void grow();
  void minimum_image(double &dx, double &dy, double *dv) const;
  void assign_bodies();
};

}    // namespace LAMMPS_NS

#endif
#endif
