/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: 2D polyline walls (doc/physics.md sections 2 and 7).

   A wall is a polyline that translates: fixed, at a constant velocity (with an optional
   linear ramp), at a velocity given by equal-style variables, or servo-controlled on a
   normal stress with PFC's gain. Disk-wall contacts use the PFC linear contact with the
   disk's ball stiffness (pair rock/contact) in series with the wall's own kn, ks and
   mu = min(disk, wall). Each disk keeps up to MAXC contact slots per wall (feature, shear
   force); a contact moving onto a neighbouring feature (segment <-> vertex) keeps its
   shear force, so rolling over a vertex is continuous. Geometry is in physics/wall.h.
------------------------------------------------------------------------- */

#include "fix_rock_wall.h"
#include "physics/dynamics.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "pair.h"
#include "update.h"
#include "variable.h"

#include "physics/contact.h"
#include "physics/interaction.h"
#include "physics/wall.h"
#include "rock_args.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

enum { S_FX, S_FY, S_KN, S_NC, S_WORK };

static bool is_number(const char *s)
{
  if (!s || !*s) return false;
  char *end;
  strtod(s, &end);
  return *end == '\0';
}

/* ----------------------------------------------------------------------
   fix ID group rock/wall kn KN ks KS mu MU points x1 y1 x2 y2 [...] [keywords]
   keywords: velocity vx vy | ramp N | variable vx vy (v_name or NULL) |
             servo sigma S alpha A vmax V [every N] | inward nx ny | thickness t
------------------------------------------------------------------------- */

FixRockWall::FixRockWall(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), mode(FIXED), x0(0.0), y0(0.0), total_length(0.0), thickness(-1.0),
    stress_length(-1.0), length_var_index(-1), kn_wall(-1.0), ks_wall(-1.0), mu_wall(-1.0),
    ramp_steps(0), ramp_start(-1), xvar_index(-1), yvar_index(-1), servo_target(0.0),
    servo_alpha(0.5), servo_vmax(-1.0), servo_var_index(-1), servo_every(1), slot_feature(nullptr),
    slot_fs(nullptr), ncontact_atom(nullptr), nmax_atom(0), gain_kn_sum(0.0), gain_nc(0),
    gain_step(-1), reduced_step(-1), work_total(0.0)
{
  vector_flag = 1;
  size_vector = NVECTOR;
  global_freq = 1;
  extvector = 0;
  scalar_flag = 1;
  extscalar = 1;
  energy_global_flag = 1;
  peratom_flag = 1;
  size_peratom_cols = 0;
  peratom_freq = 1;
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  vel[0] = vel[1] = vtarget[0] = vtarget[1] = 0.0;
  inward[0] = inward[1] = 0.0;
  for (double &v : local) v = 0.0;
  for (double &v : reduced) v = 0.0;

  parse_args(narg, arg);
  x0 = xv[0];
  y0 = yv[0];

  FixRockWall::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

/* ----------------------------------------------------------------------
   the keywords: wall law, polyline, motion mode, stress length, inward direction
------------------------------------------------------------------------- */

void FixRockWall::parse_args(int narg, char **arg)
{
  bool have_points = false, have_servo_sigma = false, have_inward = false;
  int iarg = 3;
  auto need = [&](int n, const char *what) {
    if (iarg + n > narg) utils::missing_cmd_args(FLERR, fmt::format("fix rock/wall {}", what), error);
  };
  while (iarg < narg) {
    const char *kw = arg[iarg];
    if (strcmp(kw, "kn") == 0 || strcmp(kw, "ks") == 0 || strcmp(kw, "mu") == 0 ||
        strcmp(kw, "thickness") == 0) {
      need(2, kw);
      const double v = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "Fix rock/wall");
      if (strcmp(kw, "kn") == 0) {
        if (v <= 0.0) error->all(FLERR, "Fix rock/wall: kn must be > 0, got {}", v);
        kn_wall = v;
      } else if (strcmp(kw, "ks") == 0) {
        if (v < 0.0) error->all(FLERR, "Fix rock/wall: ks must be >= 0, got {}", v);
        ks_wall = v;
      } else if (strcmp(kw, "mu") == 0) {
        if (v < 0.0) error->all(FLERR, "Fix rock/wall: mu must be >= 0, got {}", v);
        mu_wall = v;
      } else {
        if (v <= 0.0) error->all(FLERR, "Fix rock/wall: thickness must be > 0, got {}", v);
        thickness = v;
      }
      iarg += 2;
    } else if (strcmp(kw, "points") == 0) {
      iarg++;
      parse_points(iarg, narg, arg);
      have_points = true;
    } else if (strcmp(kw, "velocity") == 0) {
      need(3, kw);
      mode = VELOCITY;
      vtarget[0] = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "Fix rock/wall");
      vtarget[1] = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 2], lmp, "Fix rock/wall");
      iarg += 3;
    } else if (strcmp(kw, "ramp") == 0) {
      need(2, kw);
      ramp_steps = utils::bnumeric(FLERR, arg[iarg + 1], false, lmp);
      if (ramp_steps < 0)
        error->all(FLERR, "Fix rock/wall: ramp must be >= 0 steps, got {}", ramp_steps);
      iarg += 2;
    } else if (strcmp(kw, "variable") == 0) {
      need(3, kw);
      mode = VARIABLE;
      for (int k = 0; k < 2; k++) {
        const char *a = arg[iarg + 1 + k];
        std::string &name = k ? yvar : xvar;
        if (strcmp(a, "NULL") == 0)
          name.clear();
        else if (utils::strmatch(a, "^v_"))
          name = a + 2;
        else
          error->all(FLERR, "Fix rock/wall variable: expected v_name or NULL, got '{}'", a);
      }
      iarg += 3;
    } else if (strcmp(kw, "servo") == 0) {
      mode = SERVO;
      iarg++;
      parse_servo(iarg, narg, arg, have_servo_sigma);
    } else if (strcmp(kw, "length") == 0) {
      need(2, kw);
      if (utils::strmatch(arg[iarg + 1], "^v_")) {
        length_var = arg[iarg + 1] + 2;
      } else {
        stress_length = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "Fix rock/wall");
        if (stress_length <= 0.0)
          error->all(FLERR, "Fix rock/wall: length must be > 0, got {}", stress_length);
      }
      iarg += 2;
    } else if (strcmp(kw, "inward") == 0) {
      need(3, kw);
      inward[0] = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "Fix rock/wall");
      inward[1] = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 2], lmp, "Fix rock/wall");
      const double len = sqrt(inward[0] * inward[0] + inward[1] * inward[1]);
      if (len == 0.0) error->all(FLERR, "Fix rock/wall: inward direction must not be zero");
      inward[0] /= len;
      inward[1] /= len;
      have_inward = true;
      iarg += 3;
    } else {
      error->all(FLERR,
                 "Fix rock/wall: unknown keyword '{}' (valid: kn, ks, mu, thickness, points, "
                 "velocity, ramp, variable, servo, inward, length)",
                 kw);
    }
  }

  if (!have_points) error->all(FLERR, "Fix rock/wall: the points keyword (the polyline) is required");
  if (kn_wall < 0.0) error->all(FLERR, "Fix rock/wall: the kn keyword is required");
  if (ks_wall < 0.0) ks_wall = kn_wall;
  if (mu_wall < 0.0) mu_wall = 0.0;
  if (mode == SERVO) {
    if (!have_servo_sigma)
      error->all(FLERR, "Fix rock/wall servo: the target stress 'sigma' is required");
    if (servo_vmax <= 0.0)
      error->all(FLERR, "Fix rock/wall servo: 'vmax' (> 0) is required");
  }
  if (ramp_steps > 0 && mode != VELOCITY)
    error->all(FLERR, "Fix rock/wall: ramp applies to the velocity mode only");
  if (!have_inward) {
    // default: left normal of the first segment (list the points with the specimen on the left)
    const double ex = xv[1] - xv[0], ey = yv[1] - yv[0];
    const double len = sqrt(ex * ex + ey * ey);
    inward[0] = -ey / len;
    inward[1] = ex / len;
  }
}

/* ----------------------------------------------------------------------
   servo sigma S alpha A vmax V [every N]: the sub-keywords after 'servo'
------------------------------------------------------------------------- */

void FixRockWall::parse_servo(int &iarg, int narg, char **arg, bool &have_sigma)
{
  while (iarg < narg) {
    const char *s = arg[iarg];
    if (strcmp(s, "sigma") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rock/wall servo sigma", error);
      if (utils::strmatch(arg[iarg + 1], "^v_"))
        servo_var = arg[iarg + 1] + 2;
      else
        servo_target = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "Fix rock/wall");
      have_sigma = true;
    } else if (strcmp(s, "alpha") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rock/wall servo alpha", error);
      servo_alpha = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "Fix rock/wall");
      if (servo_alpha <= 0.0 || servo_alpha > 1.0)
        error->all(FLERR, "Fix rock/wall servo: alpha must be in (0, 1], got {}", servo_alpha);
    } else if (strcmp(s, "vmax") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rock/wall servo vmax", error);
      servo_vmax = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "Fix rock/wall");
      if (servo_vmax <= 0.0)
        error->all(FLERR, "Fix rock/wall servo: vmax must be > 0, got {}", servo_vmax);
    } else if (strcmp(s, "every") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rock/wall servo every", error);
      servo_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (servo_every <= 0)
        error->all(FLERR, "Fix rock/wall servo: every must be >= 1, got {}", servo_every);
    } else
      break;
    iarg += 2;
  }
}

/* ---------------------------------------------------------------------- */

void FixRockWall::parse_points(int &iarg, int narg, char **arg)
{
  xv.clear();
  yv.clear();
  while (iarg + 1 < narg && is_number(arg[iarg]) && is_number(arg[iarg + 1])) {
    xv.push_back(ROCKDEM_LMP::numeric(FLERR, arg[iarg], lmp, "Fix rock/wall"));
    yv.push_back(ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "Fix rock/wall"));
    iarg += 2;
  }
  if (xv.size() < 2)
    error->all(FLERR, "Fix rock/wall points: need at least 2 points (x y pairs), got {}",
               xv.size());
  total_length = 0.0;
  for (size_t k = 0; k + 1 < xv.size(); k++) {
    const double len = sqrt((xv[k + 1] - xv[k]) * (xv[k + 1] - xv[k]) +
                            (yv[k + 1] - yv[k]) * (yv[k + 1] - yv[k]));
    if (len <= 0.0)
      error->all(FLERR, "Fix rock/wall points: segment {} has zero length", k + 1);
    total_length += len;
  }
}

/* ---------------------------------------------------------------------- */

FixRockWall::~FixRockWall()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(slot_feature);
  memory->destroy(slot_fs);
  memory->destroy(ncontact_atom);
}

/* ---------------------------------------------------------------------- */

int FixRockWall::setmask()
{
  return INITIAL_INTEGRATE | POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixRockWall::init()
{
  if (domain->dimension != 2)
    error->all(FLERR, "Fix rock/wall requires a 2d simulation (dimension 2)");
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix rock/wall requires atom attributes radius, omega and torque");
  // contact law per disk type: ball stiffness (pair rock/contact) in series with the wall's
  Pair *pair = force->pair_match("rock/contact", 1);
  int dim = 0;
  const auto *pthick = pair ? static_cast<const double *>(pair->extract("thickness", dim))
                            : nullptr;
  const auto *balls = pair ? static_cast<const ROCKDEM::Ball *>(pair->extract("rock/balls", dim))
                           : nullptr;
  if (thickness < 0.0) thickness = pthick ? *pthick : 1.0;
  law.assign(atom->ntypes + 1, ROCKDEM::ContactLaw{kn_wall, ks_wall, mu_wall});
  for (int t = 1; t <= atom->ntypes; t++) {
    if (!pthick || !balls || balls[t].emod <= 0.0) continue;
    const ROCKDEM::ContactLaw b = ROCKDEM::ball_springs(*pthick, balls[t]);
    law[t] = ROCKDEM::ContactLaw{ROCKDEM::series(b.kn, kn_wall), ROCKDEM::series(b.ks, ks_wall),
                                 std::min(b.mu, mu_wall)};
  }

  if (mode == VARIABLE) {
    xvar_index = yvar_index = -1;
    if (!xvar.empty()) {
      xvar_index = input->variable->find(xvar.c_str());
      if (xvar_index < 0 || !input->variable->equalstyle(xvar_index))
        error->all(FLERR, "Fix rock/wall variable: {} is not an equal-style variable", xvar);
    }
    if (!yvar.empty()) {
      yvar_index = input->variable->find(yvar.c_str());
      if (yvar_index < 0 || !input->variable->equalstyle(yvar_index))
        error->all(FLERR, "Fix rock/wall variable: {} is not an equal-style variable", yvar);
    }
  }
  if (!length_var.empty()) {
    length_var_index = input->variable->find(length_var.c_str());
    if (length_var_index < 0 || !input->variable->equalstyle(length_var_index))
      error->all(FLERR, "Fix rock/wall length: {} is not an equal-style variable", length_var);
  }
  if (!servo_var.empty()) {
    servo_var_index = input->variable->find(servo_var.c_str());
    if (servo_var_index < 0 || !input->variable->equalstyle(servo_var_index))
      error->all(FLERR, "Fix rock/wall servo: {} is not an equal-style variable", servo_var);
  }
  // the ramp starts with the first run and is not restarted by later runs or a restart
  if (mode == VELOCITY && ramp_steps > 0 && ramp_start < 0) ramp_start = update->ntimestep;
}

/* ---------------------------------------------------------------------- */

void FixRockWall::setup(int)
{
  compute_contacts(true, nullptr);
  if (mode == SERVO) reduce();
}

/* ----------------------------------------------------------------------
   move the wall by the velocity of this step
------------------------------------------------------------------------- */

void FixRockWall::initial_integrate(int)
{
  const double dt = update->dt;
  if (mode == FIXED) {
    vel[0] = vel[1] = 0.0;
  } else if (mode == VELOCITY) {
    double f = 1.0;
    if (ramp_steps > 0)
      f = std::min(1.0, (double) (update->ntimestep - ramp_start) / (double) ramp_steps);
    vel[0] = f * vtarget[0];
    vel[1] = f * vtarget[1];
  } else if (mode == VARIABLE) {
    modify->clearstep_compute();
    vel[0] = xvar_index >= 0 ? input->variable->compute_equal(xvar_index) : 0.0;
    vel[1] = yvar_index >= 0 ? input->variable->compute_equal(yvar_index) : 0.0;
    modify->addstep_compute(update->ntimestep + 1);
  }
  // SERVO: vel was set by the last post_force
  for (size_t k = 0; k < xv.size(); k++) {
    xv[k] += vel[0] * dt;
    yv[k] += vel[1] * dt;
  }
}

/* ---------------------------------------------------------------------- */

void FixRockWall::post_force(int)
{
  compute_contacts(true, nullptr);
  if (mode == SERVO) {
    reduce();
    // the gain is refreshed from the current contacts every servo_every steps
    if (gain_step < 0 || update->ntimestep % servo_every == 0) {
      gain_kn_sum = reduced[S_KN];
      gain_nc = static_cast<int>(reduced[S_NC]);
      gain_step = update->ntimestep;
    }
    if (servo_var_index >= 0) {
      modify->clearstep_compute();
      servo_target = input->variable->compute_equal(servo_var_index);
      modify->addstep_compute(update->ntimestep + 1);
    }
    // an empty wall's gain: one contact with a disk of type 1
    const double kn_empty = law.size() > 1 ? law[1].kn : kn_wall;
    const double sigma = normal_stress(reduced);
    double len = stress_length > 0.0 ? stress_length : total_length;
    if (length_var_index >= 0) len = input->variable->compute_equal(length_var_index);
    const double u = ROCKDEM::servo_speed(servo_target, sigma, servo_alpha, len * thickness,
                                          gain_kn_sum, gain_nc, kn_empty, update->dt, servo_vmax);
    vel[0] = u * inward[0];
    vel[1] = u * inward[1];
  }
}

/* ----------------------------------------------------------------------
   contacts of owned disks with the wall: update slots and apply forces (apply = true,
   post_force), or report the current forces to a visitor (apply = false)
------------------------------------------------------------------------- */

void FixRockWall::compute_contacts(bool apply, RockForceVisitor *vis)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const bool increment = apply && !update->setupflag;
  const double dt = update->dt;
  const int nvert = xv.size();

  if (apply) {
    local[S_FX] = local[S_FY] = local[S_KN] = local[S_NC] = 0.0;
    for (int i = 0; i < nlocal; i++) ncontact_atom[i] = 0.0;
  }

  ROCKDEM::WallTouch touch[MAXC];
  const ROCKDEM::WallBox box = ROCKDEM::wall_box(xv.data(), yv.data(), xv.size());
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const int nt = box.apart(x[i][0], x[i][1], radius[i])
        ? 0
        : ROCKDEM::polyline_touches(xv.data(), yv.data(), nvert, x[i][0], x[i][1], radius[i], touch,
                                    MAXC);
    double *feat = slot_feature[i];
    double *fsl = slot_fs[i];
    if (apply) ncontact_atom[i] = nt;
    if (nt == 0) {
      // slots fill from the first: an empty first slot means all are (most disks, every step)
      if (apply && feat[0] >= 0.0)
        for (int k = 0; k < MAXC; k++) feat[k] = -1.0, fsl[k] = 0.0;
      continue;
    }
    const ROCKDEM::ContactLaw &c = law[type[i]];
    double newfeat[MAXC], newfs[MAXC];
    bool used[MAXC] = {false, false, false, false};
    for (int m = 0; m < nt; m++) {
      const int fe = touch[m].feature;
      // same feature first, then a neighbouring one (a contact moving across a vertex)
      int from = -1;
      for (int k = 0; k < MAXC && from < 0; k++)
        if (!used[k] && feat[k] == fe) from = k;
      for (int k = 0; k < MAXC && from < 0; k++)
        if (!used[k] && feat[k] >= 0.0 && ROCKDEM::features_adjacent((int) feat[k], fe))
          from = k;
      double fs = 0.0;
      if (from >= 0) {
        used[from] = true;
        fs = fsl[from];
      }
      const double nx = touch[m].nx, ny = touch[m].ny;
      const double tx = -ny, ty = nx;
      const ROCKDEM::WallPoint w = ROCKDEM::wall_point(radius[i], touch[m].dist);
      const double a = w.a;    // centre to contact point
      const double fn = ROCKDEM::contact_normal_force(c, w.overlap);
      if (apply) {
        double dus = 0.0;
        if (increment)
          dus = ((v[i][0] - vel[0]) * tx + (v[i][1] - vel[1]) * ty - a * omega[i][2]) * dt;
        ROCKDEM::contact_shear_update(c, fn, dus, fs);
      }
      newfeat[m] = fe;
      newfs[m] = fs;
      const double fx = fn * nx + fs * tx, fy = fn * ny + fs * ty;
      if (apply) {
        f[i][0] += fx;
        f[i][1] += fy;
        torque[i][2] -= a * fs;
        local[S_FX] -= fx;
        local[S_FY] -= fy;
        local[S_KN] += c.kn;
        local[S_NC] += 1.0;
        if (increment) local[S_WORK] += (fx * vel[0] + fy * vel[1]) * dt;
      } else if (vis) {
        vis->interaction(RockInteraction::WALL, i, -1, fx, fy, 0.0, x[i][0] - a * nx,
                         x[i][1] - a * ny);
      }
    }
    if (apply) {
      for (int k = 0; k < MAXC; k++) {
        feat[k] = k < nt ? newfeat[k] : -1.0;
        fsl[k] = k < nt ? newfs[k] : 0.0;
      }
    }
  }
  if (apply) reduced_step = -1;
}

/* ---------------------------------------------------------------------- */

void FixRockWall::visit_forces(RockForceVisitor &vis)
{
  compute_contacts(false, &vis);
}

/* ---------------------------------------------------------------------- */

void *FixRockWall::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, RockInteractions::EXTRACT) == 0) return interactions_handle();
  return nullptr;
}

/* ----------------------------------------------------------------------
   a wall contact is a spring pair like a disk contact: normal kn, shear ks at the contact
   point, which lies a = R - overlap/2 from the centre towards the wall (-n)
------------------------------------------------------------------------- */

template <class F> void FixRockWall::for_each_touch(F &&f)
{
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int *mask = atom->mask;
  ROCKDEM::WallTouch touch[MAXC];
  const ROCKDEM::WallBox box = ROCKDEM::wall_box(xv.data(), yv.data(), xv.size());
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (box.apart(x[i][0], x[i][1], radius[i])) continue;
    const int nt = ROCKDEM::polyline_touches(xv.data(), yv.data(), xv.size(), x[i][0], x[i][1],
                                             radius[i], touch, MAXC);
    for (int m = 0; m < nt; m++) f(i, law[type[i]], touch[m]);
  }
}

void FixRockWall::add_stiffness(double **k)
{
  const double *radius = atom->radius;
  for_each_touch([&](int i, const ROCKDEM::ContactLaw &c, const ROCKDEM::WallTouch &t) {
    const ROCKDEM::WallPoint w = ROCKDEM::wall_point(radius[i], t.dist);
    ROCKDEM::add_interaction_stiffness(k[i], c.kn, c.ks, -t.nx, -t.ny, w.a, 0.0);
  });
}

/* ---------------------------------------------------------------------- */

void FixRockWall::reduce()
{
  if (reduced_step == update->ntimestep) return;
  MPI_Allreduce(local, reduced, 5, MPI_DOUBLE, MPI_SUM, world);
  reduced_step = update->ntimestep;
}

/* ----------------------------------------------------------------------
   normal stress on the wall, compression positive: force of the disks on the wall
   against the inward direction, per unit wall length and thickness
------------------------------------------------------------------------- */

double FixRockWall::normal_stress(const double *sum)
{
  double len = stress_length > 0.0 ? stress_length : total_length;
  if (length_var_index >= 0) len = input->variable->compute_equal(length_var_index);
  if (len <= 0.0) error->one(FLERR, "Fix rock/wall {}: length variable must stay > 0, got {}", id, len);
  return -(sum[S_FX] * inward[0] + sum[S_FY] * inward[1]) / (len * thickness);
}

/* ----------------------------------------------------------------------
   1,2 force of the disks on the wall; 3,4 first vertex; 5,6 its displacement since the
   start; 7,8 wall velocity; 9 contacts; 10 normal stress (compression positive);
   11 work done by the wall on the disks
------------------------------------------------------------------------- */

double FixRockWall::compute_vector(int n)
{
  switch (n) {
    case XW:
      return xv[0];
    case YW:
      return yv[0];
    case DX:
      return xv[0] - x0;
    case DY:
      return yv[0] - y0;
    case VX:
      return vel[0];
    case VY:
      return vel[1];
    default:
      break;
  }
  reduce();
  switch (n) {
    case FX:
      return reduced[S_FX];
    case FY:
      return reduced[S_FY];
    case NCONTACT:
      return reduced[S_NC];
    case SIGMA:
      return normal_stress(reduced);
    case WORK:
      return work_total + reduced[S_WORK];
  }
  return 0.0;
}

/* ----------------------------------------------------------------------
   elastic energy stored in the wall contacts (fix_modify energy yes adds it to pe)
------------------------------------------------------------------------- */

double FixRockWall::compute_scalar()
{
  double e = 0.0, all = 0.0;
  const double *radius = atom->radius;
  for_each_touch([&](int i, const ROCKDEM::ContactLaw &c, const ROCKDEM::WallTouch &t) {
    double fs = 0.0;
    for (int k = 0; k < MAXC; k++)
      if (slot_feature[i][k] == t.feature) fs = slot_fs[i][k];
    e += ROCKDEM::contact_energy(ROCKDEM::ContactLaw{c.kn, c.ks, c.mu}, radius[i] - t.dist, fs);
  });
  MPI_Allreduce(&e, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ----------------------------------------------------------------------
   global state: vertices, start point, velocity, ramp start, servo target, work
------------------------------------------------------------------------- */

void FixRockWall::write_restart(FILE *fp)
{
  reduce();
  const double work = work_total + reduced[S_WORK];
  if (comm->me != 0) return;
  std::vector<double> list;
  list.push_back(xv.size());
  for (size_t k = 0; k < xv.size(); k++) {
    list.push_back(xv[k]);
    list.push_back(yv[k]);
  }
  list.insert(list.end(), {x0, y0, vel[0], vel[1], (double) ramp_start, servo_target, work});
  int size = list.size() * sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list.data(), sizeof(double), list.size(), fp);
}

/* ---------------------------------------------------------------------- */

void FixRockWall::restart(char *buf)
{
  auto list = (double *) buf;
  const int nv = static_cast<int>(list[0]);
  if (nv != (int) xv.size())
    error->all(FLERR, "Fix rock/wall {}: the restart file has a wall of {} points, the command {}",
               id, nv, xv.size());
  int m = 1;
  for (int k = 0; k < nv; k++) {
    xv[k] = list[m++];
    yv[k] = list[m++];
  }
  x0 = list[m++];
  y0 = list[m++];
  vel[0] = list[m++];
  vel[1] = list[m++];
  ramp_start = static_cast<bigint>(list[m++]);
  servo_target = list[m++];
  // the work restarts on rank 0 only, so the sum over ranks is the total
  work_total = 0.0;
  local[S_WORK] = comm->me == 0 ? list[m] : 0.0;
  m++;
}

/* ---------------------------------------------------------------------- */

void FixRockWall::grow_arrays(int nmax)
{
  memory->grow(slot_feature, nmax, MAXC, "rock/wall:slot_feature");
  memory->grow(slot_fs, nmax, MAXC, "rock/wall:slot_fs");
  memory->grow(ncontact_atom, nmax, "rock/wall:ncontact_atom");
  for (int i = nmax_atom; i < nmax; i++) ncontact_atom[i] = 0.0;
  nmax_atom = nmax;
  vector_atom = ncontact_atom;
}

/* ---------------------------------------------------------------------- */

void FixRockWall::copy_arrays(int i, int j, int)
{
  ncontact_atom[j] = ncontact_atom[i];
  for (int k = 0; k < MAXC; k++) {
    slot_feature[j][k] = slot_feature[i][k];
    slot_fs[j][k] = slot_fs[i][k];
  }
}

/* ---------------------------------------------------------------------- */

void FixRockWall::set_arrays(int i)
{
  for (int k = 0; k < MAXC; k++) {
    slot_feature[i][k] = -1.0;
    slot_fs[i][k] = 0.0;
  }
}

/* ---------------------------------------------------------------------- */

int FixRockWall::pack_exchange(int i, double *buf)
{
  int m = 0;
  for (int k = 0; k < MAXC; k++) {
    buf[m++] = slot_feature[i][k];
    buf[m++] = slot_fs[i][k];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

int FixRockWall::unpack_exchange(int nlocal, double *buf)
{
  int m = 0;
  for (int k = 0; k < MAXC; k++) {
    slot_feature[nlocal][k] = buf[m++];
    slot_fs[nlocal][k] = buf[m++];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

int FixRockWall::pack_restart(int i, double *buf)
{
  int m = 1;
  for (int k = 0; k < MAXC; k++) {
    buf[m++] = slot_feature[i][k];
    buf[m++] = slot_fs[i][k];
  }
  buf[0] = m;
  return m;
}

/* ---------------------------------------------------------------------- */

void FixRockWall::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < MAXC; k++) {
    slot_feature[nlocal][k] = extra[nlocal][m++];
    slot_fs[nlocal][k] = extra[nlocal][m++];
  }
}

/* ---------------------------------------------------------------------- */

int FixRockWall::size_restart(int)
{
  return 1 + 2 * MAXC;
}

/* ---------------------------------------------------------------------- */

int FixRockWall::maxsize_restart()
{
  return 1 + 2 * MAXC;
}

/* ---------------------------------------------------------------------- */

double FixRockWall::memory_usage()
{
  return 2.0 * MAXC * atom->nmax * sizeof(double);
}
