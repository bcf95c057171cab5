/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: floater elimination by geometric growth.
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(rock/floaters,RockFloaters);
// clang-format on
#else

#ifndef LMP_ROCK_FLOATERS_H
#define LMP_ROCK_FLOATERS_H

#include "command.h"

#include "physics/floaters.h"

namespace LAMMPS_NS {

class RockFloaters : public Command {
 public:
  RockFloaters(class LAMMPS *);
  void command(int, char **) override;

 private:
  ROCKDEM::FloaterParams parse(int narg, char **arg);
};

}    // namespace LAMMPS_NS

#endif
#endif
