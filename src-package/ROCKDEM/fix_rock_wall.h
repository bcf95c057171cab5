/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: 2D polyline walls with velocity and servo control.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(rock/wall,FixRockWall);
// clang-format on
#else

#ifndef LMP_FIX_ROCK_WALL_H
#define LMP_FIX_ROCK_WALL_H

#include "fix.h"
#include "rock_interactions.h"

#include "physics/contact.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixRockWall : public Fix, public RockInteractions {
 public:
  // global vector
  enum { FX, FY, XW, YW, DX, DY, VX, VY, NCONTACT, SIGMA, WORK, NVECTOR };
  static constexpr int MAXC = 4;    // contacts one disk can have with one wall

  FixRockWall(class LAMMPS *, int, char **);
  ~FixRockWall() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_force(int) override;
  double compute_vector(int) override;
  double compute_scalar() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;
  void *extract(const char *, int &) override;

  // RockInteractions: the wall contacts of owned atoms, their stiffness and current force
  void visit_forces(RockForceVisitor &v) override;
  void add_stiffness(double **k) override;
  // for load-ratio control: set the servo target (compression positive)
  void set_servo_target(double sigma) { servo_target = sigma; }
  bool is_servo() const { return mode == SERVO; }
  bool servo_follows_variable() const { return !servo_var.empty(); }
  double length() const { return total_length; }

 private:
  enum { FIXED, VELOCITY, VARIABLE, SERVO };
  int mode;
  std::vector<double> xv, yv;    // current vertices
  double x0, y0;                 // first vertex at the start, for the displacement output
  double total_length, thickness;
  double stress_length;          // length the normal stress refers to (default: the polyline's)
  std::string length_var;
  int length_var_index;
  double kn_wall, ks_wall, mu_wall;
  double vel[2];           // velocity applied in the current step
  double vtarget[2];       // velocity mode target
  bigint ramp_steps, ramp_start;
  std::string xvar, yvar;
  int xvar_index, yvar_index;
  double inward[2];        // unit inward direction (servo and normal stress)
  double servo_target, servo_alpha, servo_vmax;
  std::string servo_var;
  int servo_var_index;
  int servo_every;

  double **slot_feature, **slot_fs;    // per atom: MAXC (feature, shear force) pairs
  double *ncontact_atom;                // per atom: contacts with this wall (output)
  int nmax_atom;
  double gain_kn_sum;    // servo gain inputs, refreshed every servo_every steps
  int gain_nc;
  bigint gain_step;

  // local sums of the last post_force (forces on the wall, stiffness, contacts, work)
  double local[5];
  double reduced[5];
  bigint reduced_step;
  double work_total;    // unused since the work accumulates in local[S_WORK]; kept at 0

  std::vector<ROCKDEM::ContactLaw> law;    // per atom type

  void compute_contacts(bool apply, RockForceVisitor *vis);
  // f(i, law, touch) for every contact of an owned group atom with the wall (defined and
  // used in fix_rock_wall.cpp only)
  template <class F> void for_each_touch(F &&f);
  void reduce();
  double normal_stress(const double *sum);
  void parse_args(int narg, char **arg);
  void parse_servo(int &iarg, int narg, char **arg, bool &have_sigma);
  void parse_points(int &iarg, int narg, char **arg);
};

}    // namespace LAMMPS_NS

#endif
#endif
