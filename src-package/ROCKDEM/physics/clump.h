/* ROCKDEM: rigid clumps of disks (doc/command_rock_clump.rst), LAMMPS-free.

   - find_contacts: every pair of disks closer than a gap tolerance, in the order of their
     sorted tag pairs (so the result does not depend on how the particles are stored);
   - stamp_clumps: the stamping logic of the reference (Cho's `cl_clpgen`): visit the contacts
     in turn; at each contact point draw a stamp radius r = clp_rad + clp_sd U[0,1); every
     particle not yet in a clump whose centre lies within r of that point (or, with
     overlap, that overlaps the stamp circle: centre within r + its radius) joins a new clump;
     stop as soon as the clumped fraction reaches the target. The list is walked again (new
     draws) while it is not reached, as the reference's outer loop does; it ends early when
     a pass clumped nobody and no free particle lies within the largest possible stamp of
     any contact point (the target is then out of reach), or after max_passes walks.
     Visiting order: a seeded random permutation of the contacts (default; PFC2D walks its
     contacts in the order they were made, which has no spatial order) or the sorted tag
     pairs. Options: retake (a stamp takes clumped particles too; they leave their old
     clump) and max_members (a stamp takes at most that many particles, the nearest first);
   - clump_stats: the share of particles in clumps of two or more, the size histogram and
     the mean grain diameter;
   - disc_body: mass properties of a clump of disks of one thickness: mass = sum of the
     member masses (the reference convention: overlaps are counted twice, not removed),
     centroid = mass-weighted mean of the centres, inertia = sum of the disc inertias
     plus parallel-axis terms, as the 3x3 tensor fix rigid/small reads.

   The stamp radius of contact (a, b) on pass k is uniform01(seed, min tag, max tag,
   STREAM_CLUMP_RADIUS, k) and its place in the random order a hash of (seed, min tag,
   max tag, STREAM_CLUMP_ORDER): pure functions of the seed and the two tags, so the clumps
   do not depend on the rank count or the storage order. */

#ifndef ROCKDEM_PHYSICS_CLUMP_H
#define ROCKDEM_PHYSICS_CLUMP_H

#include "random.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace ROCKDEM {

static constexpr uint64_t STREAM_CLUMP_RADIUS = 3;    // bond strengths use streams 1, 2
static constexpr uint64_t STREAM_CLUMP_ORDER = 4;

// a 2D box, periodic or not in x and y (lo and length are used only where periodic)
struct Box2D {
  bool px = false, py = false;
  double xlo = 0.0, ylo = 0.0, lx = 0.0, ly = 0.0;

  void min_image(double &dx, double &dy) const
  {
    if (px) dx -= lx * std::nearbyint(dx / lx);
    if (py) dy -= ly * std::nearbyint(dy / ly);
  }
};

// a pair of particles (indices into the particle arrays), i < j not required
struct ClumpContact {
  int i, j;
};

// contact point on the line of centres (PFC: x1 + (R1 - U/2) n, U = overlap; for a gap the
// middle of the gap), expressed from particle 1 with the minimum image
inline void contact_point(double x1, double y1, double r1, double x2, double y2, double r2,
                          const Box2D &box, double &cx, double &cy)
{
  double dx = x2 - x1, dy = y2 - y1;
  box.min_image(dx, dy);
  const double d = std::sqrt(dx * dx + dy * dy);
  const double s = (d > 0.0) ? 0.5 * (d + r1 - r2) / d : 0.0;
  cx = x1 + s * dx;
  cy = y1 + s * dy;
}

// uniform binning of the particles for range queries (periodic dimensions wrap)
class DiskGrid {
 public:
  DiskGrid(int n, const double *x, const double *y, double h, const Box2D &box) :
      box_(box), x_(x), y_(y)
  {
    double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;
    for (int k = 0; k < n; k++) {
      if (k == 0 || x[k] < xmin) xmin = x[k];
      if (k == 0 || x[k] > xmax) xmax = x[k];
      if (k == 0 || y[k] < ymin) ymin = y[k];
      if (k == 0 || y[k] > ymax) ymax = y[k];
    }
    if (box.px) {
      xlo_ = box.xlo;
      xlen_ = box.lx;
    } else {
      xlo_ = xmin;
      xlen_ = xmax - xmin;
    }
    if (box.py) {
      ylo_ = box.ylo;
      ylen_ = box.ly;
    } else {
      ylo_ = ymin;
      ylen_ = ymax - ymin;
    }
    // cells of side about h, no more cells than particles
    const double cap = std::sqrt(std::max(1, n)) + 1.0;
    nx_ = (h > 0.0) ? (int) std::min(cap, std::max(1.0, std::floor(xlen_ / h))) : 1;
    ny_ = (h > 0.0) ? (int) std::min(cap, std::max(1.0, std::floor(ylen_ / h))) : 1;
    hx_ = (xlen_ > 0.0) ? xlen_ / nx_ : 1.0;
    hy_ = (ylen_ > 0.0) ? ylen_ / ny_ : 1.0;
    head_.assign((size_t) nx_ * ny_, -1);
    next_.assign(n, -1);
    for (int k = n - 1; k >= 0; k--) {
      const int c = cell_of(x[k], y[k]);
      next_[k] = head_[c];
      head_[c] = k;
    }
  }

  // call f(k) for every particle k whose centre lies within r of (cx, cy) (minimum image)
  template <class F> void for_each_within(double cx, double cy, double r, F &&f) const
  {
    int ix0, ix1, iy0, iy1;
    range(cx, r, xlo_, hx_, nx_, box_.px, ix0, ix1);
    range(cy, r, ylo_, hy_, ny_, box_.py, iy0, iy1);
    const double r2 = r * r;
    for (int iy = iy0; iy <= iy1; iy++) {
      const int cy_ = wrap(iy, ny_);
      for (int ix = ix0; ix <= ix1; ix++) {
        const int cx_ = wrap(ix, nx_);
        for (int k = head_[(size_t) cy_ * nx_ + cx_]; k >= 0; k = next_[k]) {
          double dx = x_[k] - cx, dy = y_[k] - cy;
          box_.min_image(dx, dy);
          if (dx * dx + dy * dy <= r2) f(k);
        }
      }
    }
  }

 private:
  Box2D box_;
  const double *x_, *y_;
  double xlo_, ylo_, xlen_, ylen_, hx_, hy_;
  int nx_, ny_;
  std::vector<int> head_, next_;

  static int wrap(int i, int n) { return ((i % n) + n) % n; }

  int cell_of(double x, double y) const
  {
    int ix = (int) std::floor((x - xlo_) / hx_), iy = (int) std::floor((y - ylo_) / hy_);
    ix = box_.px ? wrap(ix, nx_) : std::min(std::max(ix, 0), nx_ - 1);
    iy = box_.py ? wrap(iy, ny_) : std::min(std::max(iy, 0), ny_ - 1);
    return iy * nx_ + ix;
  }

  // cell index range covering [c - r, c + r]; all cells once when it wraps past itself
  static void range(double c, double r, double lo, double h, int n, bool periodic, int &i0, int &i1)
  {
    i0 = (int) std::floor((c - r - lo) / h);
    i1 = (int) std::floor((c + r - lo) / h);
    if (periodic) {
      if (i1 - i0 + 1 >= n) {
        i0 = 0;
        i1 = n - 1;
      }
    } else {
      i0 = std::max(i0, 0);
      i1 = std::min(i1, n - 1);
    }
  }
};

// sort contacts by their tag pair (min tag, max tag), each stored with i the smaller tag
inline void sort_contacts_by_tag(std::vector<ClumpContact> &c, const int64_t *tag)
{
  for (auto &p : c)
    if (tag[p.i] > tag[p.j]) std::swap(p.i, p.j);
  std::sort(c.begin(), c.end(), [tag](const ClumpContact &a, const ClumpContact &b) {
    if (tag[a.i] != tag[b.i]) return tag[a.i] < tag[b.i];
    return tag[a.j] < tag[b.j];
  });
}

// relative tolerance on "touching": (R1 + R2)(1 + TOUCH_TOL) + gap, so that disks of a
// lattice that touch up to round-off count as touching with gap = 0
static constexpr double TOUCH_TOL = 1e-12;

// all pairs whose surfaces are at most `gap` apart (touching or overlapping pairs: gap = 0),
// sorted by tag pair
inline std::vector<ClumpContact> find_contacts(int n, const double *x, const double *y,
                                               const double *r, const int64_t *tag, double gap,
                                               const Box2D &box)
{
  double rmax = 0.0;
  for (int k = 0; k < n; k++) rmax = std::max(rmax, r[k]);
  const double reach = 2.0 * rmax + std::max(gap, 0.0);
  DiskGrid grid(n, x, y, reach, box);
  std::vector<ClumpContact> c;
  for (int i = 0; i < n; i++) {
    grid.for_each_within(x[i], y[i], reach, [&](int j) {
      if (tag[j] <= tag[i]) return;
      double dx = x[j] - x[i], dy = y[j] - y[i];
      box.min_image(dx, dy);
      const double lim = (r[i] + r[j]) * (1.0 + TOUCH_TOL) + gap;
      if (dx * dx + dy * dy <= lim * lim) c.push_back({i, j});
    });
  }
  sort_contacts_by_tag(c, tag);
  return c;
}

struct StampParams {
  double radius = 0.0;     // clp_rad
  double sd = 0.0;         // clp_sd: r = radius + sd * U[0,1)
  double target = 0.99;    // stop when (clumped particles) / n >= target
  uint64_t seed = 1;
  int max_passes = 1000;    // safety bound on walks of the contact list
  bool overlap = false;     // members: disks overlapping the stamp (false: centre inside it)
  enum Order { RANDOM, TAG } order = RANDOM;    // visiting order of the contacts
  bool retake = false;    // a stamp takes clumped particles too (they leave their clump)
  int max_members = 0;    // at most this many particles per stamp, nearest first (0: any)
};

struct StampResult {
  std::vector<int> clump;    // per particle: clump id 1..nclumps, 0 = free
  int nclumps = 0;
  int nclumped = 0;
  int passes = 0;          // walks of the contact list begun
  int stamps = 0;          // contact points visited (stamp radii drawn)
  int retaken = 0;         // particles moved from one clump to another (retake)
  bool reached = false;    // clumped fraction >= target
  double fraction(int n) const { return n > 0 ? double(nclumped) / n : 0.0; }
};

// stamp radius of contact (ta, tb) on pass k
inline double stamp_radius(const StampParams &p, int64_t ta, int64_t tb, int pass)
{
  const uint64_t lo = (uint64_t) std::min(ta, tb), hi = (uint64_t) std::max(ta, tb);
  return p.radius + p.sd * uniform01(p.seed, lo, hi, STREAM_CLUMP_RADIUS, (uint64_t) pass);
}

// the contacts in a seeded random permutation: sorted by a hash of (seed, tag pair), ties
// (never seen in practice) by the tag pair, so the order is a function of the seed and tags
inline std::vector<ClumpContact> random_order(const std::vector<ClumpContact> &c,
                                              const int64_t *tag, uint64_t seed)
{
  struct Keyed {
    uint64_t key;
    int64_t lo, hi;
    ClumpContact c;
  };
  std::vector<Keyed> k;
  k.reserve(c.size());
  for (const auto &e : c) {
    const int64_t lo = std::min(tag[e.i], tag[e.j]), hi = std::max(tag[e.i], tag[e.j]);
    k.push_back({hash_key(seed, (uint64_t) lo, (uint64_t) hi, STREAM_CLUMP_ORDER, 0), lo, hi, e});
  }
  std::sort(k.begin(), k.end(), [](const Keyed &a, const Keyed &b) {
    if (a.key != b.key) return a.key < b.key;
    if (a.lo != b.lo) return a.lo < b.lo;
    return a.hi < b.hi;
  });
  std::vector<ClumpContact> out;
  out.reserve(c.size());
  for (const auto &e : k) out.push_back(e.c);
  return out;
}

// clump ids renumbered 1..nclumps in order of creation, dropping clumps emptied by retakes
inline StampResult &compact_clumps(StampResult &res)
{
  int top = 0;
  for (int c : res.clump) top = std::max(top, c);
  std::vector<int> used(top + 1, 0), id(top + 1, 0);
  for (int c : res.clump) used[c] = 1;
  int nc = 0;
  for (int c = 1; c <= top; c++)
    if (used[c]) id[c] = ++nc;
  for (int &c : res.clump) c = id[c];
  res.nclumps = nc;
  return res;
}

// the contacts are visited in the order given (order TAG; find_contacts sorts by tag pair)
// or in random_order (order RANDOM)
inline StampResult stamp_clumps(int n, const double *x, const double *y, const double *r,
                                const int64_t *tag, const std::vector<ClumpContact> &contacts_in,
                                const StampParams &p, const Box2D &box)
{
  StampResult res;
  res.clump.assign(n, 0);
  auto reached = [&]() {
    return n > 0 && double(res.nclumped) >= p.target * double(n);
  };
  if (n == 0 || reached()) {
    res.reached = (n > 0);
    return res;
  }
  if (contacts_in.empty()) return res;
  const std::vector<ClumpContact> shuffled = (p.order == StampParams::RANDOM)
      ? random_order(contacts_in, tag, p.seed)
      : std::vector<ClumpContact>();
  const std::vector<ClumpContact> &contacts = (p.order == StampParams::RANDOM) ? shuffled
                                                                               : contacts_in;
  std::vector<int> size(1, 0);    // members of each clump (index 0 unused)
  double rdisk_max = 0.0;
  for (int k = 0; k < n; k++) rdisk_max = std::max(rdisk_max, r[k]);
  // the farthest centre a stamp can take
  const double rmax_stamp = p.radius + std::max(p.sd, 0.0) + (p.overlap ? rdisk_max : 0.0);
  DiskGrid grid(n, x, y, rmax_stamp, box);
  struct Candidate {
    double d2;
    int64_t tag;
    int k;
  };
  std::vector<Candidate> members;
  for (int pass = 0; pass < p.max_passes; pass++) {
    res.passes++;
    const int before = res.nclumped;
    for (const auto &c : contacts) {
      if (reached()) {
        res.reached = true;
        return compact_clumps(res);
      }
      const double rs = stamp_radius(p, tag[c.i], tag[c.j], pass);
      res.stamps++;
      double cx, cy;
      contact_point(x[c.i], y[c.i], r[c.i], x[c.j], y[c.j], r[c.j], box, cx, cy);
      members.clear();
      grid.for_each_within(cx, cy, p.overlap ? rs + rdisk_max : rs, [&](int k) {
        if (res.clump[k] != 0 && !p.retake) return;
        double dx = x[k] - cx, dy = y[k] - cy;
        box.min_image(dx, dy);
        const double d2 = dx * dx + dy * dy;
        if (p.overlap && d2 >= (rs + r[k]) * (rs + r[k])) return;
        members.push_back({d2, tag[k], k});
      });
      if (members.empty()) continue;
      if (p.max_members > 0 && (int) members.size() > p.max_members) {
        std::sort(members.begin(), members.end(), [](const Candidate &a, const Candidate &b) {
          return a.d2 != b.d2 ? a.d2 < b.d2 : a.tag < b.tag;
        });
        members.resize(p.max_members);
      }
      // a stamp that would only re-take one clump whole changes nothing: skip it
      if (p.retake) {
        const int c0 = res.clump[members[0].k];
        bool same = c0 != 0 && size[c0] == (int) members.size();
        for (const auto &m : members) same = same && res.clump[m.k] == c0;
        if (same) continue;
      }
      res.nclumps++;
      size.push_back(0);
      for (const auto &m : members) {
        int &ck = res.clump[m.k];
        if (ck != 0) {
          size[ck]--;
          res.retaken++;
        } else {
          res.nclumped++;
        }
        ck = res.nclumps;
        size[ck]++;
      }
    }
    if (reached()) {
      res.reached = true;
      return compact_clumps(res);
    }
    if (res.nclumped == before) {
      // a whole pass clumped nobody: go on only if some free particle is within the
      // largest possible stamp of some contact point
      bool reachable = false;
      for (const auto &c : contacts) {
        double cx, cy;
        contact_point(x[c.i], y[c.i], r[c.i], x[c.j], y[c.j], r[c.j], box, cx, cy);
        grid.for_each_within(cx, cy, rmax_stamp, [&](int k) {
          if (res.clump[k] == 0) reachable = true;
        });
        if (reachable) break;
      }
      if (!reachable) break;
    }
  }
  return compact_clumps(res);
}

// grains: clumps of two or more particles (a one-disk clump is dynamically a free disk)
struct ClumpStats {
  int nclumps = 0, ngrains = 0, in_grains = 0, max_members = 0;
  double share = 0.0;             // particles in grains / all particles
  double grain_diameter = 0.0;    // mean area-equivalent diameter 2 sqrt(sum R^2) of the grains
  double clump_diameter = 0.0;    // the same over all clumps, one-disk clumps included
  std::vector<int> histogram;     // histogram[s] = clumps of s particles (s >= 1)
};

inline ClumpStats clump_stats(int n, const double *r, const std::vector<int> &clump, int nclumps)
{
  ClumpStats st;
  st.nclumps = nclumps;
  std::vector<int> size(nclumps + 1, 0);
  std::vector<double> r2(nclumps + 1, 0.0);
  for (int k = 0; k < n; k++) {
    const int c = clump[k];
    if (c <= 0 || c > nclumps) continue;
    size[c]++;
    r2[c] += r[k] * r[k];
  }
  double dg = 0.0, dc = 0.0;
  for (int c = 1; c <= nclumps; c++) st.max_members = std::max(st.max_members, size[c]);
  st.histogram.assign(st.max_members + 1, 0);
  for (int c = 1; c <= nclumps; c++) {
    if (size[c] == 0) continue;
    st.histogram[size[c]]++;
    const double d = 2.0 * std::sqrt(r2[c]);
    dc += d;
    if (size[c] >= 2) {
      st.ngrains++;
      st.in_grains += size[c];
      dg += d;
    }
  }
  st.share = n > 0 ? double(st.in_grains) / n : 0.0;
  st.grain_diameter = st.ngrains > 0 ? dg / st.ngrains : 0.0;
  st.clump_diameter = nclumps > 0 ? dc / nclumps : 0.0;
  return st;
}

// mass properties of a rigid body of coplanar disks (z = 0), members given with unwrapped
// (contiguous) centres. Disc inertia: 1/2 m R^2 about z, 1/4 m R^2 about in-plane axes.
// Tensor as fix rigid/small stores it: ixx = sum(m R^2/4 + m dy^2), iyy = sum(m R^2/4 + m dx^2),
// izz = sum(m R^2/2 + m (dx^2 + dy^2)), ixy = -sum(m dx dy), ixz = iyz = 0.
// a member disc's share of its body's polar moment about the centroid, (dx, dy) away from it
inline double disc_member_izz(double m, double r, double dx, double dy)
{
  return 0.5 * (m * r * r) + m * (dx * dx + dy * dy);
}

struct DiscBody {
  double mass = 0.0, xc = 0.0, yc = 0.0;
  double ixx = 0.0, iyy = 0.0, izz = 0.0, ixy = 0.0;
};

inline DiscBody disc_body(int n, const double *m, const double *x, const double *y, const double *r)
{
  DiscBody b;
  if (n <= 0) return b;
  // centroid relative to the first member (keeps round-off small far from the origin)
  double sx = 0.0, sy = 0.0;
  for (int k = 0; k < n; k++) {
    b.mass += m[k];
    sx += m[k] * (x[k] - x[0]);
    sy += m[k] * (y[k] - y[0]);
  }
  b.xc = x[0] + sx / b.mass;
  b.yc = y[0] + sy / b.mass;
  const double ox = sx / b.mass, oy = sy / b.mass;
  for (int k = 0; k < n; k++) {
    const double dx = (x[k] - x[0]) - ox, dy = (y[k] - y[0]) - oy;
    const double mr2 = m[k] * r[k] * r[k];
    b.ixx += 0.25 * mr2 + m[k] * dy * dy;
    b.iyy += 0.25 * mr2 + m[k] * dx * dx;
    b.izz += disc_member_izz(m[k], r[k], dx, dy);
    b.ixy -= m[k] * dx * dy;
  }
  return b;
}

// linear and angular momentum of the members (about the centroid b), as the body's initial
// velocity of centre of mass and angular momentum: lz = sum(m (dx vy - dy vx) + m R^2/2 wz)
struct DiscMomentum {
  double vx = 0.0, vy = 0.0, lz = 0.0;
};

inline DiscMomentum disc_body_momentum(int n, const double *m, const double *x, const double *y,
                                       const double *r, const double *vx, const double *vy,
                                       const double *wz, const DiscBody &b)
{
  DiscMomentum p;
  if (n <= 0 || b.mass <= 0.0) return p;
  for (int k = 0; k < n; k++) {
    p.vx += m[k] * vx[k];
    p.vy += m[k] * vy[k];
    const double dx = x[k] - b.xc, dy = y[k] - b.yc;
    p.lz += m[k] * (dx * vy[k] - dy * vx[k]) + 0.5 * m[k] * r[k] * r[k] * wz[k];
  }
  p.vx /= b.mass;
  p.vy /= b.mass;
  return p;
}

}    // namespace ROCKDEM

#endif
