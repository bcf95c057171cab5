/* ROCKDEM: LAMMPS-free kernel of the quasi-static loading controller (fix rock/quasistatic,
   doc/fix_rock_quasistatic.rst). A lab test is quasi-static while the bodies are near
   equilibrium: the mean unbalanced force of the bodies is a small fraction of the mean
   interaction force (PFC's "mean force ratio"). The controller loads fast while that ratio
   is low and slows down as soon as it rises (cracks growing, a fragment moving), so the
   steps go where the specimen needs them. */

#ifndef ROCKDEM_PHYSICS_LOADRATE_H
#define ROCKDEM_PHYSICS_LOADRATE_H

#include <algorithm>

namespace ROCKDEM {

// mean |net force| of the bodies over the mean |force| of the interactions (0 without any)
inline double force_ratio(double sum_unbalanced, double nbodies, double sum_interaction,
                          double ninteractions)
{
  if (nbodies <= 0.0 || ninteractions <= 0.0 || sum_interaction <= 0.0) return 0.0;
  return (sum_unbalanced / nbodies) / (sum_interaction / ninteractions);
}

struct RateParams {
  double ratio = 1e-3;    // the ratio the controller holds the loading below
  double up = 1.25;       // factor per check while the ratio is below ratio / 2
  double down = 0.5;      // factor per check while it is above ratio
  double fmin = 1.0;      // slowest: the base speed
  double fmax = 8.0;      // fastest: fmax x the base speed
};

// the speed factor after one check: faster (x up) below ratio / 2, slower (x down) above
// ratio, unchanged between (a dead band against chatter); always within [fmin, fmax]
inline double next_rate(const RateParams &p, double measured, double factor)
{
  if (measured > p.ratio)
    factor *= p.down;
  else if (measured < 0.5 * p.ratio)
    factor *= p.up;
  return std::min(p.fmax, std::max(p.fmin, factor));
}

}    // namespace ROCKDEM

#endif
