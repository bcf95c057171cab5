/* -*- c++ -*- ----------------------------------------------------------
   ROCKDEM package for LAMMPS: the one interface through which a style that applies
   interaction forces (pair rock/contact, bond rock/pbond, fix rock/wall) reports them.

   Its readers, compute rock/circle (forces at contact points) and fix rock/timestep
   (stiffnesses), find the styles through LAMMPS's extract() mechanism under the name
   RockInteractions::EXTRACT, so no style needs another's class. They ask only on the steps
   an output or a check needs it, so the force loops carry no extra work.
------------------------------------------------------------------------- */

#ifndef LMP_ROCK_INTERACTIONS_H
#define LMP_ROCK_INTERACTIONS_H

#include <vector>

namespace LAMMPS_NS {

class LAMMPS;

enum class RockInteraction { CONTACT, BOND, WALL };

class RockForceVisitor {
 public:
  virtual ~RockForceVisitor() = default;
  // force (fx, fy) and moment mz acting on atom i from partner j (an atom index, or -1 for a
  // wall), applied at the point (cx, cy). Reported with the rule forces are applied by: i may
  // be a ghost atom when newton is on, so a reader accumulates per atom (owned + ghost) and
  // reverse-communicates.
  virtual void interaction(RockInteraction kind, int i, int j, double fx, double fy, double mz,
                           double cx, double cy) = 0;
};

class RockInteractions {
 protected:
  ~RockInteractions() = default;    // never deleted through this interface (LAMMPS owns styles)
  // what a style's extract(EXTRACT, dim) returns
  void *interactions_handle() { return static_cast<void *>(this); }

 public:
  static constexpr const char *EXTRACT = "rock/interactions";
  // report the current force of each interaction on each atom it acts on (owned atoms, and
  // ghosts only with newton on), at the contact point, as RockForceVisitor::interaction says
  virtual void visit_forces(RockForceVisitor &v) = 0;
  // add each interaction's critical-step stiffness sums (ROCKDEM::StiffnessSum layout) to its
  // atoms, owned and ghost, by the same rule
  virtual void add_stiffness(double **k) = 0;
};

// the styles of the current run that report interactions, in a fixed order: the pair style,
// the bond style, then the fixes in the order they were defined
struct RockInteractionSources {
  RockInteractions *contacts = nullptr;
  RockInteractions *bonds = nullptr;
  std::vector<RockInteractions *> fixes;
  bool empty() const { return !contacts && !bonds && fixes.empty(); }
  template <class F> void each(F &&f) const
  {
    if (contacts) f(*contacts);
    if (bonds) f(*bonds);
    for (auto *s : fixes) f(*s);
  }
};
RockInteractionSources find_rock_interactions(LAMMPS *lmp);

}    // namespace LAMMPS_NS

#endif
