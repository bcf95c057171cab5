/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: measurement circles (doc/physics.md section 8, PFC 3.x).

   For each circle (centre, radius) a row of the global array: the porosity-corrected
   Love-Weber stress of the bodies whose centre lies in the circle,
     sigma_ij = -((1 - n) / sum_p V_p) sum_p sum_c (x_c - x_p)_i f_j(c -> p),
   reported compression positive (the sum itself is tension positive), its principal
   values and the angle of sigma1; the porosity n with partial disks counted by their lens
   area; the mean number of contacts and bonds per body; the least-squares velocity
   gradient of the bodies.

   Forces come from the styles that report interactions (rock_interactions.h): pair
   rock/contact, bond rock/pbond and fix rock/wall. Each interaction is
   accumulated on its atom (owned or ghost) as the branch-force product from the atom's
   centre, its net force and a count; a reverse communication brings the ghosts' shares
   home. A body is a free disk or a clump (a set of atoms with one centroid): a clump sums
   its members' external interactions with the branch moved to the centroid,
     sum_c (x_c - x_p) f = sum_members [ sum_c (x_c - x_i) f + (x_i - x_p) F_i ],
   and interactions inside a clump are dropped. Nothing runs unless an output asks.
------------------------------------------------------------------------- */

#include "compute_rock_circle.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair.h"
#include "update.h"

#include "physics/circle.h"
#include "physics/interaction.h"
#include "rock_args.h"
#include "rock_clump_bodies.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;

namespace {

// per-circle sums, added over ranks with one MPI_Allreduce
enum { S_BXX, S_BXY, S_BYX, S_BYY, S_VOLUME, S_NBODY, S_COUNT, S_SOLID, S_GRAD, NSUM };
constexpr int NBUF = S_GRAD + ROCKDEM::GradientSums::NSUM;

// forwards every reported interaction to the compute's per-atom accumulators
class CircleVisitor : public RockForceVisitor {
 public:
  explicit CircleVisitor(ComputeRockCircle *c) : compute(c) {}
  void interaction(RockInteraction kind, int i, int j, double fx, double fy, double, double cx,
                   double cy) override
  {
    compute->accumulate(kind, i, j, fx, fy, cx, cy);
  }

 private:
  ComputeRockCircle *compute;
};

}    // namespace

/* ----------------------------------------------------------------------
   minimum image of (dx, dy) in the xy plane; dv gets the matching change of the streaming
   velocity when fix deform remaps velocities (an image one box vector away moves h_rate
   faster), so that velocity gradients are continuous across periodic boundaries
------------------------------------------------------------------------- */

void ComputeRockCircle::minimum_image(double &dx, double &dy, double *dv) const
{
  const double *h = domain->h, *hr = domain->h_rate;
  const bool vremap = domain->deform_vremap && dv;
  if (domain->yperiodic) {
    while (std::fabs(dy) > 0.5 * h[1]) {
      const double s = dy < 0.0 ? 1.0 : -1.0;
      dy += s * h[1];
      dx += s * h[5];
      if (vremap) {
        dv[0] += s * hr[5];
        dv[1] += s * hr[1];
      }
    }
  }
  if (domain->xperiodic) {
    while (std::fabs(dx) > 0.5 * h[0]) {
      const double s = dx < 0.0 ? 1.0 : -1.0;
      dx += s * h[0];
      if (vremap) dv[0] += s * hr[0];
    }
  }
}

/* ----------------------------------------------------------------------
   compute ID group rock/circle x y r [x y r ...] [bodies atom|molecule|auto] [thickness t]
------------------------------------------------------------------------- */

ComputeRockCircle::ComputeRockCircle(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), bodystyle(BODY_AUTO), thickness(-1.0), tvalue(1.0), clumpbits(0),
    nmax(0), acc(nullptr), body(nullptr)
{
  if (domain->dimension != 2)
    error->all(FLERR, "Compute rock/circle requires a 2d simulation (dimension 2)");
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "Compute rock/circle requires atom attributes radius and rmass");

  int iarg = 3;
  while (iarg < narg && utils::is_double(arg[iarg])) {
    if (iarg + 3 > narg)
      error->all(FLERR, "Compute rock/circle: circle {} needs 3 numbers (x y r), got {}",
                 circles.size() + 1, narg - iarg);
    Circle c;
    c.x = ROCKDEM_LMP::numeric(FLERR, arg[iarg], lmp, "Compute rock/circle");
    c.y = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "Compute rock/circle");
    c.r = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 2], lmp, "Compute rock/circle");
    if (!(c.r > 0.0))
      error->all(FLERR, "Compute rock/circle: radius of circle {} must be > 0, got {}",
                 circles.size() + 1, arg[iarg + 2]);
    circles.push_back(c);
    iarg += 3;
  }
  if (circles.empty())
    error->all(FLERR, "Compute rock/circle needs at least one circle (x y r) after the style");

  while (iarg < narg) {
    if (strcmp(arg[iarg], "bodies") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute rock/circle bodies", error);
      if (strcmp(arg[iarg + 1], "atom") == 0)
        bodystyle = BODY_ATOM;
      else if (strcmp(arg[iarg + 1], "molecule") == 0)
        bodystyle = BODY_MOLECULE;
      else if (strcmp(arg[iarg + 1], "auto") == 0)
        bodystyle = BODY_AUTO;
      else
        error->all(FLERR, "Compute rock/circle: bodies must be atom, molecule or auto, got '{}'",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "thickness") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute rock/circle thickness", error);
      thickness = ROCKDEM_LMP::numeric(FLERR, arg[iarg + 1], lmp, "Compute rock/circle");
      if (!(thickness > 0.0))
        error->all(FLERR, "Compute rock/circle: thickness must be > 0, got {}", arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR,
                 "Compute rock/circle: unknown keyword '{}' (valid: bodies, thickness; a circle "
                 "is 3 numbers x y r)",
                 arg[iarg]);
    }
  }
  if (bodystyle == BODY_MOLECULE && !atom->molecule_flag)
    error->all(FLERR,
               "Compute rock/circle: bodies molecule requires molecule IDs (atom_style "
               "with a molecule attribute, e.g. bond)");

  array_flag = 1;
  size_array_rows = (int) circles.size();
  size_array_cols = NCOL;
  extarray = 0;
  comm_reverse = NACC;
  memory->create(array, size_array_rows, size_array_cols, "rock/circle:array");
  for (int n = 0; n < size_array_rows; n++)
    for (int c = 0; c < NCOL; c++) array[n][c] = 0.0;
}

/* ---------------------------------------------------------------------- */

ComputeRockCircle::~ComputeRockCircle()
{
  memory->destroy(array);
  memory->destroy(acc);
  memory->destroy(body);
}

/* ---------------------------------------------------------------------- */

void ComputeRockCircle::init()
{
  // a circle that misses the box measures nothing (porosity 1, zero stress): an input error
  for (size_t n = 0; n < circles.size(); n++) {
    const Circle &c = circles[n];
    const double dx = std::max({domain->boxlo[0] - c.x, 0.0, c.x - domain->boxhi[0]});
    const double dy = std::max({domain->boxlo[1] - c.y, 0.0, c.y - domain->boxhi[1]});
    if (dx * dx + dy * dy >= c.r * c.r)
      error->all(FLERR,
                 "Compute rock/circle {}: circle {} (x {} y {} r {}) lies wholly outside the box "
                 "[{}, {}] x [{}, {}]",
                 id, n + 1, c.x, c.y, c.r, domain->boxlo[0], domain->boxhi[0], domain->boxlo[1],
                 domain->boxhi[1]);
  }
  sources = find_rock_interactions(lmp);
  Pair *pair = force->pair_match("rock/contact", 1);
  int dim = 0;
  const auto *pthick = pair ? static_cast<const double *>(pair->extract("thickness", dim))
                            : nullptr;
  if (thickness > 0.0)
    tvalue = thickness;
  else
    tvalue = pthick ? *pthick : 1.0;

  // a rock/wall fix that did not report its forces would silently drop them: say so
  clumpbits = 0;
  for (const auto &ifix : modify->get_fix_list()) {
    int d = 0;
    if (!ifix->extract(RockInteractions::EXTRACT, d) &&
        utils::strmatch(ifix->style, "^rock/wall") && comm->me == 0)
      error->warning(FLERR,
                     "Compute rock/circle {}: fix {} ({}) does not report its forces: its wall "
                     "forces are left out of the circle stress",
                     id, ifix->id, ifix->style);
    if (ifix->rigid_flag) clumpbits |= ifix->groupbit;
  }
  if (bodystyle == BODY_AUTO && !atom->molecule_flag) clumpbits = 0;
  if (sources.empty() && comm->me == 0)
    error->warning(FLERR,
                   "Compute rock/circle {}: no pair rock/contact, bond rock/pbond or force-"
                   "reporting fix: the circle stress is zero",
                   id);
}

/* ---------------------------------------------------------------------- */

void ComputeRockCircle::grow()
{
  if (atom->nmax <= nmax) return;
  nmax = atom->nmax;
  memory->destroy(acc);
  memory->destroy(body);
  memory->create(acc, nmax, NACC, "rock/circle:acc");
  memory->create(body, nmax, "rock/circle:body");
}

/* ----------------------------------------------------------------------
   body of each owned and ghost atom: 0 = free disk, else the clump's molecule ID
------------------------------------------------------------------------- */

void ComputeRockCircle::assign_bodies()
{
  const int nall = atom->nlocal + atom->nghost;
  const tagint *mol = atom->molecule;
  const int *mask = atom->mask;
  for (int i = 0; i < nall; i++) {
    body[i] = 0;
    if (bodystyle == BODY_ATOM || !mol || mol[i] <= 0) continue;
    if (bodystyle == BODY_MOLECULE || (mask[i] & clumpbits)) body[i] = mol[i];
  }
}

/* ----------------------------------------------------------------------
   one interaction's force (fx, fy) on atom i at (cx, cy); partner j (atom index or -1)
------------------------------------------------------------------------- */

void ComputeRockCircle::accumulate(RockInteraction kind, int i, int j, double fx, double fy,
                                   double cx, double cy)
{
  // inside one clump: not an external force of the body (rigid fixes exclude these anyway)
  if (j >= 0 && body[i] != 0 && body[i] == body[j]) return;
  double **x = atom->x;
  double *a = acc[i];
  ROCKDEM::branch_add(a, cx - x[i][0], cy - x[i][1], fx, fy);
  a[A_FX] += fx;
  a[A_FY] += fy;
  // a bonded pair whose disks also touch is one interaction (PFC's bond sits on the
  // contact): the contact counted it already. The test is the one the pair style uses.
  if (kind == RockInteraction::BOND && sources.contacts && j >= 0) {
    const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1];
    if (ROCKDEM::disks_touch(dx * dx + dy * dy, atom->radius[i], atom->radius[j])) return;
  }
  a[A_COUNT] += 1.0;
}

/* ---------------------------------------------------------------------- */

void ComputeRockCircle::compute_array()
{
  invoked_array = update->ntimestep;

  grow();
  assign_bodies();
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < NACC; k++) acc[i][k] = 0.0;

  CircleVisitor vis(this);
  sources.each([&](RockInteractions &src) {
    src.visit_forces(vis);
  });
  // with newton on, shares of ghost atoms go home; with it off ghosts hold nothing
  if (force->newton) comm->reverse_comm(this);

  tagint maxmol = 0, mymax = 0;
  for (int i = 0; i < nlocal; i++) mymax = std::max(mymax, body[i]);
  MPI_Allreduce(&mymax, &maxmol, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  // centroid, velocity and first member of each clump
  if (maxmol > 0) clumps = ROCKDEM_LMP::clump_centroids(lmp, body, maxmol, groupbit, 0);

  const int nc = (int) circles.size();
  std::vector<double> mine(nc * NBUF, 0.0), all(nc * NBUF, 0.0);
  double **x = atom->x;
  double **v = atom->v;
  const double *radius = atom->radius;
  const imageint *image = atom->image;
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double rad = radius[i];
    const double vol = ROCKDEM::CIRCLE_PI * rad * rad * tvalue;

    // porosity: the part of this disk inside each circle
    for (int c = 0; c < nc; c++) {
      const Circle &cc = circles[c];
      double dx = x[i][0] - cc.x, dy = x[i][1] - cc.y;
      minimum_image(dx, dy, nullptr);
      const double reach = cc.r + rad;
      if (std::fabs(dx) >= reach || std::fabs(dy) >= reach) continue;
      mine[c * NBUF + S_SOLID] += ROCKDEM::lens_area(std::sqrt(dx * dx + dy * dy), cc.r, rad);
    }

    // the body this atom belongs to: its centre, velocity, and the branch shift
    double xp[2] = {x[i][0], x[i][1]}, vp[2] = {v[i][0], v[i][1]};
    double shift[4] = {0.0, 0.0, 0.0, 0.0};
    bool counts_body = true;
    if (body[i] != 0) {
      const size_t m = (size_t) body[i];
      double xu[3];
      domain->unmap(x[i], image[i], xu);
      xp[0] = clumps.xc[m];
      xp[1] = clumps.yc[m];
      vp[0] = clumps.vx[m];
      vp[1] = clumps.vy[m];
      ROCKDEM::branch_add(shift, xu[0] - xp[0], xu[1] - xp[1], acc[i][A_FX], acc[i][A_FY]);
      counts_body = tag[i] == clumps.first[m];
    }

    for (int c = 0; c < nc; c++) {
      const Circle &cc = circles[c];
      double dx = xp[0] - cc.x, dy = xp[1] - cc.y, dv[2] = {vp[0], vp[1]};
      minimum_image(dx, dy, dv);
      if (dx * dx + dy * dy > cc.r * cc.r) continue;
      double *s = &mine[c * NBUF];
      for (int k = 0; k < 4; k++) s[S_BXX + k] += acc[i][A_BXX + k] + shift[k];
      s[S_VOLUME] += vol;
      s[S_COUNT] += acc[i][A_COUNT];
      if (counts_body) {
        s[S_NBODY] += 1.0;
        double *gs = s + S_GRAD;
        using G = ROCKDEM::GradientSums;
        gs[G::N] += 1.0;
        gs[G::X] += dx;
        gs[G::Y] += dy;
        gs[G::VX] += dv[0];
        gs[G::VY] += dv[1];
        gs[G::XX] += dx * dx;
        gs[G::XY] += dx * dy;
        gs[G::YY] += dy * dy;
        gs[G::VXX] += dv[0] * dx;
        gs[G::VXY] += dv[0] * dy;
        gs[G::VYX] += dv[1] * dx;
        gs[G::VYY] += dv[1] * dy;
      }
    }
  }
  MPI_Allreduce(mine.data(), all.data(), nc * NBUF, MPI_DOUBLE, MPI_SUM, world);

  for (int c = 0; c < nc; c++) {
    const double *s = &all[c * NBUF];
    double *row = array[c];
    const double area = ROCKDEM::CIRCLE_PI * circles[c].r * circles[c].r;
    const double porosity = 1.0 - s[S_SOLID] / area;
    double sig[3];
    ROCKDEM::circle_stress(s + S_BXX, porosity, s[S_VOLUME], sig);
    const ROCKDEM::Principal2D p = ROCKDEM::principal_2d(sig[0], sig[1], sig[2]);
    double grad[4];
    ROCKDEM::velocity_gradient(s + S_GRAD, grad);
    row[C_SXX] = sig[0];
    row[C_SYY] = sig[1];
    row[C_SXY] = sig[2];
    row[C_S1] = p.s1;
    row[C_S3] = p.s3;
    row[C_ANGLE] = p.angle;
    row[C_POROSITY] = porosity;
    row[C_COORD] = s[S_NBODY] > 0.0 ? s[S_COUNT] / s[S_NBODY] : 0.0;
    for (int k = 0; k < 4; k++) row[C_DVXDX + k] = grad[k];
    row[C_NBODY] = s[S_NBODY];
  }
}

/* ---------------------------------------------------------------------- */

int ComputeRockCircle::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < NACC; k++) buf[m++] = acc[i][k];
  return m;
}

/* ---------------------------------------------------------------------- */

void ComputeRockCircle::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < NACC; k++) acc[list[i]][k] += buf[m++];
}

/* ---------------------------------------------------------------------- */

double ComputeRockCircle::memory_usage()
{
  return (double) nmax * (NACC * sizeof(double) + sizeof(tagint)) +
      (double) clumps.size() * (6 * sizeof(double) + sizeof(tagint));
}
