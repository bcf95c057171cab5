// GoogleTest of the clump kernels (physics/clump.h): stamping and disc mass properties
#include "physics/clump.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <set>
#include <vector>

using namespace ROCKDEM;

namespace {

// hexagonal packing of touching disks of radius R (nx columns, ny rows), tags 1..n
struct Packing {
  std::vector<double> x, y, r;
  std::vector<int64_t> tag;
  int n() const { return (int) x.size(); }
};

Packing hex(int nx, int ny, double R)
{
  Packing p;
  const double a = 2.0 * R, h = a * std::sqrt(3.0) / 2.0;
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++) {
      p.x.push_back(i * a + (j % 2) * 0.5 * a);
      p.y.push_back(j * h);
      p.r.push_back(R);
      p.tag.push_back((int64_t) p.x.size());
    }
  return p;
}

// random loose packing with radii in [rmin, rmax] (no overlap check: just a cloud)
Packing cloud(int n, double L, double rmin, double rmax, unsigned seed)
{
  Packing p;
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < n; k++) {
    p.x.push_back(L * u(g));
    p.y.push_back(L * u(g));
    p.r.push_back(rmin + (rmax - rmin) * u(g));
    p.tag.push_back(k + 1);
  }
  return p;
}

StampResult stamp(const Packing &p, const StampParams &sp, double gap = 1e-12,
                  const Box2D &box = Box2D())
{
  auto c = find_contacts(p.n(), p.x.data(), p.y.data(), p.r.data(), p.tag.data(), gap, box);
  return stamp_clumps(p.n(), p.x.data(), p.y.data(), p.r.data(), p.tag.data(), c, sp, box);
}

// the clump id of each particle, keyed by tag (storage-order independent view)
std::vector<int> by_tag(const Packing &p, const StampResult &res)
{
  std::vector<int> out(p.n() + 1, -1);
  for (int k = 0; k < p.n(); k++) out[p.tag[k]] = res.clump[k];
  return out;
}

}    // namespace

/* ---------------------------------------------------------------------- mass properties */

TEST(ClumpMass, OneDiskIsHalfMR2)
{
  const double m = 2.7, x = 0.3, y = -1.1, r = 0.25;
  const DiscBody b = disc_body(1, &m, &x, &y, &r);
  EXPECT_DOUBLE_EQ(b.mass, m);
  EXPECT_DOUBLE_EQ(b.xc, x);
  EXPECT_DOUBLE_EQ(b.yc, y);
  EXPECT_DOUBLE_EQ(b.izz, 0.5 * m * r * r);
  EXPECT_DOUBLE_EQ(b.ixx, 0.25 * m * r * r);
  EXPECT_DOUBLE_EQ(b.iyy, 0.25 * m * r * r);
  EXPECT_EQ(b.ixy, 0.0);
}

TEST(ClumpMass, TwoDisksParallelAxis)
{
  // unequal disks on a tilted line: centroid and the parallel-axis sum by hand
  const double m[2] = {1.0, 3.0}, r[2] = {0.5, 0.8};
  const double x[2] = {10.0, 10.0 + 1.2 * std::cos(0.4)}, y[2] = {5.0, 5.0 + 1.2 * std::sin(0.4)};
  const DiscBody b = disc_body(2, m, x, y, r);
  const double M = 4.0, xc = (x[0] + 3 * x[1]) / 4, yc = (y[0] + 3 * y[1]) / 4;
  EXPECT_DOUBLE_EQ(b.mass, M);
  EXPECT_NEAR(b.xc, xc, 1e-14);
  EXPECT_NEAR(b.yc, yc, 1e-14);
  double izz = 0, ixx = 0, iyy = 0, ixy = 0;
  for (int k = 0; k < 2; k++) {
    const double dx = x[k] - xc, dy = y[k] - yc;
    izz += 0.5 * m[k] * r[k] * r[k] + m[k] * (dx * dx + dy * dy);
    ixx += 0.25 * m[k] * r[k] * r[k] + m[k] * dy * dy;
    iyy += 0.25 * m[k] * r[k] * r[k] + m[k] * dx * dx;
    ixy -= m[k] * dx * dy;
  }
  EXPECT_NEAR(b.izz, izz, 1e-13 * izz);
  EXPECT_NEAR(b.ixx, ixx, 1e-13 * izz);
  EXPECT_NEAR(b.iyy, iyy, 1e-13 * izz);
  EXPECT_NEAR(b.ixy, ixy, 1e-13 * izz);
  // reduced-mass form of the parallel-axis term: m1 m2 / M d^2 = 3/4 * 1.44
  EXPECT_NEAR(b.izz, 0.5 * (0.25 + 3 * 0.64) + 0.75 * 1.44, 1e-13);
  // perpendicular-axis theorem for planar bodies
  EXPECT_NEAR(b.izz, b.ixx + b.iyy, 1e-13 * izz);
}

TEST(ClumpMass, ThreeDisksSymmetricTriangle)
{
  // equilateral triangle of touching equal disks: I = 3 (m R^2 / 2 + m (2R/sqrt3)^2)
  const double R = 0.1, m = 2.0;
  const double xs[3] = {0.0, 2 * R, R}, ys[3] = {0.0, 0.0, R * std::sqrt(3.0)};
  const double ms[3] = {m, m, m}, rs[3] = {R, R, R};
  const DiscBody b = disc_body(3, ms, xs, ys, rs);
  EXPECT_NEAR(b.izz, 3 * (0.5 * m * R * R + m * 4 * R * R / 3), 1e-15);
  EXPECT_NEAR(b.ixx, b.iyy, 1e-15);
  EXPECT_NEAR(b.ixy, 0.0, 1e-15);
}

TEST(ClumpMass, MomentumOfRigidRotation)
{
  // members moving as a rigid body (v = vc + w x d, omega = w): L = I w, vcm = vc
  const double m[3] = {1.0, 2.0, 1.5}, r[3] = {0.3, 0.5, 0.4};
  const double x[3] = {0.0, 0.8, 0.3}, y[3] = {0.0, 0.1, 0.75};
  const DiscBody b = disc_body(3, m, x, y, r);
  const double w = 2.5, vcx = 0.3, vcy = -0.2;
  double vx[3], vy[3], wz[3];
  for (int k = 0; k < 3; k++) {
    vx[k] = vcx - w * (y[k] - b.yc);
    vy[k] = vcy + w * (x[k] - b.xc);
    wz[k] = w;
  }
  const DiscMomentum p = disc_body_momentum(3, m, x, y, r, vx, vy, wz, b);
  EXPECT_NEAR(p.vx, vcx, 1e-15);
  EXPECT_NEAR(p.vy, vcy, 1e-15);
  EXPECT_NEAR(p.lz, b.izz * w, 1e-14);
}

/* ---------------------------------------------------------------------- contacts */

TEST(ClumpContacts, HexLatticeCountAndOrder)
{
  const Packing p = hex(6, 5, 1.0);
  auto c = find_contacts(p.n(), p.x.data(), p.y.data(), p.r.data(), p.tag.data(), 1e-9, Box2D());
  // bonds in a 6x5 hex patch: rows 5*5, between rows 4 rows * (2*6-1)
  EXPECT_EQ((int) c.size(), 5 * 5 + 4 * 11);
  for (size_t k = 0; k < c.size(); k++) {
    EXPECT_LT(p.tag[c[k].i], p.tag[c[k].j]);
    if (k > 0) {
      const auto a = std::make_pair(p.tag[c[k - 1].i], p.tag[c[k - 1].j]);
      const auto b = std::make_pair(p.tag[c[k].i], p.tag[c[k].j]);
      EXPECT_LT(a, b);
    }
  }
  // a gap tolerance below the spacing finds nothing
  Packing q = p;
  for (auto &r : q.r) r = 0.99;
  EXPECT_TRUE(find_contacts(q.n(), q.x.data(), q.y.data(), q.r.data(), q.tag.data(), 0.01, Box2D())
                  .empty());
  EXPECT_EQ(find_contacts(q.n(), q.x.data(), q.y.data(), q.r.data(), q.tag.data(), 0.0201, Box2D())
                .size(),
            c.size());
}

TEST(ClumpContacts, PeriodicMinimumImage)
{
  // two disks touching across the periodic x boundary
  Packing p;
  p.x = {0.5, 9.5};
  p.y = {1.0, 1.0};
  p.r = {0.5, 0.5};
  p.tag = {1, 2};
  Box2D box;
  box.px = true;
  box.xlo = 0.0;
  box.lx = 10.0;
  auto c = find_contacts(2, p.x.data(), p.y.data(), p.r.data(), p.tag.data(), 1e-9, box);
  ASSERT_EQ(c.size(), 1u);
  double cx, cy;
  contact_point(p.x[0], p.y[0], p.r[0], p.x[1], p.y[1], p.r[1], box, cx, cy);
  EXPECT_NEAR(cx, 0.0, 1e-14);
  EXPECT_NEAR(cy, 1.0, 1e-14);
  EXPECT_TRUE(
      find_contacts(2, p.x.data(), p.y.data(), p.r.data(), p.tag.data(), 1e-9, Box2D()).empty());
  // a stamp at that contact takes both disks
  StampParams sp;
  sp.radius = 0.6;
  sp.target = 1.0;
  auto res = stamp_clumps(2, p.x.data(), p.y.data(), p.r.data(), p.tag.data(), c, sp, box);
  EXPECT_EQ(res.nclumps, 1);
  EXPECT_EQ(res.clump[0], 1);
  EXPECT_EQ(res.clump[1], 1);
}

TEST(ClumpContacts, ContactPointOnLineOfCentres)
{
  double cx, cy;
  // overlap 0.2: PFC puts the point at x1 + (R1 - U/2) n
  contact_point(0.0, 0.0, 1.0, 1.3, 0.0, 0.5, Box2D(), cx, cy);
  EXPECT_NEAR(cx, 1.0 - 0.1, 1e-15);
  EXPECT_NEAR(cy, 0.0, 1e-15);
}

/* ---------------------------------------------------------------------- stamping */

TEST(ClumpStamp, DeterministicAndOrderIndependent)
{
  const Packing p = hex(12, 10, 1.0);
  StampParams sp;
  sp.radius = 1.5;
  sp.sd = 1.0;
  sp.seed = 7;
  const StampResult a = stamp(p, sp), b = stamp(p, sp);
  EXPECT_EQ(a.clump, b.clump);
  EXPECT_EQ(a.nclumps, b.nclumps);

  // the same particles stored in another order give the same clump of every tag
  Packing q;
  std::vector<int> perm(p.n());
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937 g(3);
  std::shuffle(perm.begin(), perm.end(), g);
  for (int k : perm) {
    q.x.push_back(p.x[k]);
    q.y.push_back(p.y[k]);
    q.r.push_back(p.r[k]);
    q.tag.push_back(p.tag[k]);
  }
  EXPECT_EQ(by_tag(p, a), by_tag(q, stamp(q, sp)));

  // a shuffled contact list, re-sorted by tag, visits the same contacts in the same order
  auto c = find_contacts(p.n(), p.x.data(), p.y.data(), p.r.data(), p.tag.data(), 1e-9, Box2D());
  auto cs = c;
  std::shuffle(cs.begin(), cs.end(), g);
  for (auto &e : cs) std::swap(e.i, e.j);
  sort_contacts_by_tag(cs, p.tag.data());
  ASSERT_EQ(cs.size(), c.size());
  for (size_t k = 0; k < c.size(); k++) {
    EXPECT_EQ(cs[k].i, c[k].i);
    EXPECT_EQ(cs[k].j, c[k].j);
  }

  // another seed gives other clumps
  sp.seed = 8;
  EXPECT_NE(a.clump, stamp(p, sp).clump);
}

// a row of 4 touching disks of radius 1, centres x = 0, 2, 4, 6, tags 1..4 left to right
Packing row4()
{
  Packing p;
  for (int k = 0; k < 4; k++) {
    p.x.push_back(2.0 * k);
    p.y.push_back(0.0);
    p.r.push_back(1.0);
    p.tag.push_back(k + 1);
  }
  return p;
}

TEST(ClumpStamp, VisitsContactsInTagOrder)
{
  // a row of 4 touching disks, tags 1..4 left to right; a stamp of radius 1.2 at the first
  // contact (1,2) takes disks 1, 2; the next contact (2,3) takes 3; (3,4) takes 4
  Packing p = row4();
  StampParams sp;
  sp.radius = 1.2;
  sp.target = 1.0;
  sp.order = StampParams::TAG;
  StampResult r = stamp(p, sp);
  EXPECT_EQ(r.nclumps, 3);
  EXPECT_EQ(by_tag(p, r), (std::vector<int>{-1, 1, 1, 2, 3}));
  // tags reversed (4..1 left to right): the first contact visited is now (1,2) at the right
  for (int k = 0; k < 4; k++) p.tag[k] = 4 - k;
  r = stamp(p, sp);
  EXPECT_EQ(by_tag(p, r), (std::vector<int>{-1, 1, 1, 2, 3}));
  EXPECT_EQ(r.clump, (std::vector<int>{3, 2, 1, 1}));
}

TEST(ClumpStamp, OverlapSelectsDisksTouchingTheStamp)
{
  // the row of 4 touching disks (radius 1, centres x = 0, 2, 4, 6, tags 1..4): a stamp of
  // radius 2.5 at the first contact point (x = 1) overlaps disk 3 (centre 3 away, < 2.5 + 1)
  // but does not hold its centre, so select overlap gives {1,2,3},{4} where centre gives
  // {1,2},{3},{4}; a stamp of radius 0.5 holds no centre at all but overlaps both disks of
  // each contact
  Packing p = row4();
  StampParams sp;
  sp.radius = 2.5;
  sp.target = 1.0;
  sp.overlap = true;
  sp.order = StampParams::TAG;
  StampResult r = stamp(p, sp);
  EXPECT_EQ(by_tag(p, r), (std::vector<int>{-1, 1, 1, 1, 2}));
  sp.overlap = false;
  EXPECT_EQ(by_tag(p, stamp(p, sp)), (std::vector<int>{-1, 1, 1, 2, 3}));
  sp.radius = 0.5;
  sp.overlap = true;
  r = stamp(p, sp);
  EXPECT_EQ(by_tag(p, r), (std::vector<int>{-1, 1, 1, 2, 3}));
  EXPECT_TRUE(r.reached);
  sp.overlap = false;
  r = stamp(p, sp);
  EXPECT_EQ(r.nclumps, 0);
  EXPECT_FALSE(r.reached);
  // the rim of disk 3 lies 2 from the first contact point: just out of reach, then in it
  sp.overlap = true;
  sp.radius = 1.999;
  EXPECT_EQ(by_tag(p, stamp(p, sp)), (std::vector<int>{-1, 1, 1, 2, 3}));
  sp.radius = 2.001;
  EXPECT_EQ(by_tag(p, stamp(p, sp)), (std::vector<int>{-1, 1, 1, 1, 2}));
}

TEST(ClumpStamp, RandomOrderIsASeededPermutation)
{
  const Packing p = hex(12, 10, 1.0);
  auto c = find_contacts(p.n(), p.x.data(), p.y.data(), p.r.data(), p.tag.data(), 1e-9, Box2D());
  const auto a = random_order(c, p.tag.data(), 5);
  ASSERT_EQ(a.size(), c.size());
  // a permutation of the same tag pairs
  auto key = [&](const ClumpContact &e) {
    return std::make_pair(std::min(p.tag[e.i], p.tag[e.j]), std::max(p.tag[e.i], p.tag[e.j]));
  };
  std::set<std::pair<int64_t, int64_t>> sc, sa;
  for (const auto &e : c) sc.insert(key(e));
  for (const auto &e : a) sa.insert(key(e));
  EXPECT_EQ(sc, sa);
  EXPECT_EQ(sa.size(), a.size());
  // not the tag order, and not spatially grouped: the first 20 visits touch 20 different
  // lower tags (the tag order has at most 7 in a row of three contacts each)
  std::set<int64_t> first;
  for (int k = 0; k < 20; k++) first.insert(key(a[k]).first);
  EXPECT_GE(first.size(), 15u);
  // independent of the input order and of which end of a pair comes first
  auto cs = c;
  std::mt19937 g(1);
  std::shuffle(cs.begin(), cs.end(), g);
  for (auto &e : cs) std::swap(e.i, e.j);
  const auto b = random_order(cs, p.tag.data(), 5);
  for (size_t k = 0; k < a.size(); k++) EXPECT_EQ(key(a[k]), key(b[k]));
  // another seed, another order
  const auto d = random_order(c, p.tag.data(), 6);
  int same = 0;
  for (size_t k = 0; k < a.size(); k++) same += key(a[k]) == key(d[k]);
  EXPECT_LT(same, (int) a.size() / 10);
}

TEST(ClumpStamp, RandomOrderMakesMoreGrainsThanTagOrder)
{
  // stamps a little larger than a disk (the sulfaset-clumped proportions, R 0.31 mm against
  // stamps of 0.37 + 0.2 U mm): visited by tag, each disk's later contacts find at most one
  // free disk, so most clumps hold one disk; a random order leaves grains of two and more
  const Packing p = hex(30, 30, 1.0);
  StampParams sp;
  sp.radius = 1.2;
  sp.sd = 0.65;
  sp.seed = 3;
  sp.order = StampParams::TAG;
  const StampResult t = stamp(p, sp);
  sp.order = StampParams::RANDOM;
  const StampResult r = stamp(p, sp);
  const ClumpStats st = clump_stats(p.n(), p.r.data(), t.clump, t.nclumps);
  const ClumpStats sr = clump_stats(p.n(), p.r.data(), r.clump, r.nclumps);
  EXPECT_TRUE(t.reached);
  EXPECT_TRUE(r.reached);
  EXPECT_GT(sr.share, st.share + 0.15) << st.share << " " << sr.share;
  EXPECT_GT(sr.grain_diameter, 0.0);
}

TEST(ClumpStamp, RetakeMovesDisksToTheNewClump)
{
  // the row of 4 (centres 0, 2, 4, 6), stamps of 1.2 in tag order: (1,2) takes {1,2};
  // with retake (2,3) takes 2 and 3 (2 leaves the first clump), (3,4) takes 3 and 4
  Packing p = row4();
  StampParams sp;
  sp.radius = 1.2;
  sp.target = 1.0;
  sp.order = StampParams::TAG;
  sp.retake = true;
  const StampResult r = stamp(p, sp);
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.nclumps, 3);
  EXPECT_EQ(r.nclumped, 4);
  EXPECT_EQ(r.retaken, 2);
  EXPECT_EQ(by_tag(p, r), (std::vector<int>{-1, 1, 2, 3, 3}));
  // a clump emptied by retakes disappears and the ids stay contiguous
  Packing q = row4();
  sp.radius = 3.5;    // (1,2) at x = 1 takes 1, 2, 3; (2,3) at x = 3 takes all four
  sp.target = 1.0;
  const StampResult w = stamp(q, sp);
  EXPECT_EQ(by_tag(q, w), (std::vector<int>{-1, 1, 1, 1, 1}));
  EXPECT_EQ(w.nclumps, 1);
}

TEST(ClumpStamp, MaxMembersTakesTheNearest)
{
  // a stamp of radius 10 at the first contact (x = 1) reaches all four disks (distances 1,
  // 1, 3, 5): at most 3 members take the three nearest, the fourth gets the next stamp
  Packing p = row4();
  StampParams sp;
  sp.radius = 10.0;
  sp.target = 1.0;
  sp.order = StampParams::TAG;
  sp.max_members = 3;
  const StampResult r = stamp(p, sp);
  EXPECT_EQ(by_tag(p, r), (std::vector<int>{-1, 1, 1, 1, 2}));
  // on a lattice, no clump exceeds the cap
  const Packing h = hex(20, 20, 1.0);
  sp.radius = 3.0;
  sp.sd = 1.0;
  sp.order = StampParams::RANDOM;
  for (int cap : {1, 2, 4}) {
    sp.max_members = cap;
    const StampResult s = stamp(h, sp);
    const ClumpStats st = clump_stats(h.n(), h.r.data(), s.clump, s.nclumps);
    EXPECT_EQ(st.max_members, cap);
    EXPECT_TRUE(s.reached);
  }
}

TEST(ClumpStats, ShareHistogramAndDiameters)
{
  // 6 disks: clump 1 = {0, 1} (R 1, 1), clump 2 = {2} (R 2), clump 3 = {3, 4, 5} (R 1, 2, 2)
  const std::vector<double> r = {1, 1, 2, 1, 2, 2};
  const std::vector<int> c = {1, 1, 2, 3, 3, 3};
  const ClumpStats st = clump_stats(6, r.data(), c, 3);
  EXPECT_EQ(st.ngrains, 2);
  EXPECT_EQ(st.in_grains, 5);
  EXPECT_DOUBLE_EQ(st.share, 5.0 / 6.0);
  EXPECT_EQ(st.histogram, (std::vector<int>{0, 1, 1, 1}));
  EXPECT_DOUBLE_EQ(st.grain_diameter, 0.5 * (2 * std::sqrt(2.0) + 2 * 3.0));
  EXPECT_DOUBLE_EQ(st.clump_diameter, (2 * std::sqrt(2.0) + 4.0 + 6.0) / 3.0);
  // free disks (0) count in the denominator only
  const std::vector<int> f = {1, 1, 0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(clump_stats(6, r.data(), f, 1).share, 2.0 / 6.0);
}

TEST(ClumpStamp, EachDiskInAtMostOneClumpAndIdsContiguous)
{
  const Packing p = hex(20, 16, 1.0);
  StampParams sp;
  sp.radius = 2.0;
  sp.sd = 2.0;
  sp.seed = 11;
  const StampResult r = stamp(p, sp);
  // clump vector has one entry per disk, so "at most one" is by construction: check ids
  std::vector<int> size(r.nclumps + 1, 0);
  for (int c : r.clump) {
    ASSERT_GE(c, 0);
    ASSERT_LE(c, r.nclumps);
    size[c]++;
  }
  int clumped = 0;
  for (int c = 1; c <= r.nclumps; c++) {
    EXPECT_GT(size[c], 0) << "clump " << c << " is empty";
    clumped += size[c];
  }
  EXPECT_EQ(clumped, r.nclumped);
  // members of one clump all lie within the largest stamp radius of one point: diameter
  for (int c = 1; c <= r.nclumps; c++) {
    for (int a = 0; a < p.n(); a++)
      for (int b = a + 1; b < p.n(); b++)
        if (r.clump[a] == c && r.clump[b] == c)
          EXPECT_LE(std::hypot(p.x[a] - p.x[b], p.y[a] - p.y[b]), 2 * (sp.radius + sp.sd));
  }
}

TEST(ClumpStamp, TargetFractionHonoured)
{
  const Packing p = hex(20, 20, 1.0);
  for (double target : {0.5, 0.9, 0.99, 1.0}) {
    StampParams sp;
    sp.radius = 1.0;
    sp.sd = 2.0;
    sp.seed = 5;
    sp.target = target;
    const StampResult r = stamp(p, sp);
    EXPECT_TRUE(r.reached) << target;
    EXPECT_GE(r.fraction(p.n()), target);
    // it stops as soon as the target is met: without the last clump it was below
    std::vector<int> last;
    for (int k = 0; k < p.n(); k++)
      if (r.clump[k] == r.nclumps) last.push_back(k);
    EXPECT_LT(double(r.nclumped - (int) last.size()) / p.n(), target) << target;
  }
  // target 0: nothing to do
  StampParams sp0;
  sp0.radius = 1.0;
  sp0.target = 0.0;
  EXPECT_EQ(stamp(p, sp0).nclumps, 0);
}

TEST(ClumpStamp, RepeatedPassesAndUnreachableTarget)
{
  // radius just below the centre distance from contact points (1.0) with a spread: the
  // first pass leaves disks out, later passes (new draws) catch them
  const Packing p = hex(10, 10, 1.0);
  StampParams sp;
  sp.radius = 0.9;
  sp.sd = 0.2;
  sp.seed = 2;
  sp.target = 1.0;
  const StampResult r = stamp(p, sp);
  EXPECT_TRUE(r.reached);
  EXPECT_GT(r.passes, 1);
  EXPECT_EQ(r.nclumped, p.n());
  // stamps too small to reach any centre: stops after one fruitless pass
  sp.radius = 0.5;
  sp.sd = 0.1;
  const StampResult z = stamp(p, sp);
  EXPECT_FALSE(z.reached);
  EXPECT_EQ(z.nclumps, 0);
  EXPECT_EQ(z.passes, 1);
  // isolated disks (no contacts) stay free, the rest is clumped, target unreachable
  Packing q = p;
  q.x.push_back(100.0);
  q.y.push_back(100.0);
  q.r.push_back(1.0);
  q.tag.push_back(q.n() + 1);
  sp.radius = 1.5;
  sp.sd = 0.0;
  const StampResult w = stamp(q, sp);
  EXPECT_FALSE(w.reached);
  EXPECT_EQ(w.clump.back(), 0);
  EXPECT_EQ(w.nclumped, p.n());
}

TEST(ClumpStamp, StampRadiusDistribution)
{
  StampParams sp;
  sp.radius = 2.0;
  sp.sd = 3.0;
  sp.seed = 9;
  double lo = 1e9, hi = -1e9, s = 0;
  const int n = 20000;
  for (int k = 1; k <= n; k++) {
    const double r = stamp_radius(sp, k, k + 7, 0);
    EXPECT_EQ(r, stamp_radius(sp, k + 7, k, 0));    // symmetric in the tags
    lo = std::min(lo, r);
    hi = std::max(hi, r);
    s += r;
  }
  EXPECT_GE(lo, 2.0);
  EXPECT_LT(hi, 5.0);
  EXPECT_NEAR(s / n, 3.5, 0.03);
  EXPECT_NE(stamp_radius(sp, 1, 2, 0), stamp_radius(sp, 1, 2, 1));
}

TEST(ClumpStamp, GridMatchesBruteForce)
{
  // the binned range query finds exactly what a brute-force scan finds, periodic or not
  const Packing p = cloud(400, 10.0, 0.1, 0.3, 4);
  for (int per = 0; per < 2; per++) {
    Box2D box;
    if (per) {
      box.px = box.py = true;
      box.lx = box.ly = 10.0;
    }
    DiskGrid grid(p.n(), p.x.data(), p.y.data(), 0.7, box);
    std::mt19937_64 g(1);
    std::uniform_real_distribution<double> u(-1.0, 11.0), ur(0.05, 4.0);
    for (int q = 0; q < 200; q++) {
      const double cx = u(g), cy = u(g), rr = ur(g);
      std::set<int> a, b;
      grid.for_each_within(cx, cy, rr, [&](int k) {
        EXPECT_TRUE(a.insert(k).second);
      });
      for (int k = 0; k < p.n(); k++) {
        double dx = p.x[k] - cx, dy = p.y[k] - cy;
        box.min_image(dx, dy);
        if (dx * dx + dy * dy <= rr * rr) b.insert(k);
      }
      EXPECT_EQ(a, b);
    }
  }
}
