#include "solvers/bond_stiffness.hpp"

namespace pdp {

void stiffness_product(const Body& body, const BondStiffness& k, const std::vector<double>& vx,
                       const std::vector<double>& vy, std::vector<double>& jx,
                       std::vector<double>& jy) {
  const std::int64_t n = body.n();
  const double* vxp = vx.data();
  const double* vyp = vy.data();
  const BondStiffness::Value* kxx = k.xx.data();
  const BondStiffness::Value* kxy = k.xy.data();
  const BondStiffness::Value* kyy = k.yy.data();
  if (body.is_mesh()) {
    const CsrBonds& s = *body.csr;
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      double ax = 0, ay = 0;
      for (std::int64_t b = s.offsets[i]; b < s.offsets[i + 1]; ++b) {
        const std::int64_t j = s.j[b];
        const double dx = vxp[j] - vxp[i], dy = vyp[j] - vyp[i];
        ax += kxx[b] * dx + kxy[b] * dy;
        ay += kxy[b] * dx + kyy[b] * dy;
      }
      jx[i] = ax;
      jy[i] = ay;
    }
    return;
  }
  const Lattice& L = body.lattice;
  const int K = body.stencil.size();
  double* ax = jx.data();
  double* ay = jy.data();
#pragma omp parallel for schedule(static)
  for (int r = L.pad; r < L.ny - L.pad; ++r) {
    const std::int64_t row0 = std::int64_t(r) * L.nx;
    const std::int64_t begin = row0 + L.pad, end = row0 + L.nx - L.pad;
    for (std::int64_t i = begin; i < end; ++i) ax[i] = ay[i] = 0.0;
    for (int e = 0; e < K; ++e) {
      const std::ptrdiff_t off = body.offset[e];
      const std::int64_t at = BondStiffness::grid_at(body, r, e) - row0;
      const BondStiffness::Value* a = kxx + at;
      const BondStiffness::Value* b = kxy + at;
      const BondStiffness::Value* c = kyy + at;
#pragma omp simd
      for (std::int64_t i = begin; i < end; ++i) {
        const double dx = vxp[i + off] - vxp[i], dy = vyp[i + off] - vyp[i];
        ax[i] += a[i] * dx + b[i] * dy;
        ay[i] += b[i] * dx + c[i] * dy;
      }
    }
  }
}

}  // namespace pdp
