// Time integrators, independent of the bond law: they see forces only through ForceModel.
#pragma once

#include <iosfwd>
#include <vector>

#include "core/body.hpp"
#include "solvers/force_model.hpp"
#include "solvers/loads/load.hpp"

namespace pdp {

struct IterationStats {
  std::int64_t broken = 0;  // directed bonds broken in this call
  double damping = 0;       // ADR c^n (0 for explicit)
  double residual = 0;      // ADR |F_free| / |F_loaded| (0 for explicit)
  double force_s = 0;       // wall time in the force loop
};

// Velocity Verlet / central difference (Eqs. 34-35), rho a = f + b.
class ExplicitIntegrator {
 public:
  ExplicitIntegrator(const Body& body, const Load& load, double density, double dt);
  // Largest stable step for bond-based PD (Silling & Askari 2005):
  // dt < sqrt(2 rho / sum_j (c / |xi_j|) V_j beta_ij), minimised over the points.
  static double stable_dt(const Body& body, double density);
  // Forces at the initial state, before the first step.
  void start(Fields& f, ForceModel& forces);
  // Advances by dt; `apply_load` imposes the load at the new time.
  template <class ApplyLoad>
  IterationStats step(Fields& f, ForceModel& forces, ApplyLoad&& apply_load);

  double dt() const { return dt_; }

 private:
  void half_kick(Fields& f) const;
  void drift(Fields& f) const;
  IterationStats evaluate(Fields& f, ForceModel& forces) const;
  const Body& body_;
  const Load& load_;
  double inv_rho_, dt_;
};

// Adaptive dynamic relaxation (Eqs. 29-33, Kilic & Madenci 2010), docs/model.md §6.2. The state
// (velocity, previous force, damping) carries over across load increments.
class AdrIntegrator {
 public:
  AdrIntegrator(const Body& body, const Load& load, double dt);
  // Fictitious density, the same for every point: lambda = 0.25 dt^2 (pi delta^2 h) c/dx * 5.
  static double fictitious_density(const Body& body, double dt);
  IterationStats iterate(Fields& f, ForceModel& forces);

  void write(std::ostream& out) const;
  void read(std::istream& in);

 private:
  const Body& body_;
  const Load& load_;
  double dt_, lambda_;
  std::vector<double> fpx_, fpy_;  // F^(n-1), free degrees of freedom only
  double damping_ = 0;
  bool first_ = true;
};

template <class ApplyLoad>
IterationStats ExplicitIntegrator::step(Fields& f, ForceModel& forces, ApplyLoad&& apply_load) {
  half_kick(f);
  drift(f);
  apply_load(f);
  IterationStats st = evaluate(f, forces);
  half_kick(f);
  return st;
}

}  // namespace pdp
