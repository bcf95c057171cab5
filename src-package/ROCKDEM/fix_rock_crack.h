/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: crack log of parallel-bond failures.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(rock/crack,FixRockCrack);
// clang-format on
#else

#ifndef LMP_FIX_ROCK_CRACK_H
#define LMP_FIX_ROCK_CRACK_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixRockCrack : public Fix {
 public:
  // columns of one crack record
  enum { STEP, TIME, MODE, ID1, ID2, X, Y, ANGLE, SIZE, FN, FS, MOMENT, NCOL };

  FixRockCrack(class LAMMPS *, int, char **);
  ~FixRockCrack() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

  // called by bond rock/pbond on the one rank that records a failure
  void add(const double *record);
  // strain energy the failed bond held (released), added on the rank that records it
  void add_energy(double e) { released_local += e; }

 private:
  FILE *fp;
  char *filename;
  int append;
  int flush_every;    // file flush interval (every)
  int local_every;    // 0, or N of `local N`: the local array holds the last N steps' cracks
  std::vector<double> local_pending;    // local records since the last local interval
  int nlocal_max;
  bigint counts[3];           // total, tension, shear committed across ranks (all ranks agree)
  bigint pending_local[3];    // local counts not yet reduced
  bigint vector_step;
  double vector_cache[4];
  double released_local;          // released energy on this rank (rank 0 also holds a restart's)
  std::vector<double> pending;    // local records not yet written

  void flush();
  void publish_local();
};

}    // namespace LAMMPS_NS

#endif
#endif
