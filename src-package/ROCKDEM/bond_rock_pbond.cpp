/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: 2D parallel bond.

   Potyondy, D.O. and Cundall, P.A. (2004), A bonded-particle model for rock,
   Int. J. Rock Mech. Min. Sci. 41, 1329-1364 (PFC2D 3.x parallel bond).
   The law itself is in physics/pbond.h; this file loops over bonds, keeps per-bond
   history in FixBondHistory, breaks bonds and hands crack records to fix rock/crack.
------------------------------------------------------------------------- */

#include "bond_rock_pbond.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_bond_history.h"
#include "fix_rock_crack.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include "physics/dynamics.h"
#include "physics/interaction.h"
#include "physics/random.h"
#include "rock_args.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using ROCKDEM::Failure;

static constexpr char HISTORY_ID[] = "ROCK_PBOND_HISTORY";
static constexpr uint64_t STREAM_SIGMA = 1, STREAM_TAU = 2;

/* ---------------------------------------------------------------------- */

BondRockPBond::BondRockPBond(LAMMPS *_lmp) :
    Bond(_lmp), seed(1), checked_clumps(0), fix_history(nullptr), fix_crack(nullptr),
    id_dummy(nullptr), single_step(-1), single_nbond(-1), rmax_seen(0.0)
{
  writedata = 1;
  partial_flag = 0;
  // placeholder so the history fix keeps its place in the fix list (replaced in init_style)
  id_dummy = utils::strdup(fmt::format("ROCK_PBOND_DUMMY_{}", instance_total));
  modify->add_fix(fmt::format("{} all DUMMY", id_dummy));
}

/* ---------------------------------------------------------------------- */

BondRockPBond::~BondRockPBond()
{
  if (modify->nfix) {
    if (id_dummy) modify->delete_fix(id_dummy);
    if (fix_history) modify->delete_fix(HISTORY_ID);
  }
  delete[] id_dummy;
  if (allocated) memory->destroy(setflag);
}

/* ---------------------------------------------------------------------- */

void BondRockPBond::allocate()
{
  allocated = 1;
  const int n = atom->nbondtypes;
  memory->create(setflag, n + 1, "bond:setflag");
  for (int i = 1; i <= n; i++) setflag[i] = 0;
  params.assign(n + 1, TypeParams());
}

/* ----------------------------------------------------------------------
   bond_style rock/pbond [seed S]
------------------------------------------------------------------------- */

void BondRockPBond::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "seed") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "bond_style rock/pbond seed", error);
      seed = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (seed <= 0)
        error->all(FLERR, "Bond style rock/pbond: seed must be a positive integer, got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "Bond style rock/pbond: unknown keyword '{}' (valid: seed)", arg[iarg]);
    }
  }
}

/* ----------------------------------------------------------------------
   bond_coeff N Ec kn/ks lambda sigma_mean sigma_sd tau_mean tau_sd
              [phi deg] [beta b] [thickness t] [correlated yes/no]
------------------------------------------------------------------------- */

void BondRockPBond::coeff(int narg, char **arg)
{
  if (narg < 8)
    error->all(FLERR,
               "Bond style rock/pbond: bond_coeff needs 8 or more arguments (type Ec kn/ks lambda "
               "sigma_mean sigma_sd tau_mean tau_sd [keywords]), got {}",
               narg);
  if (!allocated) allocate();

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);

  TypeParams p;
  auto num = [&](int k) {
    return ROCKDEM_LMP::numeric(FLERR, arg[k], lmp, "Bond style rock/pbond");
  };
  p.law.emod = num(1);
  p.law.kratio = num(2);
  p.law.lambda = num(3);
  p.sig_mean = num(4);
  p.sig_sd = num(5);
  p.tau_mean = num(6);
  p.tau_sd = num(7);
  double phi = 0.0;

  int iarg = 8;
  while (iarg < narg) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, fmt::format("bond_coeff rock/pbond {}", arg[iarg]), error);
    if (strcmp(arg[iarg], "phi") == 0) {
      phi = num(iarg + 1);
      if (phi < 0.0 || phi >= 90.0)
        error->all(FLERR, "Bond style rock/pbond: phi must be in [0, 90) degrees, got {}", phi);
    } else if (strcmp(arg[iarg], "beta") == 0) {
      p.law.beta = num(iarg + 1);
      if (p.law.beta < 0.0 || p.law.beta > 1.0)
        error->all(FLERR, "Bond style rock/pbond: beta must be in [0, 1], got {}", p.law.beta);
    } else if (strcmp(arg[iarg], "thickness") == 0) {
      p.law.thick = num(iarg + 1);
      if (p.law.thick <= 0.0)
        error->all(FLERR, "Bond style rock/pbond: thickness must be > 0, got {}", p.law.thick);
    } else if (strcmp(arg[iarg], "correlated") == 0) {
      p.correlated = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    } else {
      error->all(FLERR,
                 "Bond style rock/pbond: unknown bond_coeff keyword '{}' (valid: phi, beta, "
                 "thickness, correlated)",
                 arg[iarg]);
    }
    iarg += 2;
  }
  p.law.tanphi = std::tan(phi * M_PI / 180.0);

  if (p.law.emod <= 0.0)
    error->all(FLERR, "Bond style rock/pbond: Ec (argument 2) must be > 0, got {}", p.law.emod);
  if (p.law.kratio <= 0.0)
    error->all(FLERR, "Bond style rock/pbond: kn/ks (argument 3) must be > 0, got {}",
               p.law.kratio);
  if (p.law.lambda <= 0.0)
    error->all(FLERR, "Bond style rock/pbond: lambda (argument 4) must be > 0, got {}",
               p.law.lambda);
  if (p.sig_mean <= 0.0)
    error->all(FLERR, "Bond style rock/pbond: sigma_mean (argument 5) must be > 0, got {}",
               p.sig_mean);
  if (p.sig_sd < 0.0)
    error->all(FLERR, "Bond style rock/pbond: sigma_sd (argument 6) must be >= 0, got {}",
               p.sig_sd);
  if (p.tau_mean <= 0.0)
    error->all(FLERR, "Bond style rock/pbond: tau_mean (argument 7) must be > 0, got {}",
               p.tau_mean);
  if (p.tau_sd < 0.0)
    error->all(FLERR, "Bond style rock/pbond: tau_sd (argument 8) must be >= 0, got {}",
               p.tau_sd);

  for (int i = ilo; i <= ihi; i++) {
    params[i] = p;
    setflag[i] = 1;
  }
}

/* ---------------------------------------------------------------------- */

void BondRockPBond::init_style()
{
  if (domain->dimension != 2)
    error->all(FLERR, "Bond style rock/pbond requires a 2d simulation (dimension 2)");
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "Bond style rock/pbond requires atom attributes radius, omega and torque "
               "(atom_style hybrid sphere bond, or bpm/sphere)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR,
               "Bond style rock/pbond requires ghost atoms to store velocity (comm_modify vel yes)");
  for (int i = 1; i <= atom->nbondtypes; i++)
    if (!setflag[i])
      error->all(FLERR,
                 "Bond style rock/pbond: bond type {} has no coefficients (bond_style hybrid is "
                 "not supported)",
                 i);
  if (force->angle || force->dihedral || force->improper)
    error->all(FLERR, "Bond style rock/pbond cannot break bonds with angles, dihedrals or impropers");
  if (atom->molecular == Atom::TEMPLATE)
    error->all(FLERR, "Bond style rock/pbond cannot be used with a molecule template atom style");

  if (!fix_history) {
    fix_history = dynamic_cast<FixBondHistory *>(modify->replace_fix(
        id_dummy, fmt::format("{} all ROCK_BOND_HISTORY 1 {}", HISTORY_ID, (int) NHISTORY), 1));
    delete[] id_dummy;
    id_dummy = nullptr;
  }
  fix_history->setflag = setflag;

  auto cracks = modify->get_fix_by_style("^rock/crack$");
  fix_crack = cracks.empty() ? nullptr : dynamic_cast<FixRockCrack *>(cracks.front());
  checked_clumps = 0;
}

/* ----------------------------------------------------------------------
   strengths of a new bond from (seed, tags): identical on every rank layout
------------------------------------------------------------------------- */

void BondRockPBond::draw_strengths(int type, tagint t1, tagint t2, double *h) const
{
  const TypeParams &p = params[type];
  double z;
  h[H_SIGC] = ROCKDEM::positive_normal(p.sig_mean, p.sig_sd, seed, t1, t2, STREAM_SIGMA, &z);
  if (p.correlated)
    h[H_TAUC] = h[H_SIGC] * p.tau_mean / p.sig_mean;
  else
    h[H_TAUC] = ROCKDEM::positive_normal(p.tau_mean, p.tau_sd, seed, t1, t2, STREAM_TAU);
}

/* ---------------------------------------------------------------------- */

void BondRockPBond::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (!fix_history->stored_flag) fix_history->stored_flag = true;
  if (update->setupflag && !checked_clumps) check_clump_bonds();

  // increments only on real steps: setup forces come from the stored state, so a run,
  // a second run and a restarted run all continue exactly
  const bool increment = !update->setupflag;
  const double dt = update->dt;

  double **x = atom->x;
  double **v = atom->v;
  double **omega = atom->omega;
  double **f = atom->f;
  double **torque = atom->torque;
  const double *radius = atom->radius;
  const tagint *tag = atom->tag;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  double **bondstore = fix_history->bondstore;

  for (int n = 0; n < nbondlist; n++) {
    const int type = bondlist[n][2];
    if (type <= 0) continue;
    int i = bondlist[n][0], j = bondlist[n][1];
    // order by tag so two ranks computing one cross-boundary bond do identical arithmetic
    if (tag[j] < tag[i]) std::swap(i, j);

    const TypeParams &tp = params[type];
    double *h = bondstore[n];

    const double dx = x[j][0] - x[i][0];
    const double dy = x[j][1] - x[i][1];
    const double r = sqrt(dx * dx + dy * dy);
    if (r > rmax_seen) rmax_seen = r;

    if (h[H_SIGC] == 0.0) {    // new bond: zero force at its current length
      h[H_D0] = r;
      h[H_FS] = h[H_M] = 0.0;
      draw_strengths(type, tag[i], tag[j], h);
    }

    const double ri = radius[i], rj = radius[j];
    const ROCKDEM::PBondGeom g = ROCKDEM::pbond_geometry(tp.law, ri, rj);
    const ROCKDEM::DiskPair p = ROCKDEM::bond_geometry(dx, dy, r, ri, rj);
    const double nx = p.nx, ny = p.ny, tx = p.tx, ty = p.ty, ai = p.ai, aj = p.aj;

    ROCKDEM::PBondState s{h[H_D0], h[H_FS], h[H_M]};
    if (increment) {
      const double vt =
          ROCKDEM::shear_velocity(p, v[i][0], v[i][1], omega[i][2], v[j][0], v[j][1], omega[j][2]);
      ROCKDEM::pbond_increment(s, g, vt * dt, (omega[j][2] - omega[i][2]) * dt);
      h[H_FS] = s.fs;
      h[H_M] = s.m;
    }
    const double fn = ROCKDEM::pbond_normal_force(g, s.d0, r);

    const Failure mode = ROCKDEM::pbond_failure(g, tp.law, h[H_SIGC], h[H_TAUC], fn, s.fs, s.m);
    if (mode != Failure::none) {
      // with newton_bond off both owners break it; the owner of the lower tag records it
      if (fix_crack && (newton_bond || i < nlocal)) {
        double rec[FixRockCrack::NCOL];
        rec[FixRockCrack::STEP] = update->ntimestep;
        rec[FixRockCrack::TIME] = update->atime + (update->ntimestep - update->atimestep) * dt;
        rec[FixRockCrack::MODE] = static_cast<int>(mode);
        rec[FixRockCrack::ID1] = tag[i];
        rec[FixRockCrack::ID2] = tag[j];
        double xc[3] = {x[i][0] + ai * nx, x[i][1] + ai * ny, x[i][2]};
        domain->remap(xc);
        rec[FixRockCrack::X] = xc[0];
        rec[FixRockCrack::Y] = xc[1];
        rec[FixRockCrack::ANGLE] = ROCKDEM::crack_angle_deg(nx, ny);
        rec[FixRockCrack::SIZE] = 2.0 * g.rbar;
        rec[FixRockCrack::FN] = fn;
        rec[FixRockCrack::FS] = s.fs;
        rec[FixRockCrack::MOMENT] = s.m;
        fix_crack->add(rec);
        fix_crack->add_energy(ROCKDEM::pbond_energy(g, fn, s.fs, s.m));
      }
      bondlist[n][2] = 0;
      remove_bond(i, j);
      continue;
    }

    // force on j: -Fn n + Fs t; torques about each centre from the shear force at the
    // contact point plus the bond moment
    const double fjx = -fn * nx + s.fs * tx;
    const double fjy = -fn * ny + s.fs * ty;
    if (newton_bond || i < nlocal) {
      f[i][0] -= fjx;
      f[i][1] -= fjy;
      torque[i][2] += -ai * s.fs - s.m;
    }
    if (newton_bond || j < nlocal) {
      f[j][0] += fjx;
      f[j][1] += fjy;
      torque[j][2] += -aj * s.fs + s.m;
    }

    if (evflag) {
      const double ebond = eflag ? ROCKDEM::pbond_energy(g, fn, s.fs, s.m) : 0.0;
      ev_tally_xyz(i, j, nlocal, newton_bond, ebond, -fjx, -fjy, 0.0, -dx, -dy, 0.0);
    }
  }
}

/* ---------------------------------------------------------------------- */

int BondRockPBond::find_slot(int i, tagint partner) const
{
  for (int m = 0; m < atom->num_bond[i]; m++)
    if (atom->bond_atom[i][m] == partner && atom->bond_type[i][m] > 0) return m;
  return -1;
}

/* ----------------------------------------------------------------------
   take a broken bond out of the owned atoms' bond arrays and history for good
------------------------------------------------------------------------- */

void BondRockPBond::remove_bond(int i, int j)
{
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  for (int k = 0; k < 2; k++) {
    const int a = k ? j : i, b = k ? i : j;
    if (a >= nlocal) continue;
    const int m = find_slot(a, tag[b]);
    if (m < 0) continue;
    const int last = atom->num_bond[a] - 1;
    atom->bond_type[a][m] = atom->bond_type[a][last];
    atom->bond_atom[a][m] = atom->bond_atom[a][last];
    fix_history->shift_history(a, m, last);
    fix_history->delete_history(a, last);
    atom->num_bond[a]--;
  }
}

/* ----------------------------------------------------------------------
   run-time checks: special weights, and a rigid clump never carries a bond inside it
------------------------------------------------------------------------- */

void BondRockPBond::check_clump_bonds()
{
  checked_clumps = 1;
  // checked at run setup, not in init_style: create_bonds inits with 1-2 weights of 0
  if (force->special_lj[1] != 1.0 || force->special_lj[2] != 1.0 || force->special_lj[3] != 1.0 ||
      force->special_coul[1] != 1.0 || force->special_coul[2] != 1.0 ||
      force->special_coul[3] != 1.0)
    error->all(FLERR,
               "Bond style rock/pbond requires special_bonds lj/coul 1 1 1: the contact acts "
               "between bonded disks too (doc/physics.md section 2)");
  bool rigid = false;
  for (const auto &ifix : modify->get_fix_list())
    if (ifix->rigid_flag) rigid = true;
  if (!rigid || !atom->molecule_flag) return;

  const tagint *mol = atom->molecule;
  int **bondlist = neighbor->bondlist;
  bigint nbad = 0, all = 0;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    if (bondlist[n][2] <= 0) continue;
    const int i = bondlist[n][0], j = bondlist[n][1];
    if (mol[i] > 0 && mol[i] == mol[j]) nbad++;
  }
  MPI_Allreduce(&nbad, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all > 0)
    error->all(FLERR,
               "Bond style rock/pbond: {} bond(s) join two disks of one rigid clump (same molecule "
               "ID under a rigid fix); delete them, e.g. with delete_bonds ... multi remove after "
               "neigh_modify exclude molecule/intra",
               all);
}

/* ----------------------------------------------------------------------
   longest current bond, for the ghost cutoff check in Comm (which multiplies by 1.5)
------------------------------------------------------------------------- */

double BondRockPBond::equilibrium_distance(int /*type*/)
{
  // the longest bond seen by compute() (box units); before the first compute, and only in
  // an orthogonal box (Comm may call this while x holds lamda coordinates), from positions
  double rmax = rmax_seen, all = 0.0;
  if (rmax == 0.0 && !domain->triclinic) {
    double **x = atom->x;
    for (int i = 0; i < atom->nlocal; i++)
      for (int m = 0; m < atom->num_bond[i]; m++) {
        if (atom->bond_type[i][m] <= 0) continue;
        const int j = atom->map(atom->bond_atom[i][m]);
        if (j < 0) continue;
        double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = 0.0;
        domain->minimum_image(dx, dy, dz);
        rmax = std::max(rmax, sqrt(dx * dx + dy * dy));
      }
  }
  if (rmax == 0.0)
    for (int i = 0; i < atom->nlocal; i++) rmax = std::max(rmax, 2.0 * atom->radius[i]);
  MPI_Allreduce(&rmax, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  // Comm compares 1.5 x this + skin with the neighbor cutoff; leave room for round-off so a
  // just-touching specimen (bond length = diameter) does not warn
  return all / 1.5 * (1.0 - 1e-10);
}

/* ---------------------------------------------------------------------- */

void BondRockPBond::add_stiffness(double **k)
{
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  for_each_bond(
      [&](int i, int j, const double *, const ROCKDEM::PBondGeom &g, const ROCKDEM::DiskPair &p) {
        const double kn = g.kn * g.area, ks = g.ks * g.area, kbend = g.kn * g.inertia;
        if (newton_bond || i < nlocal)
          ROCKDEM::add_interaction_stiffness(k[i], kn, ks, p.nx, p.ny, p.ai, kbend);
        if (newton_bond || j < nlocal)
          ROCKDEM::add_interaction_stiffness(k[j], kn, ks, -p.nx, -p.ny, p.aj, kbend);
      });
}

/* ----------------------------------------------------------------------
   forces of the current state from the stored history (no increment), as compute() applied
------------------------------------------------------------------------- */

void BondRockPBond::visit_forces(RockForceVisitor &vis)
{
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  for_each_bond(
      [&](int i, int j, const double *h, const ROCKDEM::PBondGeom &g, const ROCKDEM::DiskPair &p) {
        const double fn = ROCKDEM::pbond_normal_force(g, h[H_D0], p.r);
        const double fjx = -fn * p.nx + h[H_FS] * p.tx, fjy = -fn * p.ny + h[H_FS] * p.ty;
        const double cx = p.cx(x[i][0]), cy = p.cy(x[i][1]);
        if (newton_bond || i < nlocal)
          vis.interaction(RockInteraction::BOND, i, j, -fjx, -fjy, -h[H_M], cx, cy);
        if (newton_bond || j < nlocal)
          vis.interaction(RockInteraction::BOND, j, i, fjx, fjy, h[H_M], cx, cy);
      });
}

/* ----------------------------------------------------------------------
   each intact bond with its history once, i the lower tag: f(i, j, history, law, geometry)
------------------------------------------------------------------------- */

template <class F> void BondRockPBond::for_each_bond(F &&f)
{
  if (!fix_history || !fix_history->bondstore) return;
  double **x = atom->x;
  const double *radius = atom->radius;
  const tagint *tag = atom->tag;
  int **bondlist = neighbor->bondlist;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    const int type = bondlist[n][2];
    if (type <= 0) continue;
    int i = bondlist[n][0], j = bondlist[n][1];
    if (tag[j] < tag[i]) std::swap(i, j);
    const double *h = fix_history->bondstore[n];
    if (h[H_SIGC] == 0.0) continue;    // not computed yet: no state
    const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1];
    const double r = sqrt(dx * dx + dy * dy);
    if (r <= 0.0) continue;
    const ROCKDEM::PBondGeom g = ROCKDEM::pbond_geometry(params[type].law, radius[i], radius[j]);
    f(i, j, h, g, ROCKDEM::bond_geometry(dx, dy, r, radius[i], radius[j]));
  }
}

/* ---------------------------------------------------------------------- */

void *BondRockPBond::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, RockInteractions::EXTRACT) == 0) return interactions_handle();
  return nullptr;
}

/* ---------------------------------------------------------------------- */

void BondRockPBond::write_restart(FILE *fp)
{
  fwrite(&seed, sizeof(int), 1, fp);
  for (int i = 1; i <= atom->nbondtypes; i++) fwrite(&params[i], sizeof(TypeParams), 1, fp);
}

/* ---------------------------------------------------------------------- */

void BondRockPBond::read_restart(FILE *fp)
{
  allocate();
  if (comm->me == 0) {
    utils::sfread(FLERR, &seed, sizeof(int), 1, fp, nullptr, error);
    for (int i = 1; i <= atom->nbondtypes; i++)
      utils::sfread(FLERR, &params[i], sizeof(TypeParams), 1, fp, nullptr, error);
  }
  MPI_Bcast(&seed, 1, MPI_INT, 0, world);
  MPI_Bcast(&params[1], atom->nbondtypes * sizeof(TypeParams), MPI_CHAR, 0, world);
  for (int i = 1; i <= atom->nbondtypes; i++) setflag[i] = 1;
}

/* ---------------------------------------------------------------------- */

void BondRockPBond::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++) {
    const TypeParams &p = params[i];
    fprintf(fp, "%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g phi %.17g beta %.17g thickness %.17g correlated %s\n",
            i, p.law.emod, p.law.kratio, p.law.lambda, p.sig_mean, p.sig_sd, p.tau_mean,
            p.tau_sd, std::atan(p.law.tanphi) * 180.0 / M_PI, p.law.beta, p.law.thick,
            p.correlated ? "yes" : "no");
  }
}

/* ----------------------------------------------------------------------
   energy and normal force of one bond from the live per-bond state (bondstore), found
   through an atom -> bond-list index rebuilt once per step when a compute asks
------------------------------------------------------------------------- */

double BondRockPBond::single(int type, double rsq, int i, int j, double &fforce)
{
  fforce = 0.0;
  if (type <= 0 || !fix_history || !fix_history->bondstore) return 0.0;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const int nall = atom->nlocal + atom->nghost;
  if (single_step != update->ntimestep || single_nbond != nbondlist ||
      (int) single_first.size() != nall + 1) {
    single_step = update->ntimestep;
    single_nbond = nbondlist;
    single_first.assign(nall + 1, 0);
    for (int n = 0; n < nbondlist; n++) {
      single_first[bondlist[n][0] + 1]++;
      single_first[bondlist[n][1] + 1]++;
    }
    for (int a = 0; a < nall; a++) single_first[a + 1] += single_first[a];
    single_index.assign(2 * nbondlist, 0);
    std::vector<int> fill(single_first.begin(), single_first.end() - 1);
    for (int n = 0; n < nbondlist; n++) {
      single_index[fill[bondlist[n][0]]++] = n;
      single_index[fill[bondlist[n][1]]++] = n;
    }
  }
  for (int k = single_first[i]; k < single_first[i + 1]; k++) {
    const int n = single_index[k];
    const int other = bondlist[n][0] == i ? bondlist[n][1] : bondlist[n][0];
    if (atom->tag[other] != atom->tag[j] || bondlist[n][2] <= 0) continue;
    const double *h = fix_history->bondstore[n];
    if (h[H_SIGC] == 0.0) return 0.0;
    const ROCKDEM::PBondGeom g =
        ROCKDEM::pbond_geometry(params[type].law, atom->radius[i], atom->radius[j]);
    const double r = sqrt(rsq);
    const double fn = ROCKDEM::pbond_normal_force(g, h[H_D0], r);
    fforce = -fn / r;
    return ROCKDEM::pbond_energy(g, fn, h[H_FS], h[H_M]);
  }
  return 0.0;
}

/* ---------------------------------------------------------------------- */

double BondRockPBond::memory_usage()
{
  return (double) params.size() * sizeof(TypeParams);
}
