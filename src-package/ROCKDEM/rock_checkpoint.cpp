/* ----------------------------------------------------------------------
   ROCKDEM package for LAMMPS: rock/checkpoint command.

   rock/checkpoint save BASE [var ...] [redefinable var ...] [match var ...]
                                          write BASE-<step>.restart, then BASE.vars (the restart's
                                          name, the step and the listed variables as index
                                          variables, those after redefinable as equal-style
                                          ones (if equal-style) or strings, which a deck can
                                          define again; the match variables as comments),
                                          then delete the previous checkpoint; a match entry
                                          PREFIX* matches every variable named PREFIX...
   rock/checkpoint load BASE              define the variables of BASE.vars (deleting any of the
                                          same name first)
   rock/checkpoint check BASE             error unless each match variable of BASE.vars has the
                                          same value now (a resume must be the same command)
   rock/checkpoint clear BASE             delete BASE.vars and every BASE-<step>.restart[.rigid]
   rock/checkpoint truncate FILE ...      keep the "#" lines and the rows whose first column
                                          (a step) is <= the current step
   rock/checkpoint truncate/setup FILE .. the same for rows < the current step (fix print files:
                                          the resumed run's setup writes that row again)
   rock/checkpoint truncate/dump FILE ... keep the text-dump frames of steps < the current step
   rock/checkpoint truncate/local FILE .. the same for steps <= the current step (dump local of
                                          fix rock/crack: the frame at the checkpoint holds the
                                          cracks before it, which a resume does not record again)

   A kill at any moment leaves either the previous or the new checkpoint complete: BASE.vars
   is written under a temporary name and renamed (atomic on POSIX) only after the restart is
   closed, and the old restart is removed only after that. On resume the deck includes
   BASE.vars, reads the restart it names and truncates its outputs to the checkpoint step, so
   records written after the checkpoint by the killed run are dropped, not appended twice.
------------------------------------------------------------------------- */

#include "rock_checkpoint.h"

#include "comm.h"
#include "domain.h"
#include "error.h"
#include "input.h"
#include "platform.h"
#include "update.h"
#include "variable.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <vector>

using namespace LAMMPS_NS;

namespace {
// value of "variable NAME index VALUE" in a vars file, empty if absent
std::string read_var(const std::string &file, const std::string &name)
{
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string w1, w2, w3, w4;
    if ((ls >> w1 >> w2 >> w3 >> w4) && w1 == "variable" && w2 == name && w3 == "index") return w4;
  }
  return "";
}

bool first_step(const std::string &line, long long &step)
{
  const char *s = line.c_str();
  char *end = nullptr;
  step = std::strtoll(s, &end, 10);
  return end != s && (*end == '\0' || *end == ' ' || *end == '\t' || *end == '\r');
}
}    // namespace

void RockCheckpoint::command(int narg, char **arg)
{
  if (narg < 2)
    utils::missing_cmd_args(FLERR, "rock/checkpoint (save|clear BASE, truncate[/dump] FILE ...)",
                            error);
  const std::string action = arg[0];
  if (action == "save") {
    save(arg[1], narg - 2, arg + 2);
  } else if (action == "load") {
    if (narg != 2) error->all(FLERR, "rock/checkpoint load: expected one BASE, got {}", narg - 1);
    load(arg[1]);
  } else if (action == "check") {
    if (narg != 2) error->all(FLERR, "rock/checkpoint check: expected one BASE, got {}", narg - 1);
    check(arg[1]);
  } else if (action == "clear") {
    if (narg != 2) error->all(FLERR, "rock/checkpoint clear: expected one BASE, got {}", narg - 1);
    clear(arg[1]);
  } else if (action == "truncate" || action == "truncate/setup" || action == "truncate/dump" ||
             action == "truncate/local") {
    const int mode = action == "truncate" ? KEEP_NOW
        : action == "truncate/setup"      ? BEFORE
        : action == "truncate/dump"       ? DUMP
                                          : DUMP_KEEP_NOW;
    for (int i = 1; i < narg; i++) truncate(arg[i], mode);
  } else {
    error->all(FLERR,
               "rock/checkpoint: unknown action '{}' (valid: save, load, check, "
               "clear, truncate, truncate/setup, truncate/dump, truncate/local)",
               action);
  }
}

/* ---------------------------------------------------------------------- */

void RockCheckpoint::save(const std::string &base, int nvar, char **vars)
{
  // deck variables first: an error here must not leave a half-made checkpoint
  std::string body;
  bool match = false, redefinable = false;
  // a match entry PREFIX* stands for every variable whose name begins with PREFIX (a parameter
  // set's p_ values: one added to a set is matched without a change to the decks)
  std::vector<std::string> names;
  for (int k = 0; k < nvar; k++) {
    const std::string w = vars[k];
    if (w == "match") match = true;
    if (!match || w.size() < 2 || w.back() != '*') {
      names.push_back(w);
      continue;
    }
    const std::string prefix = w.substr(0, w.size() - 1);
    std::vector<std::string> found;
    for (int iv = 0; iv < input->variable->nvar; iv++)
      if (strncmp(input->variable->names[iv], prefix.c_str(), prefix.size()) == 0)
        found.emplace_back(input->variable->names[iv]);
    std::sort(found.begin(), found.end());
    body += fmt::format("# match-prefix {}\n", prefix);
    names.insert(names.end(), found.begin(), found.end());
  }
  match = false;
  for (const auto &wname : names) {
    const char *name = wname.c_str();
    if (wname == "match") {
      match = true;
      continue;
    }
    if (wname == "redefinable" && !match) {
      redefinable = true;
      continue;
    }
    const int iv = input->variable->find(name);
    if (iv < 0) error->all(FLERR, "rock/checkpoint save: variable {} does not exist", name);
    std::string value;
    // redefinable: a deck may define the variable again after a load (index variables cannot
    // be), and an equal-style one reads as without the checkpoint (LAMMPS gives ${name} and
    // v_name in a formula 15 digits; an index variable would give all 17)
    const char *style = "index";
    if (redefinable) style = input->variable->equalstyle(iv) ? "equal" : "string";
    // match values compare as strings (check uses the same retrieve)
    if (!match && input->variable->equalstyle(iv)) {
      value = fmt::format("{:.17g}", input->variable->compute_equal(iv));
    } else {
      const char *s = input->variable->retrieve(name);
      if (!s) error->all(FLERR, "rock/checkpoint save: variable {} has no value", name);
      value = s;
    }
    if (value.empty() || value.find_first_of(" \t\n\"'") != std::string::npos)
      error->all(FLERR, "rock/checkpoint save: the value of variable {} ('{}') must be one word",
                 name, value);
    if (match)
      body += fmt::format("# match {} {}\n", name, value);
    else
      body += fmt::format("variable {} {} {}\n", name, style, value);
  }

  const bigint step = update->ntimestep;
  const std::string varsfile = base + ".vars";
  const std::string restart = fmt::format("{}-{}.restart", base, step);
  const std::string previous = comm->me == 0 ? read_var(varsfile, "ckpt_restart") : "";

  input->one("write_restart " + restart);
  // read_restart takes the shrink-wrap margin (SMALL x box length) from the box it reads; a
  // run that goes on from here takes it the same way, so that both wrap the box alike
  domain->set_initial_box(0);

  if (comm->me == 0) {
    const std::string tmp = varsfile + ".tmp";
    FILE *fp = fopen(tmp.c_str(), "w");
    if (!fp)
      error->one(FLERR, "rock/checkpoint save: cannot open {}: {}", tmp, utils::getsyserror());
    // the rank grid too: a run that goes on keeps the grid it started with, and read_restart
    // would choose one from the box it reads (a Brazilian disk cut from a tall specimen is
    // square): the resume sets it with processors ${ckpt_procs}
    fmt::print(fp,
               "# ROCKDEM checkpoint at step {}\nvariable ckpt_step index {}\n"
               "variable ckpt_restart index {}\nvariable ckpt_procs string \"{} {} {}\"\n{}",
               step, step, restart, comm->procgrid[0], comm->procgrid[1], comm->procgrid[2], body);
    if (fclose(fp) != 0 || std::rename(tmp.c_str(), varsfile.c_str()) != 0)
      error->one(FLERR, "rock/checkpoint save: cannot write {}: {}", varsfile,
                 utils::getsyserror());
    if (!previous.empty() && previous != restart) {
      std::remove(previous.c_str());
      std::remove((previous + ".rigid").c_str());
    }
    utils::logmesg(lmp, "rock/checkpoint: step {} saved in {} ({})\n", step, varsfile, restart);
  }
}

/* ---------------------------------------------------------------------- */

void RockCheckpoint::load(const std::string &base)
{
  const std::string varsfile = base + ".vars";
  std::string text;
  if (comm->me == 0) {
    std::ifstream in(varsfile);
    if (in) text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  int n = text.size();
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  if (n == 0) error->all(FLERR, "rock/checkpoint load: cannot read {}", varsfile);
  text.resize(n);
  MPI_Bcast(&text[0], n, MPI_CHAR, 0, world);
  std::istringstream is(text);
  std::string line;
  while (std::getline(is, line)) {
    std::istringstream ls(line);
    std::string w1, name, w3;
    if (!(ls >> w1 >> name >> w3) || w1 != "variable" ||
        (w3 != "index" && w3 != "equal" && w3 != "string"))
      continue;
    // index variables cannot be redefined: a deck that resumes in the same process (or
    // redefines one of them before) gets the checkpoint's value
    if (input->variable->find(name.c_str()) >= 0) input->one("variable " + name + " delete");
    input->one(line);
  }
}

/* ---------------------------------------------------------------------- */

void RockCheckpoint::check(const std::string &base)
{
  const std::string varsfile = base + ".vars";
  std::string msg;
  if (comm->me == 0) {
    std::ifstream in(varsfile);
    if (!in) msg = fmt::format("cannot read {}", varsfile);
    std::string line;
    std::vector<std::string> prefixes;
    std::set<std::string> saved;
    while (msg.empty() && std::getline(in, line)) {
      std::istringstream ls(line);
      std::string w1, w2, name, value;
      if (!(ls >> w1 >> w2 >> name)) continue;
      // the rank grid: a resume runs on as many ranks (the deck gives the grid to processors)
      if (w1 == "variable" && w2 == "ckpt_procs") {
        long long p[3] = {0, 0, 0};
        std::string rest = line.substr(line.find('"') + 1);
        if (sscanf(rest.c_str(), "%lld %lld %lld", &p[0], &p[1], &p[2]) == 3 &&
            p[0] * p[1] * p[2] != comm->nprocs)
          msg = fmt::format("{} was saved on {} ranks (grid {} {} {}), this run has {}: a "
                            "resume must run on {} ranks (or remove {})",
                            varsfile, p[0] * p[1] * p[2], p[0], p[1], p[2], comm->nprocs,
                            p[0] * p[1] * p[2], varsfile);
        continue;
      }
      if (w1 == "#" && w2 == "match-prefix") {
        prefixes.push_back(name);
        continue;
      }
      if (!(ls >> value) || w1 != "#" || w2 != "match") continue;
      saved.insert(name);
      const char *now = input->variable->retrieve(name.c_str());
      if (!now)
        msg = fmt::format("{} was saved with {} = {}, which is not defined now", varsfile, name,
                          value);
      else if (value != now)
        msg = fmt::format("{} was saved with {} = {}, this run has {} = {}: a resume must be "
                          "the same command (or remove {})",
                          varsfile, name, value, name, now, varsfile);
    }
    // a value of the set defined now that the checkpoint did not have (e.g. -var p_new 1)
    for (const auto &prefix : prefixes)
      for (int iv = 0; msg.empty() && iv < input->variable->nvar; iv++) {
        const char *name = input->variable->names[iv];
        if (strncmp(name, prefix.c_str(), prefix.size()) == 0 && !saved.count(name))
          msg = fmt::format("{} was saved without {}, this run has {} = {}: a resume must be the "
                            "same command (or remove {})",
                            varsfile, name, name, input->variable->retrieve(name), varsfile);
      }
  }
  int n = msg.size();
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  if (n) {
    msg.resize(n);
    MPI_Bcast(&msg[0], n, MPI_CHAR, 0, world);
    error->all(FLERR, "rock/checkpoint check: {}", msg);
  }
}

/* ---------------------------------------------------------------------- */

void RockCheckpoint::clear(const std::string &base)
{
  if (comm->me != 0) return;
  const std::string varsfile = base + ".vars";
  std::remove(varsfile.c_str());
  std::remove((varsfile + ".tmp").c_str());
  // every BASE-<step>.restart[.rigid]: also one a kill left between the rename of the vars
  // file and the removal of the previous restart
  const std::string dir = platform::path_dirname(base);
  const std::string stem = platform::path_basename(base) + "-";
  for (const auto &name : platform::list_directory(dir)) {
    if (name.compare(0, stem.size(), stem) != 0) continue;
    std::string rest = name.substr(stem.size());
    const size_t digits = rest.find_first_not_of("0123456789");
    if (digits == 0 || digits == std::string::npos) continue;
    rest = rest.substr(digits);
    if (rest == ".restart" || rest == ".restart.rigid")
      std::remove(platform::path_join(dir, name).c_str());
  }
}

/* ----------------------------------------------------------------------
   rows (or dump frames) written after the current step are dropped. A crack log keeps the
   records of the current step itself (written before the checkpoint); a fix print file and a
   dump drop the current step too, as the resumed run's setup writes it again.
------------------------------------------------------------------------- */

void RockCheckpoint::truncate(const std::string &file, int mode)
{
  if (comm->me != 0) return;
  std::ifstream in(file);
  if (!in) {
    utils::logmesg(lmp, "rock/checkpoint truncate: {} does not exist (nothing to truncate)\n",
                   file);
    return;
  }
  const long long now = update->ntimestep;
  std::vector<std::string> keep;
  std::string line;
  long long dropped = 0;
  const bool dump = mode == DUMP || mode == DUMP_KEEP_NOW;
  if (!dump) {
    // comment lines after the first row (e.g. the title fix print writes on a resume) are kept
    // only where a kept row follows them: those of the killed run go with its rows
    const long long last = mode == KEEP_NOW ? now : now - 1;
    std::vector<std::string> pending_comments;
    bool header = true;
    while (std::getline(in, line)) {
      long long s;
      if (line.empty() || line[0] == '#') {
        if (header)
          keep.push_back(line);
        else
          pending_comments.push_back(line);
      } else if (first_step(line, s) && s <= last) {
        header = false;
        keep.insert(keep.end(), pending_comments.begin(), pending_comments.end());
        pending_comments.clear();
        keep.push_back(line);
      } else {
        header = false;
        pending_comments.clear();
        dropped++;
      }
    }
  } else {
    std::vector<std::string> frame;
    bool drop = false;
    auto close_frame = [&]() {
      if (!drop)
        keep.insert(keep.end(), frame.begin(), frame.end());
      else if (!frame.empty())
        dropped++;
      frame.clear();
    };
    bool want_step = false;
    while (std::getline(in, line)) {
      if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
        close_frame();
        want_step = true;
      } else if (want_step) {
        long long s;
        if (!first_step(line, s))
          error->one(FLERR,
                     "rock/checkpoint truncate/dump: {} is not a text dump (bad step "
                     "line '{}')",
                     file, line);
        drop = mode == DUMP ? s >= now : s > now;
        want_step = false;
      }
      frame.push_back(line);
    }
    close_frame();
  }
  in.close();

  const std::string tmp = file + ".tmp";
  FILE *fp = fopen(tmp.c_str(), "w");
  if (!fp)
    error->one(FLERR, "rock/checkpoint truncate: cannot open {}: {}", tmp, utils::getsyserror());
  for (const auto &l : keep) fmt::print(fp, "{}\n", l);
  if (fclose(fp) != 0 || std::rename(tmp.c_str(), file.c_str()) != 0)
    error->one(FLERR, "rock/checkpoint truncate: cannot write {}: {}", file, utils::getsyserror());
  utils::logmesg(lmp, "rock/checkpoint truncate: {}: {} {} after step {} dropped\n", file, dropped,
                 dump ? "frames" : "rows", now);
}
