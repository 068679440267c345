// A bond law bound to a body: the internal forces and the point observables of one law,
// behind a small virtual interface so that integrators stay independent of the law. The
// virtual call happens once per step; the per-bond work is the inlined template loop.
#pragma once

#include <iosfwd>
#include <memory>
#include <vector>

#include "core/body.hpp"
#include "solvers/bond_stiffness.hpp"
#include "solvers/fields.hpp"
#include "solvers/law_paths.hpp"
#include "solvers/observables.hpp"

namespace pdp {

class ForceModel {
 public:
  virtual ~ForceModel() = default;
  // Internal force density into f.fx/f.fy; returns directed bonds broken by this call.
  virtual std::int64_t compute(Fields& f) = 0;
  // The same forces with the bond history and breakage of the last compute() frozen (the
  // quasi-static solver's trial state); returns the bonds that compute() would break here.
  virtual std::int64_t trial(Fields& f) = 0;
  // The tangent at f.ux/uy, history and breakage frozen as in trial(), bond by bond into k
  // (solvers/bond_stiffness.hpp: its J v is stiffness_product).
  virtual void tangent(const Fields& f, BondStiffness& k) const = 0;
  virtual PointObservables observe(const Fields& f, bool damage, bool bond_damage,
                                   bool energy) const = 0;
  // Per-bond history for checkpoints (raw bytes; empty for laws without history).
  // Which path each chunk of the force loop takes at f's displacements (solvers/law_paths.hpp).
  virtual LawPaths law_paths(const Fields& f) const = 0;
  virtual void write_history(std::ostream& out) const = 0;
  virtual void read_history(std::istream& in) = 0;
};

// Builds the force model of the case's material (throws CaseError for invalid parameters),
// its force sweep in `precision` (solver.precision, docs/precision.md).
std::unique_ptr<ForceModel> make_force_model(const MaterialSpec& material, Body& body,
                                             Precision precision = Precision::Fp64);

}  // namespace pdp
