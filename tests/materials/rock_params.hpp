// Material parameter sets shared by the rock-law tests.
#pragma once

#include <ostream>
#include <string>

#include "core/case.hpp"

namespace pdp::test {

struct RockParams {
  std::string name;
  double E, ft, fc, gamma_t, beta_t, gamma_c, beta_c;

  MaterialSpec spec() const {
    MaterialSpec m;
    m.model = MaterialModel::Rock;
    m.E = E;
    m.ft = ft;
    m.fc = fc;
    m.gamma_t = gamma_t;
    m.beta_t = beta_t;
    m.gamma_c = gamma_c;
    m.beta_c = beta_c;
    return m;
  }
  friend std::ostream& operator<<(std::ostream& os, const RockParams& p) { return os << p.name; }
};

// Paper 4.1 and 4.3, and an asymmetric set whose two signs differ in every shape factor.
inline const RockParams kPaper41{"paper41", 13.94e9, 10e6, 117.4e6, 0.8, 7.0, 0.8, 7.0};
inline const RockParams kPaper43{"paper43", 26.7e9, 12e6, 190.8e6, 0.8, 10.0, 0.8, 10.0};
inline const RockParams kAsymmetric{"asymmetric", 30e9, 5e6, 80e6, 0.6, 4.0, 0.9, 12.0};

}  // namespace pdp::test
