/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: rigid clumps (or bonded clusters) of disks by stamping
   (doc/physics.md section 5; Cho, Martin & Sego 2007, FISH function cl_clpgen).

   A one-off setup command. All disks of the group are gathered on rank 0 and sorted by tag,
   the contact list (pairs closer than a gap tolerance) is walked in a seeded random order
   (or in tag-pair order) and the stamping kernel (physics/clump.h) assigns clumps; rank 0
   broadcasts the result. Nothing depends on the rank count or the storage order, so 1 and N
   ranks give the same clumps.

   Molecule ids: clump c gets molecule id c (1..Nc, in stamping order); every free disk gets
   a unique id Nc+1, Nc+2, ... in tag order (so `neigh_modify exclude molecule/intra all` never
   excludes a pair of free disks, and `fix rigid/small molecule` would never lump free disks
   into one body). Clumps of two or more disks go into a group (default `clumped`) for
   `fix rigid/small clumped molecule infile FILE`: fix rigid/small refuses one-particle
   bodies, and a one-disk clump is dynamically a free disk (mass m, inertia m R^2 / 2 under
   `fix nve/sphere disc`), so one-disk clumps are left to the disk integrator.
   In periodic dimensions the image flags of clump members are reset so that each clump is
   contiguous when unwrapped, as fix rigid/small requires.

   mode existing does no stamping: the molecule ids shared by two or more disks of the group
   are the clumps (e.g. after read_data of a clumped specimen); it rebuilds the group, the
   image flags, the setup and the infile from the current positions and velocities.
------------------------------------------------------------------------- */

#include "rock_clump.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "input.h"
#include "memory.h"
#include "neighbor.h"
#include "rock_gather.h"
#include "rock_variables.h"
#include "variable.h"

#include "physics/clump.h"
#include "rock_args.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <vector>

using namespace LAMMPS_NS;

namespace {
// per-atom record gathered on rank 0
enum { G_TAG, G_X, G_Y, G_R, G_M, G_VX, G_VY, G_WZ, G_IX, G_IY, G_MOL, NG };
// per-atom result broadcast from rank 0
enum { R_TAG, R_MOL, R_IX, R_IY, R_RIGID, NR };
// summary broadcast from rank 0
enum {
  S_NCLUMPS,
  S_NRIGID,
  S_NSINGLE,
  S_NFREE,
  S_NCLUMPED,
  S_FRACTION,
  S_REACHED,
  S_PASSES,
  S_STAMPS,
  S_NCONTACTS,
  S_DIAMETER,
  S_EXTENT,
  S_MAXMEMBERS,
  S_MEANMEMBERS,
  S_SHARE,
  S_NGRAINS,
  S_GRAINDIAM,
  S_RETAKEN,
  NS
};
// clump-size histogram broadcast after the summary: sizes 1..HMAX-1, the last bin HMAX and more
constexpr int HMAX = 64;

inline int image_x(imageint im)
{
  return (int) (im & IMGMASK) - IMGMAX;
}
inline int image_y(imageint im)
{
  return (int) ((im >> IMGBITS) & IMGMASK) - IMGMAX;
}
inline int image_z(imageint im)
{
  return (int) (im >> IMG2BITS) - IMGMAX;
}
inline imageint pack_image(int ix, int iy, int iz)
{
  return ((imageint) (ix + IMGMAX) & IMGMASK) | (((imageint) (iy + IMGMAX) & IMGMASK) << IMGBITS) |
      (((imageint) (iz + IMGMAX) & IMGMASK) << IMG2BITS);
}
}    // namespace

/* ---------------------------------------------------------------------- */

RockClump::RockClump(LAMMPS *lmp) : Command(lmp) {}

namespace {

// the command's settings
struct Options {
  ROCKDEM::StampParams sp;
  enum Mode { CLUMP, CLUSTER, EXISTING } mode = CLUMP;
  bool setup = true;
  double gap = 0.0;
  std::string infile, gname;
  bool cluster() const { return mode == CLUSTER; }
  bool existing() const { return mode == EXISTING; }
  const char *what() const { return cluster() ? "cluster" : "clump"; }
  const char *modename() const
  {
    return cluster() ? "cluster" : (existing() ? "existing" : "clump");
  }
};

// the group's disks on rank 0 in tag order: everything below is a function of the tags and
// coordinates only
struct Disks {
  int n = 0;
  std::vector<int64_t> tg;
  std::vector<double> px, py, pr, pm, pvx, pvy, pwz;
  std::vector<int> pix, piy;
  std::vector<tagint> pmol;
  std::vector<double> ux, uy;    // unwrapped centres, each clump contiguous
};

Disks sorted_disks(std::vector<double> &all, int n)
{
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return all[(size_t) a * NG + G_TAG] < all[(size_t) b * NG + G_TAG];
  });
  Disks d;
  d.n = n;
  d.tg.resize(n);
  for (auto *v : {&d.px, &d.py, &d.pr, &d.pm, &d.pvx, &d.pvy, &d.pwz}) v->resize(n);
  d.pix.resize(n);
  d.piy.resize(n);
  d.pmol.resize(n);
  for (int k = 0; k < n; k++) {
    const double *g = &all[(size_t) order[k] * NG];
    d.tg[k] = (int64_t) g[G_TAG];
    d.px[k] = g[G_X];
    d.py[k] = g[G_Y];
    d.pr[k] = g[G_R];
    d.pm[k] = g[G_M];
    d.pvx[k] = g[G_VX];
    d.pvy[k] = g[G_VY];
    d.pwz[k] = g[G_WZ];
    d.pix[k] = (int) g[G_IX];
    d.piy[k] = (int) g[G_IY];
    d.pmol[k] = (tagint) g[G_MOL];
  }
  all.clear();
  all.shrink_to_fit();
  return d;
}

// the clump of each disk (1..nc, 0 = free), the molecule id of each clump, its members in tag
// order
struct Clumps {
  std::vector<int> clump;
  std::vector<tagint> mol{0};
  int nc = 0, nclumped = 0;
  std::vector<std::vector<int>> members;
};

// existing mode: molecule ids shared by two or more disks of the group are clumps, in id order
Clumps existing_clumps(const Disks &d, std::vector<double> &summary)
{
  const int n = d.n;
  Clumps c;
  c.clump.assign(n, 0);
  std::vector<int> byid(n);
  std::iota(byid.begin(), byid.end(), 0);
  std::stable_sort(byid.begin(), byid.end(), [&](int a, int b) {
    return d.pmol[a] < d.pmol[b];
  });
  for (int q = 0; q < n;) {
    int e = q;
    while (e < n && d.pmol[byid[e]] == d.pmol[byid[q]]) e++;
    if (e - q >= 2 && d.pmol[byid[q]] > 0) {
      c.nc++;
      c.mol.push_back(d.pmol[byid[q]]);
      for (int u = q; u < e; u++) c.clump[byid[u]] = c.nc;
      c.nclumped += e - q;
    }
    q = e;
  }
  summary[S_REACHED] = 1.0;
  return c;
}

// clump and cluster modes: the stamping kernel on the contact list
Clumps stamped_clumps(const Disks &d, const Options &o, const ROCKDEM::Box2D &box,
                      std::vector<double> &summary)
{
  const auto contacts =
      ROCKDEM::find_contacts(d.n, d.px.data(), d.py.data(), d.pr.data(), d.tg.data(), o.gap, box);
  const auto res = ROCKDEM::stamp_clumps(d.n, d.px.data(), d.py.data(), d.pr.data(), d.tg.data(),
                                         contacts, o.sp, box);
  Clumps c;
  c.clump = res.clump;
  c.nc = res.nclumps;
  c.nclumped = res.nclumped;
  for (int k = 1; k <= c.nc; k++) c.mol.push_back(k);
  summary[S_REACHED] = res.reached ? 1.0 : 0.0;
  summary[S_PASSES] = res.passes;
  summary[S_STAMPS] = res.stamps;
  summary[S_NCONTACTS] = (double) contacts.size();
  summary[S_RETAKEN] = res.retaken;
  return c;
}

// unwrapped, contiguous member coordinates (anchor: the member of smallest tag); image flags
// of the other members follow their anchor
void unwrap_members(Disks &d, const Clumps &c, const ROCKDEM::Box2D &box)
{
  d.ux.resize(d.n);
  d.uy.resize(d.n);
  for (int k = 0; k < d.n; k++) {
    d.ux[k] = d.px[k] + (box.px ? d.pix[k] * box.lx : 0.0);
    d.uy[k] = d.py[k] + (box.py ? d.piy[k] * box.ly : 0.0);
  }
  for (int cl = 1; cl <= c.nc; cl++) {
    const int a = c.members[cl][0];
    for (int k : c.members[cl]) {
      if (k == a) continue;
      double dx = d.ux[k] - d.ux[a], dy = d.uy[k] - d.uy[a];
      box.min_image(dx, dy);
      const double tx = d.ux[a] + dx, ty = d.uy[a] + dy;
      if (box.px) d.pix[k] += (int) std::lround((tx - d.ux[k]) / box.lx);
      if (box.py) d.piy[k] += (int) std::lround((ty - d.uy[k]) / box.ly);
      d.ux[k] = tx;
      d.uy[k] = ty;
    }
  }
}

// per disk: tag, molecule id (clumps 1..nc, free disks nc+1.. in tag order; existing:
// unchanged), image flags, rigid-clump membership; the clump counts into the summary
void fill_result(const Disks &d, const Clumps &c, bool existing, std::vector<double> &result,
                 std::vector<double> &summary)
{
  tagint nextfree = c.nc;
  int nrigid = 0, nsingle = 0, maxmembers = 0;
  for (int cl = 1; cl <= c.nc; cl++) {
    const int sz = (int) c.members[cl].size();
    if (sz >= 2)
      nrigid++;
    else
      nsingle++;
    maxmembers = std::max(maxmembers, sz);
  }
  for (int k = 0; k < d.n; k++) {
    double *o = &result[(size_t) k * NR];
    o[R_TAG] = (double) d.tg[k];
    const int cl = c.clump[k];
    if (existing)
      o[R_MOL] = (double) d.pmol[k];
    else
      o[R_MOL] = (double) (cl > 0 ? (tagint) cl : ++nextfree);
    o[R_IX] = d.pix[k];
    o[R_IY] = d.piy[k];
    o[R_RIGID] = (cl > 0 && c.members[cl].size() >= 2) ? 1.0 : 0.0;
  }
  summary[S_NCLUMPS] = c.nc;
  summary[S_NRIGID] = nrigid;
  summary[S_NSINGLE] = nsingle;
  summary[S_NFREE] = d.n - c.nclumped;
  summary[S_NCLUMPED] = c.nclumped;
  summary[S_FRACTION] = double(c.nclumped) / d.n;
  summary[S_MAXMEMBERS] = maxmembers;
  summary[S_MEANMEMBERS] = c.nc > 0 ? double(c.nclumped) / c.nc : 0.0;
}

// mass properties and momentum of each clump (the one routine, physics/clump.h), the largest
// centre span, the grain statistics and the size histogram
struct Bodies {
  std::vector<ROCKDEM::DiscBody> body;
  std::vector<ROCKDEM::DiscMomentum> momentum;
};

Bodies clump_bodies(const Disks &d, const Clumps &c, std::vector<double> &summary,
                    std::vector<double> &histogram)
{
  double maxextent = 0.0;
  Bodies b;
  b.body.resize(c.nc + 1);
  b.momentum.resize(c.nc + 1);
  for (int cl = 1; cl <= c.nc; cl++) {
    const auto &mb = c.members[cl];
    const int sz = (int) mb.size();
    std::vector<double> m(sz), xx(sz), yy(sz), rr(sz), vx(sz), vy(sz), wz(sz);
    for (int q = 0; q < sz; q++) {
      const int k = mb[q];
      m[q] = d.pm[k];
      xx[q] = d.ux[k];
      yy[q] = d.uy[k];
      rr[q] = d.pr[k];
      vx[q] = d.pvx[k];
      vy[q] = d.pvy[k];
      wz[q] = d.pwz[k];
    }
    b.body[cl] = ROCKDEM::disc_body(sz, m.data(), xx.data(), yy.data(), rr.data());
    b.momentum[cl] = ROCKDEM::disc_body_momentum(sz, m.data(), xx.data(), yy.data(), rr.data(),
                                                 vx.data(), vy.data(), wz.data(), b.body[cl]);
    for (int p = 0; p < sz; p++)
      for (int q = p + 1; q < sz; q++)
        maxextent = std::max(maxextent, std::hypot(xx[p] - xx[q], yy[p] - yy[q]));
  }
  const ROCKDEM::ClumpStats st = ROCKDEM::clump_stats(d.n, d.pr.data(), c.clump, c.nc);
  for (int sz = 1; sz < (int) st.histogram.size(); sz++)
    histogram[std::min(sz, HMAX)] += st.histogram[sz];
  summary[S_DIAMETER] = st.clump_diameter;
  summary[S_EXTENT] = maxextent;
  summary[S_SHARE] = st.share;
  summary[S_NGRAINS] = st.ngrains;
  summary[S_GRAINDIAM] = st.grain_diameter;
  return b;
}

}    // namespace

/* ----------------------------------------------------------------------
   the keywords after the group-ID
------------------------------------------------------------------------- */

static Options parse_options(LAMMPS *lmp, int narg, char **arg)
{
  Error *error = lmp->error;
  Options o;
  bool have_radius = false, have_seed = false;
  int iarg = 1;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "rock/clump " + key, error);
    const char *val = arg[iarg + 1];
    if (key == "radius") {
      o.sp.radius = ROCKDEM_LMP::numeric(FLERR, val, lmp, "rock/clump");
      if (o.sp.radius <= 0.0)
        error->all(FLERR, "Rock/clump: radius must be > 0, got {}", o.sp.radius);
      have_radius = true;
    } else if (key == "sd") {
      o.sp.sd = ROCKDEM_LMP::numeric(FLERR, val, lmp, "rock/clump");
      if (o.sp.sd < 0.0) error->all(FLERR, "Rock/clump: sd must be >= 0, got {}", o.sp.sd);
    } else if (key == "seed") {
      const bigint s = utils::bnumeric(FLERR, val, false, lmp);
      if (s <= 0) error->all(FLERR, "Rock/clump: seed must be a positive integer, got {}", s);
      o.sp.seed = (uint64_t) s;
      have_seed = true;
    } else if (key == "fraction") {
      o.sp.target = ROCKDEM_LMP::numeric(FLERR, val, lmp, "rock/clump");
      if (o.sp.target < 0.0 || o.sp.target > 1.0)
        error->all(FLERR, "Rock/clump: fraction must be in [0, 1], got {}", o.sp.target);
    } else if (key == "gap") {
      o.gap = ROCKDEM_LMP::numeric(FLERR, val, lmp, "rock/clump");
      if (o.gap < 0.0) error->all(FLERR, "Rock/clump: gap must be >= 0, got {}", o.gap);
    } else if (key == "mode") {
      if (strcmp(val, "clump") == 0)
        o.mode = Options::CLUMP;
      else if (strcmp(val, "cluster") == 0)
        o.mode = Options::CLUSTER;
      else if (strcmp(val, "existing") == 0)
        o.mode = Options::EXISTING;
      else
        error->all(FLERR, "Rock/clump: mode must be clump, cluster or existing, got '{}'", val);
    } else if (key == "infile") {
      o.infile = val;
    } else if (key == "group") {
      o.gname = val;
      if (o.gname == "all") error->all(FLERR, "Rock/clump: group must not be 'all'");
    } else if (key == "setup") {
      o.setup = utils::logical(FLERR, val, false, lmp) != 0;
    } else if (key == "select") {
      if (strcmp(val, "centre") == 0)
        o.sp.overlap = false;
      else if (strcmp(val, "overlap") == 0)
        o.sp.overlap = true;
      else
        error->all(FLERR, "Rock/clump: select must be centre or overlap, got '{}'", val);
    } else if (key == "order") {
      if (strcmp(val, "random") == 0)
        o.sp.order = ROCKDEM::StampParams::RANDOM;
      else if (strcmp(val, "tag") == 0)
        o.sp.order = ROCKDEM::StampParams::TAG;
      else
        error->all(FLERR, "Rock/clump: order must be random or tag, got '{}'", val);
    } else if (key == "retake") {
      o.sp.retake = utils::logical(FLERR, val, false, lmp) != 0;
    } else if (key == "max") {
      o.sp.max_members = utils::inumeric(FLERR, val, false, lmp);
      if (o.sp.max_members < 0)
        error->all(FLERR, "Rock/clump: max must be >= 0 disks per clump (0: no cap), got {}",
                   o.sp.max_members);
    } else if (key == "passes") {
      o.sp.max_passes = utils::inumeric(FLERR, val, false, lmp);
      if (o.sp.max_passes < 1)
        error->all(FLERR, "Rock/clump: passes must be >= 1, got {}", o.sp.max_passes);
    } else {
      error->all(
          FLERR,
          "Rock/clump: unknown keyword '{}' (valid: radius sd seed fraction gap select order "
          "retake max mode infile group setup passes)",
          key);
    }
    iarg += 2;
  }
  if (!o.existing() && !have_radius) error->all(FLERR, "Rock/clump: keyword radius is required");
  if (!o.existing() && !have_seed) error->all(FLERR, "Rock/clump: keyword seed is required");
  if (o.gname.empty()) o.gname = o.cluster() ? "clustered" : "clumped";
  if (o.gname == arg[0])
    error->all(FLERR, "Rock/clump: group {} must differ from the command's group-ID", o.gname);
  if (o.cluster() && !o.infile.empty())
    error->all(FLERR, "Rock/clump: infile is for rigid clumps, not with mode cluster");
  return o;
}

/* ----------------------------------------------------------------------
   the fix rigid/small infile of the clumps of two or more disks (rank 0)
------------------------------------------------------------------------- */

static void write_infile(LAMMPS *lmp, const std::string &infile, const Clumps &c, const Bodies &b,
                         int nrigid)
{
  FILE *fp = fopen(infile.c_str(), "w");
  if (!fp)
    lmp->error->one(FLERR, "Rock/clump: cannot open infile {}: {}", infile, utils::getsyserror());
  fmt::print(fp,
             "# fix rigid/small infile written by rock/clump: {} rigid clumps of 2 or more "
             "disks\n"
             "# disc mass properties: mass = sum of member masses (overlaps not removed),\n"
             "# izz = sum(m R^2/2 + m d^2), ixx, iyy = sum(m R^2/4 + m dy^2, dx^2), ixy = "
             "-sum(m dx dy)\n"
             "# id mass xcm ycm zcm ixx iyy izz ixy ixz iyz vxcm vycm vzcm lx ly lz ixcm "
             "iycm izcm\n{}\n",
             nrigid, nrigid);
  for (int cl = 1; cl <= c.nc; cl++) {
    if (c.members[cl].size() < 2) continue;
    const auto &q = b.body[cl];
    const auto &p = b.momentum[cl];
    fmt::print(fp,
               "{} {:.17g} {:.17g} {:.17g} 0 {:.17g} {:.17g} {:.17g} {:.17g} 0 0 "
               "{:.17g} {:.17g} 0 0 0 {:.17g} 0 0 0\n",
               c.mol[cl], q.mass, q.xc, q.yc, q.ixx, q.iyy, q.izz, q.ixy, p.vx, p.vy, p.lz);
  }
  fclose(fp);
}

/* ----------------------------------------------------------------------
   rock/clump group-ID radius R [sd S] seed N [fraction F] [gap G] [select centre|overlap]
              [order random|tag] [retake yes|no] [max N]
              [mode clump|cluster] [infile FILE] [group NAME] [setup yes|no] [passes N]
   in named steps: gather the group's disks on rank 0, choose the clumps there, apply them on
   every rank, set up the neighbor exclusion, report
------------------------------------------------------------------------- */

void RockClump::command(int narg, char **arg)
{
  if (domain->box_exist == 0)
    error->all(FLERR, "Rock/clump command before simulation box is defined");
  if (narg < 1) utils::missing_cmd_args(FLERR, "rock/clump", error);
  if (domain->dimension != 2)
    error->all(FLERR, "Rock/clump requires a 2d simulation (dimension 2)");
  if (!atom->molecule_flag)
    error->all(FLERR,
               "Rock/clump requires atom attribute molecule (e.g. atom_style hybrid sphere bond)");
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "Rock/clump requires atom attributes radius and rmass (atom_style sphere)");

  const int igroup = group->find(arg[0]);
  if (igroup < 0) error->all(FLERR, "Rock/clump: group {} does not exist", arg[0]);
  const int groupbit = group->bitmask[igroup];
  const Options o = parse_options(lmp, narg, arg);

  std::vector<double> all;
  const int n = gather(groupbit, arg[0], all);
  std::vector<double> result((size_t) n * NR, 0.0), summary(NS, 0.0), histogram(HMAX + 1, 0.0);
  if (comm->me == 0) {
    const ROCKDEM::Box2D box = ROCKDEM_LMP::box2d(lmp);
    Disks d = sorted_disks(all, n);
    Clumps c = o.existing() ? existing_clumps(d, summary) : stamped_clumps(d, o, box, summary);
    c.members.assign(c.nc + 1, {});
    for (int k = 0; k < n; k++)
      if (c.clump[k] > 0) c.members[c.clump[k]].push_back(k);
    unwrap_members(d, c, box);
    fill_result(d, c, o.existing(), result, summary);
    const Bodies b = clump_bodies(d, c, summary, histogram);
    if (!o.infile.empty()) write_infile(lmp, o.infile, c, b, (int) summary[S_NRIGID]);
  }
  MPI_Bcast(result.data(), n * NR, MPI_DOUBLE, 0, world);
  MPI_Bcast(summary.data(), NS, MPI_DOUBLE, 0, world);
  MPI_Bcast(histogram.data(), HMAX + 1, MPI_DOUBLE, 0, world);

  apply(result, n, groupbit, arg[0], o.gname, o.existing(),
        (tagint) (summary[S_NCLUMPS] + summary[S_NFREE]));
  std::string didsetup;
  if (!o.cluster() && o.setup && summary[S_NRIGID] > 0)
    didsetup = setup_neighbors(o.gname, summary[S_EXTENT]);
  report(o, n, summary, histogram, didsetup);
}

/* ----------------------------------------------------------------------
   the records of the group's disks on rank 0; returns their number (on every rank)
------------------------------------------------------------------------- */

int RockClump::gather(int groupbit, const char *gid, std::vector<double> &all)
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const imageint *image = atom->image;

  std::vector<double> mine;
  int nmine = 0, badradius = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (radius[i] <= 0.0 || rmass[i] <= 0.0) badradius++;
    const double rec[NG] = {(double) tag[i],
                            x[i][0],
                            x[i][1],
                            radius[i],
                            rmass[i],
                            v[i][0],
                            v[i][1],
                            atom->omega_flag ? omega[i][2] : 0.0,
                            (double) image_x(image[i]),
                            (double) image_y(image[i]),
                            (double) atom->molecule[i]};
    mine.insert(mine.end(), rec, rec + NG);
    nmine++;
  }
  int badall = 0;
  MPI_Allreduce(&badradius, &badall, 1, MPI_INT, MPI_SUM, world);
  if (badall)
    error->all(FLERR, "Rock/clump: {} disks of group {} have radius or mass <= 0", badall, gid);

  const int n = ROCKDEM_LMP::gather_records(lmp, mine, NG, all);
  if (n == 0) error->all(FLERR, "Rock/clump: group {} has no atoms", gid);
  return n;
}

/* ----------------------------------------------------------------------
   apply on every rank: molecule ids, image flags, the group of rigid clump members
------------------------------------------------------------------------- */

void RockClump::apply(const std::vector<double> &result, int n, int groupbit, const char *gid,
                      const std::string &gname, bool existing, tagint maxid)
{
  const int nlocal = atom->nlocal;
  int *mask = atom->mask;
  const tagint *tag = atom->tag;
  imageint *image = atom->image;
  int jgroup = group->find_or_create(gname.c_str());
  const int jbit = group->bitmask[jgroup];
  tagint *molecule = atom->molecule;
  int collide = 0;
  for (int i = 0; i < nlocal; i++) {
    mask[i] &= ~jbit;
    if (!(mask[i] & groupbit)) {
      if (!existing && molecule[i] >= 1 && molecule[i] <= maxid) collide++;
      continue;
    }
    const int k = ROCKDEM_LMP::find_tag(result, n, NR, R_TAG, (double) tag[i]);
    if (k < 0) error->one(FLERR, "Rock/clump: internal error, atom {} not in result", tag[i]);
    const double *o = &result[(size_t) k * NR];
    molecule[i] = (tagint) o[R_MOL];
    image[i] = pack_image((int) o[R_IX], (int) o[R_IY], image_z(image[i]));
    if (o[R_RIGID] > 0.0) mask[i] |= jbit;
  }
  int collideall = 0;
  MPI_Allreduce(&collide, &collideall, 1, MPI_INT, MPI_SUM, world);
  if (collideall && comm->me == 0)
    error->warning(FLERR,
                   "Rock/clump: {} atoms outside group {} have molecule ids in 1..{} that "
                   "rock/clump assigned",
                   collideall, gid, maxid);
}

/* ----------------------------------------------------------------------
   for fix rigid/small: intra-clump exclusion and a ghost cutoff spanning a clump; returns
   the commands it gave
------------------------------------------------------------------------- */

std::string RockClump::setup_neighbors(const std::string &gname, double extent)
{
  std::string didsetup;
  {
    input->one(fmt::format("neigh_modify exclude molecule/intra {}", gname));
    didsetup = fmt::format("neigh_modify exclude molecule/intra {}", gname);
    const double need = extent + neighbor->skin;
    if (comm->mode == Comm::SINGLE) {
      if (need > comm->cutghostuser) {
        input->one(fmt::format("comm_modify cutoff {:.10g}", need));
        didsetup += fmt::format("; comm_modify cutoff {:.10g}", need);
      }
    } else if (comm->me == 0) {
      error->warning(FLERR,
                     "Rock/clump: comm_modify mode multi: set a ghost cutoff of at least {} for "
                     "the clumps yourself",
                     need);
    }
  }
  return didsetup;
}

/* ----------------------------------------------------------------------
   results as internal variables, and the summary in the log
------------------------------------------------------------------------- */

void RockClump::report(const Options &o, int n, const std::vector<double> &summary,
                       const std::vector<double> &histogram, const std::string &didsetup)
{
  const std::vector<std::pair<const char *, double>> vars = {
      {"rock_clump_n", summary[S_NCLUMPS]},
      {"rock_clump_rigid", summary[S_NRIGID]},
      {"rock_clump_single", summary[S_NSINGLE]},
      {"rock_clump_free", summary[S_NFREE]},
      {"rock_clump_fraction", summary[S_FRACTION]},
      {"rock_clump_diameter", summary[S_DIAMETER]},
      {"rock_clump_extent", summary[S_EXTENT]},
      {"rock_clump_share", summary[S_SHARE]},
      {"rock_clump_grains", summary[S_NGRAINS]},
      {"rock_clump_grain_diameter", summary[S_GRAINDIAM]},
      {"rock_clump_max", summary[S_MAXMEMBERS]}};
  for (const auto &kv : vars) ROCKDEM_LMP::set_internal(lmp, kv.first, kv.second);
  // the histogram as "size:count" items, e.g. "1:640,2:150,3:60,4:12" (64+: 64 or more)
  std::string hist;
  for (int s = 1; s <= HMAX; s++)
    if (histogram[s] > 0.0)
      hist += fmt::format("{}{}{}:{}", hist.empty() ? "" : ",", s, s == HMAX ? "+" : "",
                          (bigint) histogram[s]);
  if (hist.empty()) hist = "none";
  input->variable->set(fmt::format("rock_clump_histogram string {}", hist));

  if (comm->me == 0) {
    std::string msg;
    if (o.existing())
      msg = fmt::format(
          "rock/clump (existing mode): {} disks, {} clumps from their molecule ids ({} of 2 or "
          "more disks in group {}; mean {:.3g}, max {} disks), {} free disks\n"
          "  clumped fraction {:.6g}\n",
          n, (bigint) summary[S_NCLUMPS], (bigint) summary[S_NRIGID], o.gname,
          summary[S_MEANMEMBERS], (bigint) summary[S_MAXMEMBERS], (bigint) summary[S_NFREE],
          summary[S_FRACTION]);
    else
      msg = fmt::format(
          "rock/clump ({} mode): {} disks, {} contacts, {} {}s ({} of one disk, {} of 2 or more "
          "disks in group {}; mean {:.3g}, max {} disks), {} free disks\n"
          "  clumped fraction {:.6g} (target {:.6g}{}), {} passes, {} stamps\n",
          o.modename(), n, (bigint) summary[S_NCONTACTS], (bigint) summary[S_NCLUMPS], o.what(),
          (bigint) summary[S_NSINGLE], (bigint) summary[S_NRIGID], o.gname, summary[S_MEANMEMBERS],
          (bigint) summary[S_MAXMEMBERS], (bigint) summary[S_NFREE], summary[S_FRACTION],
          o.sp.target, summary[S_REACHED] > 0.0 ? ", reached" : ", NOT reached",
          (bigint) summary[S_PASSES], (bigint) summary[S_STAMPS]);
    msg += fmt::format(
        "  mean {} diameter {:.6g} (area-equivalent 2 sqrt(sum R^2)), largest centre span "
        "{:.6g}\n",
        o.what(), summary[S_DIAMETER], summary[S_EXTENT]);
    msg += fmt::format(
        "  grains (2 or more disks): {}, holding a share {:.6g} of the disks, mean grain "
        "diameter {:.6g}\n  {} sizes (disks:count) {}\n",
        (bigint) summary[S_NGRAINS], summary[S_SHARE], summary[S_GRAINDIAM], o.what(), hist);
    if (!o.existing())
      msg += fmt::format(
          "  order {}, retake {}{}{}\n",
          o.sp.order == ROCKDEM::StampParams::RANDOM ? "random" : "tag", o.sp.retake ? "yes" : "no",
          o.sp.max_members > 0 ? fmt::format(", at most {} disks a clump", o.sp.max_members) : "",
          o.sp.retake ? fmt::format(", {} disks retaken", (bigint) summary[S_RETAKEN]) : "");
    if (!o.infile.empty()) msg += fmt::format("  wrote fix rigid/small infile {}\n", o.infile);
    if (!didsetup.empty()) msg += "  set " + didsetup + "\n";
    utils::logmesg(lmp, msg);
    if (summary[S_REACHED] == 0.0)
      error->warning(FLERR, "Rock/clump: clumped fraction {:.6g} is below the target {:.6g}",
                     summary[S_FRACTION], o.sp.target);
  }
}
