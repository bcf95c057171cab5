/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: install parallel bonds by surface gap (genesis step 5).
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(rock/bonds,RockBonds);
// clang-format on
#else

#ifndef LMP_ROCK_BONDS_H
#define LMP_ROCK_BONDS_H

#include "command.h"

namespace LAMMPS_NS {

class RockBonds : public Command {
 public:
  RockBonds(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  class NeighList *full_list(double gap);
  void add_bonds(class NeighList *list, int bit1, int bit2, int btype, double gap, bool clumps,
                 bool balance);
};

}    // namespace LAMMPS_NS

#endif
#endif
