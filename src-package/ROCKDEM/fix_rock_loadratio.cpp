/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: load-ratio control for the axially compressed beam
   (doc/lab-procedures.md section 4; the reference's bm_adjust_wvel / bm_error_chk / bm_runbending).

   The required axial stress sigma_req is the loading level: the bearing group gets the
   vertical force Fv_req = sigma_req h t / R, shared equally by its atoms. The named servo
   walls (fix rock/wall ... servo) follow the measured vertical force Fv (an equal-style
   variable, e.g. the reaction of the supports): their target is R Fv / (h t) at every
   step, as in the reference's bm_adjust_wvel, so the measured ratio stays at R. Every N
   steps sigma_req grows by dsigma, but only when the walls' stress and Fv are both within
   the tolerance of their required values (bm_error_chk).
------------------------------------------------------------------------- */

#include "fix_rock_loadratio.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_rock_wall.h"
#include "group.h"
#include "input.h"
#include "modify.h"
#include "rock_args.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ----------------------------------------------------------------------
   fix ID bearing-group rock/loadratio walls W1 [W2 ...] ratio R height h step dsigma
       every N [tol f] [start sigma0] [thickness t] [measure v_name] [direction dx dy]
------------------------------------------------------------------------- */

FixRockLoadRatio::FixRockLoadRatio(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), ratio(-1.0), height(-1.0), thickness(1.0), dsigma(-1.0), tol(0.1),
    sigma_req(0.0), sigma_start(0.0), measure_index(-1), nincrements(0), group_count(0.0)
{
  vector_flag = 1;
  size_vector = NVECTOR;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;
  nevery = -1;
  dir[0] = 0.0;
  dir[1] = -1.0;

  int iarg = 3;
  auto num = [&](const char *what) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, fmt::format("fix rock/loadratio {}", what), error);
    return ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "Fix rock/loadratio");
  };
  while (iarg < narg) {
    const char *kw = arg[iarg];
    if (strcmp(kw, "walls") == 0) {
      iarg++;
      while (iarg < narg && modify->get_fix_by_id(arg[iarg])) wall_ids.emplace_back(arg[iarg++]);
      if (wall_ids.empty())
        error->all(FLERR, "Fix rock/loadratio walls: name at least one existing fix rock/wall");
      continue;
    } else if (strcmp(kw, "ratio") == 0) {
      ratio = num(kw);
      if (ratio <= 0.0) error->all(FLERR, "Fix rock/loadratio: ratio must be > 0, got {}", ratio);
    } else if (strcmp(kw, "height") == 0) {
      height = num(kw);
      if (height <= 0.0) error->all(FLERR, "Fix rock/loadratio: height must be > 0, got {}", height);
    } else if (strcmp(kw, "step") == 0) {
      dsigma = num(kw);
      if (dsigma <= 0.0) error->all(FLERR, "Fix rock/loadratio: step must be > 0, got {}", dsigma);
    } else if (strcmp(kw, "every") == 0) {
      nevery = static_cast<int>(num(kw));
      if (nevery <= 0) error->all(FLERR, "Fix rock/loadratio: every must be >= 1, got {}", nevery);
    } else if (strcmp(kw, "tol") == 0) {
      tol = num(kw);
      if (tol <= 0.0 || tol >= 1.0)
        error->all(FLERR, "Fix rock/loadratio: tol must be in (0, 1), got {}", tol);
    } else if (strcmp(kw, "start") == 0) {
      sigma_start = num(kw);
      if (sigma_start < 0.0)
        error->all(FLERR, "Fix rock/loadratio: start must be >= 0, got {}", sigma_start);
    } else if (strcmp(kw, "thickness") == 0) {
      thickness = num(kw);
      if (thickness <= 0.0)
        error->all(FLERR, "Fix rock/loadratio: thickness must be > 0, got {}", thickness);
    } else if (strcmp(kw, "measure") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rock/loadratio measure", error);
      if (!utils::strmatch(arg[iarg + 1], "^v_"))
        error->all(FLERR, "Fix rock/loadratio measure: expected v_name, got '{}'", arg[iarg + 1]);
      measure_var = arg[iarg + 1] + 2;
    } else if (strcmp(kw, "direction") == 0) {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix rock/loadratio direction", error);
      dir[0] = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "Fix rock/loadratio");
      dir[1] = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 2], lmp, "Fix rock/loadratio");
      const double len = sqrt(dir[0] * dir[0] + dir[1] * dir[1]);
      if (len == 0.0) error->all(FLERR, "Fix rock/loadratio: direction must not be zero");
      dir[0] /= len;
      dir[1] /= len;
      iarg += 3;
      continue;
    } else {
      error->all(FLERR,
                 "Fix rock/loadratio: unknown keyword '{}' (valid: walls, ratio, height, step, "
                 "every, tol, start, thickness, measure, direction)",
                 kw);
    }
    iarg += 2;
  }
  if (wall_ids.empty()) error->all(FLERR, "Fix rock/loadratio: the walls keyword is required");
  if (ratio < 0.0) error->all(FLERR, "Fix rock/loadratio: the ratio keyword is required");
  if (height < 0.0) error->all(FLERR, "Fix rock/loadratio: the height keyword is required");
  if (dsigma < 0.0) error->all(FLERR, "Fix rock/loadratio: the step keyword is required");
  if (nevery < 0) error->all(FLERR, "Fix rock/loadratio: the every keyword is required");
  sigma_req = sigma_start;
}

/* ---------------------------------------------------------------------- */

int FixRockLoadRatio::setmask()
{
  return POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixRockLoadRatio::init()
{
  walls.clear();
  for (const auto &wid : wall_ids) {
    auto w = dynamic_cast<FixRockWall *>(modify->get_fix_by_id(wid));
    if (!w) error->all(FLERR, "Fix rock/loadratio: fix {} is not a fix rock/wall", wid);
    if (!w->is_servo())
      error->all(FLERR, "Fix rock/loadratio: fix rock/wall {} must use the servo mode", wid);
    if (w->servo_follows_variable())
      error->all(FLERR,
                 "Fix rock/loadratio: fix rock/wall {} takes its servo target from a variable; "
                 "give it a number, rock/loadratio sets the target",
                 wid);
    walls.push_back(w);
  }
  if (!measure_var.empty()) {
    measure_index = input->variable->find(measure_var.c_str());
    if (measure_index < 0 || !input->variable->equalstyle(measure_index))
      error->all(FLERR, "Fix rock/loadratio measure: {} is not an equal-style variable",
                 measure_var);
  }
  group_count = group->count(igroup);
  if (group_count == 0) error->all(FLERR, "Fix rock/loadratio: the bearing group is empty");
  for (auto w : walls) w->set_servo_target(sigma_req);
}

/* ---------------------------------------------------------------------- */

void FixRockLoadRatio::setup(int)
{
  post_force(0);
}

/* ---------------------------------------------------------------------- */

double FixRockLoadRatio::sigma_measured()
{
  double s = 0.0;
  for (auto w : walls) s += w->compute_vector(FixRockWall::SIGMA);
  return s / walls.size();
}

/* ---------------------------------------------------------------------- */

double FixRockLoadRatio::fv_measured()
{
  if (measure_index < 0) return fv_required();
  return input->variable->compute_equal(measure_index);
}

/* ---------------------------------------------------------------------- */

void FixRockLoadRatio::post_force(int)
{
  // step the required stress when both errors are within the tolerance
  if (!update->setupflag && update->ntimestep % nevery == 0) {
    const double sm = sigma_measured();
    const double fm = fv_measured();
    const double fr = fv_required();
    bool ok = sigma_req <= 0.0 || std::fabs(sm - sigma_req) <= tol * sigma_req;
    for (auto w : walls) {
      const double s = w->compute_vector(FixRockWall::SIGMA);
      if (sigma_req > 0.0 && std::fabs(s - sigma_req) > tol * sigma_req) ok = false;
    }
    if (fr > 0.0 && std::fabs(fm - fr) > tol * fr) ok = false;
    if (ok) {
      sigma_req += dsigma;
      nincrements++;
    }
  }
  const double target =
      measure_index >= 0 ? ratio * fv_measured() / (height * thickness) : sigma_req;
  for (auto w : walls) w->set_servo_target(target);

  // the vertical load on the bearing group, shared by its atoms
  const double per_atom = fv_required() / group_count;
  double **f = atom->f;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) {
      f[i][0] += per_atom * dir[0];
      f[i][1] += per_atom * dir[1];
    }
}

/* ----------------------------------------------------------------------
   1 required axial stress, 2 required vertical force, 3 measured axial stress (mean of the
   walls), 4 measured vertical force, 5 measured ratio sigma h t / Fv, 6 stress increments
------------------------------------------------------------------------- */

double FixRockLoadRatio::compute_vector(int n)
{
  switch (n) {
    case SIGREQ:
      return sigma_req;
    case FVREQ:
      return fv_required();
    case SIGMEAS:
      return sigma_measured();
    case FVMEAS:
      return fv_measured();
    case RATIO: {
      const double fm = fv_measured();
      return fm != 0.0 ? sigma_measured() * height * thickness / fm : 0.0;
    }
    case NSTEPS:
      return static_cast<double>(nincrements);
  }
  return 0.0;
}

/* ---------------------------------------------------------------------- */

void FixRockLoadRatio::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  double list[2] = {sigma_req, (double) nincrements};
  int size = 2 * sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 2, fp);
}

/* ---------------------------------------------------------------------- */

void FixRockLoadRatio::restart(char *buf)
{
  auto list = (double *) buf;
  sigma_req = list[0];
  nincrements = static_cast<bigint>(list[1]);
}
