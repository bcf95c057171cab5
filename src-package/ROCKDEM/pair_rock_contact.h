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
#include "rock_interactions.h"

namespace LAMMPS_NS {

// reuses gran/hooke/history's neighbor-history plumbing (size-based list, FixNeighHistory,
// rigid-body awareness); the force loop is a lean 2D one with a scalar shear history
class PairRockContact : public PairGranHookeHistory, public RockInteractions {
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

  // RockInteractions: every touching contact, its stiffness and its current force
  void add_stiffness(double **k) override;
  void visit_forces(RockForceVisitor &v) override;

  double thickness;
  double overlap_max;    // deepest overlap at a run's setup, a fraction of the smaller radius

 protected:
  [[noreturn]] void overlap_error(int i, int j, double r) const;
  template <class F> void for_each_contact(F &&f);
  // a contact law given directly by pair_coeff I J (I != J), not mixed from the balls
  struct Given {
    int set = 0;
    ROCKDEM::ContactLaw law;
  };
  ROCKDEM::Ball *balls;         // per type, from pair_coeff I I (emod 0: not given)
  Given **given;                // per type pair, as pair_coeff gave it
  ROCKDEM::ContactLaw **law;    // per type pair, after mixing: what the force loop uses

  void allocate_rock();
};

}    // namespace LAMMPS_NS

#endif
#endif
