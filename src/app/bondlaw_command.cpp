// `pdpipe bondlaw`: the case's bond law as a table, to check against the paper's Fig. 3, or its
// fracture energy (docs/fracture-energy.md), or the beta_t that gives a wanted one.
#include <fmt/format.h>

#include <iostream>

#include "app/commands.hpp"
#include "core/errors.hpp"
#include "io/case_toml.hpp"
#include "materials/bondlaw_table.hpp"
#include "materials/fracture_energy.hpp"

namespace pdp::app {

int bondlaw_command(const BondlawArgs& args) {
  const Case kase = load_case(args.case_file);
  try {
    const double h = kase.specimen.thickness, delta = kase.horizon();
    // One `key = value` line each, so scripts can read them.
    if (args.fracture_energy) {
      std::cout << fmt::format(
          "G_F = {:.10g} J/m^2\nW_f_over_c = {:.10g}\nhorizon = {:.10g} m\n"
          "thickness = {:.10g} m\n",
          fracture_energy(kase.material, h, delta), fracture_work_over_c(kase.material), delta, h);
      return 0;
    }
    if (args.target_gf) {
      std::cout << fmt::format("beta_t = {:.10g}\nG_F = {:.10g} J/m^2\n",
                               beta_t_for_fracture_energy(kase.material, h, delta, *args.target_gf),
                               *args.target_gf);
      return 0;
    }
    const auto range = default_bondlaw_range(kase.material);
    write_bondlaw_csv(std::cout, kase.material, args.from.value_or(range.first),
                      args.to.value_or(range.second), args.n);
  } catch (const CaseError& e) {
    throw case_file_error(kase, e);
  }
  return 0;
}

}  // namespace pdp::app
