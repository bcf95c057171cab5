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

/* ----------------------------------------------------------------------
   rock/clump group-ID radius R [sd S] seed N [fraction F] [gap G] [select centre|overlap]
              [order random|tag] [retake yes|no] [max N]
              [mode clump|cluster] [infile FILE] [group NAME] [setup yes|no] [passes N]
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

  ROCKDEM::StampParams sp;
  enum { CLUMP, CLUSTER, EXISTING } mode = CLUMP;
  bool have_radius = false, have_seed = false, setup = true;
  double gap = 0.0;
  std::string infile, gname;

  int iarg = 1;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "rock/clump " + key, error);
    const char *val = arg[iarg + 1];
    if (key == "radius") {
      sp.radius = ROCKDEM_LMP::numeric(FLERR, val, lmp, "rock/clump");
      if (sp.radius <= 0.0) error->all(FLERR, "Rock/clump: radius must be > 0, got {}", sp.radius);
      have_radius = true;
    } else if (key == "sd") {
      sp.sd = ROCKDEM_LMP::numeric(FLERR, val, lmp, "rock/clump");
      if (sp.sd < 0.0) error->all(FLERR, "Rock/clump: sd must be >= 0, got {}", sp.sd);
    } else if (key == "seed") {
      const bigint s = utils::bnumeric(FLERR, val, false, lmp);
      if (s <= 0) error->all(FLERR, "Rock/clump: seed must be a positive integer, got {}", s);
      sp.seed = (uint64_t) s;
      have_seed = true;
    } else if (key == "fraction") {
      sp.target = ROCKDEM_LMP::numeric(FLERR, val, lmp, "rock/clump");
      if (sp.target < 0.0 || sp.target > 1.0)
        error->all(FLERR, "Rock/clump: fraction must be in [0, 1], got {}", sp.target);
    } else if (key == "gap") {
      gap = ROCKDEM_LMP::numeric(FLERR, val, lmp, "rock/clump");
      if (gap < 0.0) error->all(FLERR, "Rock/clump: gap must be >= 0, got {}", gap);
    } else if (key == "mode") {
      if (strcmp(val, "clump") == 0)
        mode = CLUMP;
      else if (strcmp(val, "cluster") == 0)
        mode = CLUSTER;
      else if (strcmp(val, "existing") == 0)
        mode = EXISTING;
      else
        error->all(FLERR, "Rock/clump: mode must be clump, cluster or existing, got '{}'", val);
    } else if (key == "infile") {
      infile = val;
    } else if (key == "group") {
      gname = val;
      if (gname == "all") error->all(FLERR, "Rock/clump: group must not be 'all'");
    } else if (key == "setup") {
      setup = utils::logical(FLERR, val, false, lmp) != 0;
    } else if (key == "select") {
      if (strcmp(val, "centre") == 0)
        sp.overlap = false;
      else if (strcmp(val, "overlap") == 0)
        sp.overlap = true;
      else
        error->all(FLERR, "Rock/clump: select must be centre or overlap, got '{}'", val);
    } else if (key == "order") {
      if (strcmp(val, "random") == 0)
        sp.order = ROCKDEM::StampParams::RANDOM;
      else if (strcmp(val, "tag") == 0)
        sp.order = ROCKDEM::StampParams::TAG;
      else
        error->all(FLERR, "Rock/clump: order must be random or tag, got '{}'", val);
    } else if (key == "retake") {
      sp.retake = utils::logical(FLERR, val, false, lmp) != 0;
    } else if (key == "max") {
      sp.max_members = utils::inumeric(FLERR, val, false, lmp);
      if (sp.max_members < 0)
        error->all(FLERR, "Rock/clump: max must be >= 0 disks per clump (0: no cap), got {}",
                   sp.max_members);
    } else if (key == "passes") {
      sp.max_passes = utils::inumeric(FLERR, val, false, lmp);
      if (sp.max_passes < 1)
        error->all(FLERR, "Rock/clump: passes must be >= 1, got {}", sp.max_passes);
    } else {
      error->all(
          FLERR,
          "Rock/clump: unknown keyword '{}' (valid: radius sd seed fraction gap select order "
          "retake max mode infile group setup passes)",
          key);
    }
    iarg += 2;
  }
  const bool cluster = (mode == CLUSTER), existing = (mode == EXISTING);
  if (!existing && !have_radius) error->all(FLERR, "Rock/clump: keyword radius is required");
  if (!existing && !have_seed) error->all(FLERR, "Rock/clump: keyword seed is required");
  if (gname.empty()) gname = cluster ? "clustered" : "clumped";
  if (gname == arg[0])
    error->all(FLERR, "Rock/clump: group {} must differ from the command's group-ID", gname);
  if (cluster && !infile.empty())
    error->all(FLERR, "Rock/clump: infile is for rigid clumps, not with mode cluster");
  const char *what = cluster ? "cluster" : "clump";
  const char *modename = cluster ? "cluster" : (existing ? "existing" : "clump");

  // gather the group's disks on rank 0

  const int nlocal = atom->nlocal;
  int *mask = atom->mask;
  tagint *tag = atom->tag;
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  double *radius = atom->radius, *rmass = atom->rmass;
  imageint *image = atom->image;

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
    error->all(FLERR, "Rock/clump: {} disks of group {} have radius or mass <= 0", badall, arg[0]);

  const int me = comm->me;
  std::vector<double> all;
  const int n = ROCKDEM_LMP::gather_records(lmp, mine, NG, all);
  if (n == 0) error->all(FLERR, "Rock/clump: group {} has no atoms", arg[0]);

  std::vector<double> result((size_t) n * NR, 0.0), summary(NS, 0.0), histogram(HMAX + 1, 0.0);

  if (me == 0) {
    // sort by tag: everything below is a function of the tags and coordinates only
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return all[(size_t) a * NG + G_TAG] < all[(size_t) b * NG + G_TAG];
    });
    std::vector<int64_t> tg(n);
    std::vector<double> px(n), py(n), pr(n), pm(n), pvx(n), pvy(n), pwz(n);
    std::vector<int> pix(n), piy(n);
    std::vector<tagint> pmol(n);
    for (int k = 0; k < n; k++) {
      const double *g = &all[(size_t) order[k] * NG];
      tg[k] = (int64_t) g[G_TAG];
      px[k] = g[G_X];
      py[k] = g[G_Y];
      pr[k] = g[G_R];
      pm[k] = g[G_M];
      pvx[k] = g[G_VX];
      pvy[k] = g[G_VY];
      pwz[k] = g[G_WZ];
      pix[k] = (int) g[G_IX];
      piy[k] = (int) g[G_IY];
      pmol[k] = (tagint) g[G_MOL];
    }
    all.clear();
    all.shrink_to_fit();

    ROCKDEM::Box2D box;
    box.px = domain->xperiodic != 0;
    box.py = domain->yperiodic != 0;
    box.xlo = domain->boxlo[0];
    box.ylo = domain->boxlo[1];
    box.lx = domain->xprd;
    box.ly = domain->yprd;

    // clump of each disk (1..nc, 0 = free) and the molecule id of each clump
    std::vector<int> clump(n, 0);
    std::vector<tagint> clump_mol(1, 0);
    int nc = 0, nclumped = 0;
    if (existing) {
      // molecule ids shared by two or more disks of the group are clumps, in id order
      std::vector<int> byid(n);
      std::iota(byid.begin(), byid.end(), 0);
      std::stable_sort(byid.begin(), byid.end(), [&](int a, int b) {
        return pmol[a] < pmol[b];
      });
      for (int q = 0; q < n;) {
        int e = q;
        while (e < n && pmol[byid[e]] == pmol[byid[q]]) e++;
        if (e - q >= 2 && pmol[byid[q]] > 0) {
          nc++;
          clump_mol.push_back(pmol[byid[q]]);
          for (int u = q; u < e; u++) clump[byid[u]] = nc;
          nclumped += e - q;
        }
        q = e;
      }
      summary[S_REACHED] = 1.0;
    } else {
      const auto contacts =
          ROCKDEM::find_contacts(n, px.data(), py.data(), pr.data(), tg.data(), gap, box);
      const auto res =
          ROCKDEM::stamp_clumps(n, px.data(), py.data(), pr.data(), tg.data(), contacts, sp, box);
      clump = res.clump;
      nc = res.nclumps;
      nclumped = res.nclumped;
      for (int c = 1; c <= nc; c++) clump_mol.push_back(c);
      summary[S_REACHED] = res.reached ? 1.0 : 0.0;
      summary[S_PASSES] = res.passes;
      summary[S_STAMPS] = res.stamps;
      summary[S_NCONTACTS] = (double) contacts.size();
      summary[S_RETAKEN] = res.retaken;
    }

    // members of each clump, in tag order
    std::vector<std::vector<int>> members(nc + 1);
    for (int k = 0; k < n; k++)
      if (clump[k] > 0) members[clump[k]].push_back(k);

    // unwrapped, contiguous member coordinates (anchor: the member of smallest tag)
    std::vector<double> ux(n), uy(n);
    for (int k = 0; k < n; k++) {
      ux[k] = px[k] + (box.px ? pix[k] * box.lx : 0.0);
      uy[k] = py[k] + (box.py ? piy[k] * box.ly : 0.0);
    }
    for (int c = 1; c <= nc; c++) {
      const int a = members[c][0];
      for (int k : members[c]) {
        if (k == a) continue;
        double dx = ux[k] - ux[a], dy = uy[k] - uy[a];
        box.min_image(dx, dy);
        const double tx = ux[a] + dx, ty = uy[a] + dy;
        if (box.px) pix[k] += (int) std::lround((tx - ux[k]) / box.lx);
        if (box.py) piy[k] += (int) std::lround((ty - uy[k]) / box.ly);
        ux[k] = tx;
        uy[k] = ty;
      }
    }

    // molecule ids: clumps 1..nc, free disks nc+1.. in tag order (existing: unchanged)
    tagint nextfree = nc;
    int nrigid = 0, nsingle = 0, maxmembers = 0;
    for (int c = 1; c <= nc; c++) {
      const int sz = (int) members[c].size();
      if (sz >= 2)
        nrigid++;
      else
        nsingle++;
      maxmembers = std::max(maxmembers, sz);
    }
    for (int k = 0; k < n; k++) {
      double *o = &result[(size_t) k * NR];
      o[R_TAG] = (double) tg[k];
      const int c = clump[k];
      if (existing)
        o[R_MOL] = (double) pmol[k];
      else
        o[R_MOL] = (double) (c > 0 ? (tagint) c : ++nextfree);
      o[R_IX] = pix[k];
      o[R_IY] = piy[k];
      o[R_RIGID] = (c > 0 && members[c].size() >= 2) ? 1.0 : 0.0;
    }

    // mass properties, statistics, infile
    double maxextent = 0.0;
    std::vector<ROCKDEM::DiscBody> bodies(nc + 1);
    std::vector<ROCKDEM::DiscMomentum> moms(nc + 1);
    for (int c = 1; c <= nc; c++) {
      const auto &mb = members[c];
      const int sz = (int) mb.size();
      std::vector<double> m(sz), xx(sz), yy(sz), rr(sz), vx(sz), vy(sz), wz(sz);
      for (int q = 0; q < sz; q++) {
        const int k = mb[q];
        m[q] = pm[k];
        xx[q] = ux[k];
        yy[q] = uy[k];
        rr[q] = pr[k];
        vx[q] = pvx[k];
        vy[q] = pvy[k];
        wz[q] = pwz[k];
      }
      bodies[c] = ROCKDEM::disc_body(sz, m.data(), xx.data(), yy.data(), rr.data());
      moms[c] = ROCKDEM::disc_body_momentum(sz, m.data(), xx.data(), yy.data(), rr.data(),
                                            vx.data(), vy.data(), wz.data(), bodies[c]);
      for (int a = 0; a < sz; a++)
        for (int b = a + 1; b < sz; b++)
          maxextent = std::max(maxextent, std::hypot(xx[a] - xx[b], yy[a] - yy[b]));
    }
    const ROCKDEM::ClumpStats st = ROCKDEM::clump_stats(n, pr.data(), clump, nc);
    for (int s = 1; s < (int) st.histogram.size(); s++)
      histogram[std::min(s, HMAX)] += st.histogram[s];

    summary[S_NCLUMPS] = nc;
    summary[S_NRIGID] = nrigid;
    summary[S_NSINGLE] = nsingle;
    summary[S_NFREE] = n - nclumped;
    summary[S_NCLUMPED] = nclumped;
    summary[S_FRACTION] = double(nclumped) / n;
    summary[S_DIAMETER] = st.clump_diameter;
    summary[S_EXTENT] = maxextent;
    summary[S_MAXMEMBERS] = maxmembers;
    summary[S_MEANMEMBERS] = nc > 0 ? double(nclumped) / nc : 0.0;
    summary[S_SHARE] = st.share;
    summary[S_NGRAINS] = st.ngrains;
    summary[S_GRAINDIAM] = st.grain_diameter;

    if (!infile.empty()) {
      FILE *fp = fopen(infile.c_str(), "w");
      if (!fp)
        error->one(FLERR, "Rock/clump: cannot open infile {}: {}", infile, utils::getsyserror());
      fmt::print(fp,
                 "# fix rigid/small infile written by rock/clump: {} rigid clumps of 2 or more "
                 "disks\n"
                 "# disc mass properties: mass = sum of member masses (overlaps not removed),\n"
                 "# izz = sum(m R^2/2 + m d^2), ixx, iyy = sum(m R^2/4 + m dy^2, dx^2), ixy = "
                 "-sum(m dx dy)\n"
                 "# id mass xcm ycm zcm ixx iyy izz ixy ixz iyz vxcm vycm vzcm lx ly lz ixcm "
                 "iycm izcm\n{}\n",
                 nrigid, nrigid);
      for (int c = 1; c <= nc; c++) {
        if (members[c].size() < 2) continue;
        const auto &b = bodies[c];
        const auto &p = moms[c];
        fmt::print(fp,
                   "{} {:.17g} {:.17g} {:.17g} 0 {:.17g} {:.17g} {:.17g} {:.17g} 0 0 "
                   "{:.17g} {:.17g} 0 0 0 {:.17g} 0 0 0\n",
                   clump_mol[c], b.mass, b.xc, b.yc, b.ixx, b.iyy, b.izz, b.ixy, p.vx, p.vy, p.lz);
      }
      fclose(fp);
    }
  }

  MPI_Bcast(result.data(), n * NR, MPI_DOUBLE, 0, world);
  MPI_Bcast(summary.data(), NS, MPI_DOUBLE, 0, world);
  MPI_Bcast(histogram.data(), HMAX + 1, MPI_DOUBLE, 0, world);

  // apply: molecule ids, image flags, group of rigid clump members

  int jgroup = group->find_or_create(gname.c_str());
  const int jbit = group->bitmask[jgroup];
  tagint *molecule = atom->molecule;
  const tagint maxid = (tagint) (summary[S_NCLUMPS] + summary[S_NFREE]);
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
  if (collideall && me == 0)
    error->warning(FLERR,
                   "Rock/clump: {} atoms outside group {} have molecule ids in 1..{} that "
                   "rock/clump assigned",
                   collideall, arg[0], maxid);

  // intra-clump exclusion and a ghost cutoff spanning a clump, for fix rigid/small

  const double extent = summary[S_EXTENT];
  std::string didsetup;
  if (!cluster && setup && summary[S_NRIGID] > 0) {
    input->one(fmt::format("neigh_modify exclude molecule/intra {}", gname));
    didsetup = fmt::format("neigh_modify exclude molecule/intra {}", gname);
    const double need = extent + neighbor->skin;
    if (comm->mode == Comm::SINGLE) {
      if (need > comm->cutghostuser) {
        input->one(fmt::format("comm_modify cutoff {:.10g}", need));
        didsetup += fmt::format("; comm_modify cutoff {:.10g}", need);
      }
    } else if (me == 0) {
      error->warning(FLERR,
                     "Rock/clump: comm_modify mode multi: set a ghost cutoff of at least {} for "
                     "the clumps yourself",
                     need);
    }
  }

  // results as internal variables, and the summary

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

  if (me == 0) {
    std::string msg;
    if (existing)
      msg = fmt::format(
          "rock/clump (existing mode): {} disks, {} clumps from their molecule ids ({} of 2 or "
          "more disks in group {}; mean {:.3g}, max {} disks), {} free disks\n"
          "  clumped fraction {:.6g}\n",
          n, (bigint) summary[S_NCLUMPS], (bigint) summary[S_NRIGID], gname, summary[S_MEANMEMBERS],
          (bigint) summary[S_MAXMEMBERS], (bigint) summary[S_NFREE], summary[S_FRACTION]);
    else
      msg = fmt::format(
          "rock/clump ({} mode): {} disks, {} contacts, {} {}s ({} of one disk, {} of 2 or more "
          "disks in group {}; mean {:.3g}, max {} disks), {} free disks\n"
          "  clumped fraction {:.6g} (target {:.6g}{}), {} passes, {} stamps\n",
          modename, n, (bigint) summary[S_NCONTACTS], (bigint) summary[S_NCLUMPS], what,
          (bigint) summary[S_NSINGLE], (bigint) summary[S_NRIGID], gname, summary[S_MEANMEMBERS],
          (bigint) summary[S_MAXMEMBERS], (bigint) summary[S_NFREE], summary[S_FRACTION], sp.target,
          summary[S_REACHED] > 0.0 ? ", reached" : ", NOT reached", (bigint) summary[S_PASSES],
          (bigint) summary[S_STAMPS]);
    msg += fmt::format(
        "  mean {} diameter {:.6g} (area-equivalent 2 sqrt(sum R^2)), largest centre span "
        "{:.6g}\n",
        what, summary[S_DIAMETER], extent);
    msg += fmt::format(
        "  grains (2 or more disks): {}, holding a share {:.6g} of the disks, mean grain "
        "diameter {:.6g}\n  {} sizes (disks:count) {}\n",
        (bigint) summary[S_NGRAINS], summary[S_SHARE], summary[S_GRAINDIAM], what, hist);
    if (!existing)
      msg += fmt::format(
          "  order {}, retake {}{}{}\n",
          sp.order == ROCKDEM::StampParams::RANDOM ? "random" : "tag", sp.retake ? "yes" : "no",
          sp.max_members > 0 ? fmt::format(", at most {} disks a clump", sp.max_members) : "",
          sp.retake ? fmt::format(", {} disks retaken", (bigint) summary[S_RETAKEN]) : "");
    if (!infile.empty()) msg += fmt::format("  wrote fix rigid/small infile {}\n", infile);
    if (!didsetup.empty()) msg += "  set " + didsetup + "\n";
    utils::logmesg(lmp, msg);
    if (summary[S_REACHED] == 0.0)
      error->warning(FLERR, "Rock/clump: clumped fraction {:.6g} is below the target {:.6g}",
                     summary[S_FRACTION], sp.target);
  }
}
