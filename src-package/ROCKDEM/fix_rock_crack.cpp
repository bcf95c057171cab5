/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: crack log of parallel-bond failures.
   Each failure is recorded once, on one rank, by bond rock/pbond; records are gathered to
   rank 0 and written sorted by (step, id1, id2), so the file is the same for any rank count.
   With `local N` the records of the last N steps are also a local array (the way BPM's fix
   store/local hands broken bonds to dump local), so OVITO and lammps.formats read the cracks
   from a dump local file.
------------------------------------------------------------------------- */

#include "fix_rock_crack.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <numeric>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixRockCrack::FixRockCrack(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), fp(nullptr), filename(nullptr), append(0), flush_every(100),
    local_every(0), nlocal_max(0), vector_step(-1)
{
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;
  nevery = 100;
  for (int k = 0; k < 3; k++) counts[k] = pending_local[k] = 0;
  released_local = 0.0;

  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "file") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rock/crack file", error);
      delete[] filename;
      filename = utils::strdup(arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "every") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rock/crack every", error);
      flush_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (flush_every <= 0)
        error->all(FLERR, "Fix rock/crack every: the interval must be a positive integer, got {}",
                   flush_every);
      iarg += 2;
    } else if (strcmp(arg[iarg], "local") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rock/crack local", error);
      local_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (local_every <= 0)
        error->all(FLERR,
                   "Fix rock/crack local: the interval must be a positive integer (the steps "
                   "between dump local outputs), got {}",
                   local_every);
      iarg += 2;
    } else if (strcmp(arg[iarg], "append") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix rock/crack append", error);
      append = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else {
      error->all(FLERR, "Fix rock/crack: unknown keyword '{}' (valid: file, every, append, local)",
                 arg[iarg]);
    }
  }
  // end_of_step runs on the multiples of nevery: both intervals are multiples of it
  nevery = local_every ? std::gcd(flush_every, local_every) : flush_every;
  if (local_every) {
    local_flag = 1;
    size_local_cols = NCOL;
    size_local_rows = 0;
    local_freq = local_every;
    array_local = nullptr;
  }

  if (filename && comm->me == 0) {
    fp = fopen(filename, append ? "a" : "w");
    if (!fp)
      error->one(FLERR, "Fix rock/crack: cannot open crack file {}: {}", filename,
                 utils::getsyserror());
    if (!append)
      fprintf(fp,
              "# ROCKDEM crack log: one row per broken parallel bond\n"
              "# mode: 1 = tension, 2 = shear; angle in degrees [0,180) ccw from +x;"
              " size = 2 Rbar; forces and moment at failure (Fn tension positive)\n"
              "# step time mode id1 id2 x y angle size fn fs moment\n");
    // on disk now: a kill before the first crack must not leave an empty log
    fflush(fp);
  }
}

/* ---------------------------------------------------------------------- */

FixRockCrack::~FixRockCrack()
{
  if (fp) fclose(fp);
  delete[] filename;
  memory->destroy(array_local);
}

/* ---------------------------------------------------------------------- */

int FixRockCrack::setmask()
{
  return END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixRockCrack::init()
{
  if (modify->get_fix_by_style("^rock/crack$").size() > 1)
    error->all(FLERR, "Fix rock/crack: only one instance is allowed");
  // the cracks are the bonds bond_style rock/pbond breaks: without it the log stays empty
  if (!force->bond_match("rock/pbond"))
    error->all(FLERR,
               "Fix rock/crack records the bonds that bond_style rock/pbond breaks, and "
               "there is no rock/pbond bond style (bond style: {})",
               force->bond_style ? force->bond_style : "none");
  if (atom->nbonds == 0 && comm->me == 0)
    error->warning(FLERR, "Fix rock/crack: there are no bonds: no crack can form in this run");
}

/* ---------------------------------------------------------------------- */

void FixRockCrack::setup(int)
{
  flush();
}

/* ---------------------------------------------------------------------- */

void FixRockCrack::end_of_step()
{
  const bigint step = update->ntimestep;
  // flush on the interval and at the end of the run (write_restart flushes by itself)
  if ((step % flush_every == 0) || step == update->laststep) flush();
  if (local_every && step % local_every == 0) publish_local();
}

/* ----------------------------------------------------------------------
   the local array for dump local: this rank's records of the last local interval
------------------------------------------------------------------------- */

void FixRockCrack::publish_local()
{
  const int n = static_cast<int>(local_pending.size() / NCOL);
  if (n > nlocal_max) {
    nlocal_max = n;
    memory->destroy(array_local);
    memory->create(array_local, nlocal_max, NCOL, "rock/crack:array_local");
  }
  for (int r = 0; r < n; r++)
    for (int c = 0; c < NCOL; c++) array_local[r][c] = local_pending[r * NCOL + c];
  size_local_rows = n;
  local_pending.clear();
}

/* ---------------------------------------------------------------------- */

void FixRockCrack::post_run()
{
  flush();
}

/* ---------------------------------------------------------------------- */

void FixRockCrack::add(const double *record)
{
  pending.insert(pending.end(), record, record + NCOL);
  if (local_every) local_pending.insert(local_pending.end(), record, record + NCOL);
  pending_local[0]++;
  pending_local[static_cast<int>(record[MODE])]++;
}

/* ----------------------------------------------------------------------
   reduce counts; gather pending records to rank 0 and write them sorted
------------------------------------------------------------------------- */

void FixRockCrack::flush()
{
  bigint sum[3];
  MPI_Allreduce(pending_local, sum, 3, MPI_LMP_BIGINT, MPI_SUM, world);
  for (int k = 0; k < 3; k++) {
    counts[k] += sum[k];
    pending_local[k] = 0;
  }
  vector_step = -1;
  if (sum[0] == 0) {
    pending.clear();
    return;
  }

  int nme = pending.size();
  std::vector<int> nall(comm->nprocs), displs(comm->nprocs);
  MPI_Gather(&nme, 1, MPI_INT, nall.data(), 1, MPI_INT, 0, world);
  std::vector<double> all;
  if (comm->me == 0) {
    int total = 0;
    for (int p = 0; p < comm->nprocs; p++) {
      displs[p] = total;
      total += nall[p];
    }
    all.resize(total);
  }
  MPI_Gatherv(pending.data(), nme, MPI_DOUBLE, all.data(), nall.data(), displs.data(), MPI_DOUBLE,
              0, world);
  pending.clear();

  if (comm->me == 0 && fp) {
    const int nrec = all.size() / NCOL;
    std::vector<int> order(nrec);
    for (int r = 0; r < nrec; r++) order[r] = r;
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      const double *ra = &all[a * NCOL], *rb = &all[b * NCOL];
      if (ra[STEP] != rb[STEP]) return ra[STEP] < rb[STEP];
      if (ra[ID1] != rb[ID1]) return ra[ID1] < rb[ID1];
      return ra[ID2] < rb[ID2];
    });
    for (int r : order) {
      const double *c = &all[r * NCOL];
      fprintf(fp, "%.0f %.10g %d %.0f %.0f %.10g %.10g %.6g %.10g %.10g %.10g %.10g\n", c[STEP],
              c[TIME], static_cast<int>(c[MODE]), c[ID1], c[ID2], c[X], c[Y], c[ANGLE], c[SIZE],
              c[FN], c[FS], c[MOMENT]);
    }
    fflush(fp);
  }
}

/* ----------------------------------------------------------------------
   crack counts: 1 = total, 2 = tension, 3 = shear; 4 = strain energy released by the
   failed bonds (usable every step)
------------------------------------------------------------------------- */

double FixRockCrack::compute_vector(int n)
{
  if (vector_step != update->ntimestep) {
    bigint sum[3];
    MPI_Allreduce(pending_local, sum, 3, MPI_LMP_BIGINT, MPI_SUM, world);
    for (int k = 0; k < 3; k++) vector_cache[k] = static_cast<double>(counts[k] + sum[k]);
    MPI_Allreduce(&released_local, &vector_cache[3], 1, MPI_DOUBLE, MPI_SUM, world);
    vector_step = update->ntimestep;
  }
  return vector_cache[n];
}

/* ---------------------------------------------------------------------- */

void FixRockCrack::write_restart(FILE *fpr)
{
  flush();    // called on every rank: the counts saved are exact at any step
  double released = 0.0;
  MPI_Allreduce(&released_local, &released, 1, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me != 0) return;
  // -1 marks this layout; older restarts hold the three counts only
  double list[5] = {-1.0, (double) counts[0], (double) counts[1], (double) counts[2], released};
  int size = 5 * sizeof(double);
  fwrite(&size, sizeof(int), 1, fpr);
  fwrite(list, sizeof(double), 5, fpr);
}

/* ---------------------------------------------------------------------- */

void FixRockCrack::restart(char *buf)
{
  auto list = (double *) buf;
  const int off = list[0] < 0.0 ? 1 : 0;
  for (int k = 0; k < 3; k++) counts[k] = static_cast<bigint>(list[k + off]);
  // the released energy restarts on rank 0 only, so the sum over ranks is the total
  released_local = (off && comm->me == 0) ? list[4] : 0.0;
}

/* ---------------------------------------------------------------------- */

double FixRockCrack::memory_usage()
{
  return (double) (pending.capacity() + local_pending.capacity() + nlocal_max * NCOL) *
      sizeof(double);
}
