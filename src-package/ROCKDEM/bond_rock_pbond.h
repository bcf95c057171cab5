/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: 2D parallel bond (Potyondy & Cundall 2004).
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(rock/pbond,BondRockPBond);
// clang-format on
#else

#ifndef LMP_BOND_ROCK_PBOND_H
#define LMP_BOND_ROCK_PBOND_H

#include "bond.h"

#include "physics/pbond.h"
#include "rock_interactions.h"

#include <vector>

namespace LAMMPS_NS {

class BondRockPBond : public Bond, public RockInteractions {
 public:
  // per-bond history: distance at creation, shear force, moment, strengths
  enum { H_D0, H_FS, H_M, H_SIGC, H_TAUC, NHISTORY };

  BondRockPBond(class LAMMPS *);
  ~BondRockPBond() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_distance(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  double memory_usage() override;
  void *extract(const char *, int &) override;

  // RockInteractions: every intact bond, its stiffness and its current force and moment
  void add_stiffness(double **k) override;
  void visit_forces(RockForceVisitor &v) override;

 protected:
  struct TypeParams {
    ROCKDEM::PBondParams law;
    double sig_mean = 0.0, sig_sd = 0.0, tau_mean = 0.0, tau_sd = 0.0;
    int correlated = 0;    // tau_c = sigma_c * tau_mean / sig_mean with one deviate
  };
  std::vector<TypeParams> params;    // index = bond type
  int seed;
  int checked_clumps;

  class FixBondHistory *fix_history;
  class FixRockCrack *fix_crack;
  char *id_dummy;
  bigint single_step;    // atom -> bondlist index for single(), rebuilt when stale
  int single_nbond;
  std::vector<int> single_first, single_index;
  double rmax_seen;    // longest bond computed on this rank (for the ghost-cutoff check)

  void allocate();
  void draw_strengths(int type, tagint t1, tagint t2, double *h) const;
  void remove_bond(int i, int j);
  void check_clump_bonds();
  int find_slot(int i, tagint partner) const;
  template <class F> void for_each_bond(F &&f);
};

}    // namespace LAMMPS_NS

#endif
#endif
