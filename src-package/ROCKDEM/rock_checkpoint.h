/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: checkpoints of a running deck (restart + deck variables) and
   truncation of its output files on resume.
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(rock/checkpoint,RockCheckpoint);
// clang-format on
#else

#ifndef LMP_ROCK_CHECKPOINT_H
#define LMP_ROCK_CHECKPOINT_H

#include "command.h"

#include <string>

namespace LAMMPS_NS {

class RockCheckpoint : public Command {
 public:
  RockCheckpoint(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  void save(const std::string &base, int nvar, char **vars);
  enum { KEEP_NOW, BEFORE, DUMP, DUMP_KEEP_NOW };
  void load(const std::string &base);
  void check(const std::string &base);
  void clear(const std::string &base);
  void truncate(const std::string &file, int mode);
};

}    // namespace LAMMPS_NS

#endif
#endif
