/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: per-atom restart values of a fix.
------------------------------------------------------------------------- */

#ifndef LMP_ROCK_PERATOM_H
#define LMP_ROCK_PERATOM_H

namespace ROCKDEM_LMP {

// LAMMPS keeps each fix's per-atom restart values after their count (the count included):
// pack n values so, and find this fix's (the nth) among an atom's extra values
inline int pack_peratom_restart(double *buf, const double *values, int n)
{
  buf[0] = n + 1;
  for (int k = 0; k < n; k++) buf[k + 1] = values[k];
  return n + 1;
}

inline void unpack_peratom_restart(const double *extra, int nth, double *values, int n)
{
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[m]);
  m++;
  for (int k = 0; k < n; k++) values[k] = extra[m++];
}

}    // namespace ROCKDEM_LMP

#endif
