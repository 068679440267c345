#pragma once

#include <vector>

#include "core/body.hpp"

namespace pdp {

// Per-point correction factors of the energy method (docs/model.md §5, Madenci & Oterkus 2014).
struct SurfaceFactors {
  std::vector<double> gx, gy;  // per cell; 1 for absent cells
};

// PD strain energy density of every point under the uniform strain u = (eps x, 0) (axis 0)
// or u = (0, eps y) (axis 1), with the bond coefficients as they are now (J/m^3).
std::vector<double> uniaxial_pd_energy(const Body& body, int axis, double eps);

// g = W_classical / W_PD at every point, W_classical = E eps^2 / (2 (1 - nu^2)).
SurfaceFactors surface_factors(const Body& body, double E, double nu);

// Multiplies each bond coefficient by [(nx/Gx)^2 + (ny/Gy)^2]^(-1/2), G the pair mean.
void apply_surface_correction(Body& body, const SurfaceFactors& g);

}  // namespace pdp
