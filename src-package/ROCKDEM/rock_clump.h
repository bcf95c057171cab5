/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: rigid clumps (or bonded clusters) of disks by stamping.
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(rock/clump,RockClump);
// clang-format on
#else

#ifndef LMP_ROCK_CLUMP_H
#define LMP_ROCK_CLUMP_H

#include "command.h"
#include "lmptype.h"

#include <string>
#include <vector>

namespace {
struct Options;
}

namespace LAMMPS_NS {

class RockClump : public Command {
 public:
  RockClump(class LAMMPS *);
  void command(int, char **) override;

 private:
  int gather(int groupbit, const char *gid, std::vector<double> &all);
  void apply(const std::vector<double> &result, int n, int groupbit, const char *gid,
             const std::string &gname, bool existing, tagint maxid);
  std::string setup_neighbors(const std::string &gname, double extent);
  void report(const Options &o, int n, const std::vector<double> &summary,
              const std::vector<double> &histogram, const std::string &didsetup);
};

}    // namespace LAMMPS_NS

#endif
#endif
