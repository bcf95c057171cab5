/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: the peak of a sampled record.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(rock/peak,FixRockPeak);
// clang-format on
#else

#ifndef LMP_FIX_ROCK_PEAK_H
#define LMP_FIX_ROCK_PEAK_H

#include "fix.h"

#include "physics/peak.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixRockPeak : public Fix {
 public:
  FixRockPeak(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 private:
  void sample();
  void snapshot();
  bigint next_sample() const;
  int every;    // N: steps between samples (nevery also serves the snapshot checks)

  std::vector<std::string> names;    // the equal-style variables, first the peaked one
  std::vector<int> ivars;
  std::string until;    // the event that ends the peak (empty: none)
  int iuntil = -1;
  std::vector<double> values;
  // snapshot K FILE COLUMNS: the specimen on the first multiple of K after a new peak
  int snap_every = 0;
  std::string snap_file, snap_columns;
  bigint snap_peak = -1;    // the peak step of the last snapshot written
  bigint start;
  ROCKDEM::RunningPeak peak;
};

}    // namespace LAMMPS_NS

#endif
#endif
