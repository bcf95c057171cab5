/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: 2D PFC linear contact with Coulomb slip.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(rock/contact,PairRockContact);
// clang-format on
#else

#ifndef LMP_PAIR_ROCK_CONTACT_H
#define LMP_PAIR_ROCK_CONTACT_H

#include "GRANULAR/pair_gran_hooke_history.h"

#include "physics/contact.h"

namespace LAMMPS_NS {

// reuses gran/hooke/history's neighbor-history plumbing (size-based list, FixNeighHistory,
// rigid-body awareness); the force loop is a lean 2D one with a scalar shear history
class PairRockContact : public PairGranHookeHistory {
 public:
  PairRockContact(class LAMMPS *);
  ~PairRockContact() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;

  // add each touching contact's stiffness to its two atoms (owned and ghost)
  // critical-step stiffness sums per atom (ROCKDEM::StiffnessSum layout)
  void add_stiffness(double **k);
  // report every touching contact's force on each of its owned atoms (current state)
  void visit_forces(class RockForceVisitor &v);

  // ball properties of a type (pair_coeff I I): normal and shear ball stiffness, friction
  bool ball(int type, double &kn_ball, double &ks_ball, double &mu) const
  {
    if (!ball_emod || ball_emod[type] <= 0.0) return false;
    kn_ball = 2.0 * thickness * ball_emod[type];
    ks_ball = kn_ball / ball_ratio[type];
    mu = ball_mu[type];
    return true;
  }

  double thickness;
  double overlap_max;    // deepest overlap at a run's setup, a fraction of the smaller radius

 protected:
  [[noreturn]] void overlap_error(int i, int j, double r) const;
  double *ball_emod, *ball_ratio, *ball_mu;    // per type, from pair_coeff I I
  ROCKDEM::ContactLaw **law;                   // per type pair, after mixing
  int **explicit_set;                          // I J given directly (no mixing)
  ROCKDEM::ContactLaw **law_in;

  void allocate_rock();
};

}    // namespace LAMMPS_NS

#endif
#endif
