#include "solvers/newton_krylov.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <istream>
#include <ostream>
#include <stdexcept>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "core/comm.hpp"
#include "solvers/residual.hpp"

namespace pdp {

namespace {
constexpr double kShortBond = 1.5;  // bonds up to this many dx form the preconditioner
// GMRES iterations per Newton step (no restart). Where bonds cross their history's kink in
// numbers a more exact solve buys no more decrease of |R| (300 did no better than 60 on the
// coarse §4.1 specimen); 30 took 4,387 passes to its limit point against 60's 7,920.
constexpr int kKrylovMax = 30;
constexpr int kBacktracks = 8;      // halvings of the line search
constexpr double kArmijo = 1e-4;    // sufficient decrease of |R|
constexpr double kShift = 1e-8;     // of the mean diagonal: rigid motions stay solvable
constexpr std::int64_t kMeshBlock = 4096;
}  // namespace

// The factor P A P^T = L D L^T is computed in double (a near-rigid mode has a pivot of
// kShift, below float's resolution) and then kept in float for the solves, which only
// precondition and dominate a Newton step's time (serial, bound by the factor's memory
// stream): L unit lower triangular in compressed columns, D inverted.
struct NewtonKrylov::Factor {
  std::vector<int> perm, col, row;  // P as y[perm[d]] = b[d]; L's column starts, row indices
  std::vector<float> value, inv_diag;
  std::vector<float> work;

  void set(const Eigen::SparseMatrix<double>& P) {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt(
        P);
    const auto& L = ldlt.matrixL().nestedExpression();  // strictly lower, the unit diagonal implied
    const int m = int(P.rows());
    const auto& D = ldlt.vectorD();
    perm.assign(ldlt.permutationP().indices().data(), ldlt.permutationP().indices().data() + m);
    col.assign(L.outerIndexPtr(), L.outerIndexPtr() + m + 1);
    row.assign(L.innerIndexPtr(), L.innerIndexPtr() + col[m]);
    value.resize(std::size_t(col[m]));
    for (int q = 0; q < col[m]; ++q) value[q] = float(L.valuePtr()[q]);
    inv_diag.resize(std::size_t(m));
    for (int d = 0; d < m; ++d) inv_diag[d] = float(1.0 / D[d]);
    work.resize(std::size_t(m));
  }
  // z = A^-1 r (P^T L^-T D^-1 L^-1 P).
  void solve(const std::vector<double>& r, std::vector<double>& z) {
    const int m = int(perm.size());
    float* y = work.data();
    for (int d = 0; d < m; ++d) y[perm[d]] = float(r[d]);
    for (int j = 0; j < m; ++j) {  // L y' = y, by columns
      const float yj = y[j];
      for (int q = col[j]; q < col[j + 1]; ++q) y[row[q]] -= value[q] * yj;
    }
    for (int j = 0; j < m; ++j) y[j] *= inv_diag[j];
    for (int j = m - 1; j >= 0; --j) {  // L^T y' = y: row j of L^T is column j of L
      float s = y[j];
      for (int q = col[j]; q < col[j + 1]; ++q) s -= value[q] * y[row[q]];
      y[j] = s;
    }
    z.resize(std::size_t(m));
    for (int d = 0; d < m; ++d) z[d] = y[perm[d]];
  }
};

NewtonKrylov::NewtonKrylov(const Body& body, const Load& load)
    : body_(body), load_(load), factor_(std::make_unique<Factor>()), work_(body.n()) {
  const auto& mx = load.free_x();
  const auto& my = load.free_y();
  for (std::int64_t i = body.interior_begin(); i < body.interior_end(); ++i) {
    if (!body.present(i)) continue;
    if (mx[i] != 0.0) dof_.push_back(2 * i), weight_.push_back(body.volume[i]);
    if (my[i] != 0.0) dof_.push_back(2 * i + 1), weight_.push_back(body.volume[i]);
  }
  // Partial sums of the dot products per block of points (a lattice row), in block order.
  const std::int64_t block = body.is_mesh() ? kMeshBlock : body.lattice.nx;
  const std::size_t blocks = std::size_t((body.n() + block - 1) / block);
  block_first_.assign(blocks + 1, 0);
  for (std::size_t r = 0, d = 0; r <= blocks; ++r) {
    while (d < dof_.size() && (dof_[d] >> 1) < std::int64_t(r) * block) ++d;
    block_first_[r] = std::int64_t(d);
  }
  // Each point's degrees of freedom in the whole body's numbering, the halo's included: the
  // preconditioner couples a strip's points to its halo (docs/mpi.md).
  const std::int64_t first = comm::offset(body.strip, std::int64_t(dof_.size()));
  global_x_.assign(std::size_t(body.n()), -1.0);
  global_y_.assign(std::size_t(body.n()), -1.0);
  for (std::size_t d = 0; d < dof_.size(); ++d)
    ((dof_[d] & 1) ? global_y_ : global_x_)[dof_[d] >> 1] = double(first + std::int64_t(d));
  comm::exchange_halo(body, global_x_, global_y_);
  dofs_ = comm::sum(body.strip, std::int64_t(dof_.size()));
}

double NewtonKrylov::dot(const std::vector<double>& a, const std::vector<double>& b) const {
  std::vector<double> part(block_first_.size() - 1);
#pragma omp parallel for schedule(static)
  for (std::size_t r = 0; r < part.size(); ++r) {
    double s = 0;
    for (std::int64_t d = block_first_[r]; d < block_first_[r + 1]; ++d) s += a[d] * b[d];
    part[r] = s;
  }
  double total = 0;  // in block order, over the strips too: the same for any N and threads
  comm::block_sums(body_, {&part}, &total);
  return total;
}

NewtonKrylov::~NewtonKrylov() = default;

void NewtonKrylov::factorize() {
  const Body& b = body_;
  const std::int64_t n = b.n();
  const double reach = kShortBond * b.lattice.dx;
  // Per point, the factor that gives its short bonds the moment sum_b k_b |xi|^2 of its whole
  // family (k_b = c coef_b / |xi| for the force density, so the moment is c sum coef |xi|).
  scale_.assign(n, 0.0);
  std::vector<std::int64_t> intact(n, 0);
  // The interior's points: a strip's halo points get their factors from their own strip.
#pragma omp parallel for schedule(static)
  for (std::int64_t i = b.interior_begin(); i < b.interior_end(); ++i) {
    if (!b.present(i)) continue;
    double all = 0, near = 0;
    b.for_each_bond(
        i, [&](std::int64_t, std::int64_t, double, double, double len, double, double coef) {
          all += coef * len;
          if (len <= reach) near += coef * len;
          intact[i] += coef != 0.0;
        });
    scale_[i] = near > 0 ? all / near : 0.0;
  }
  std::vector<double> unused(n, 0.0);
  comm::exchange_halo(b, scale_, unused);
  near_coef_.clear();
  factored_intact_ = 0;
  for (std::int64_t i = b.interior_begin(); i < b.interior_end(); ++i) {
    factored_intact_ += intact[i];
    if (!b.present(i)) continue;
    b.for_each_bond(
        i, [&](std::int64_t, std::int64_t, double, double, double len, double, double coef) {
          if (len <= reach) near_coef_.push_back(coef);
        });
  }
  factored_intact_ = comm::sum(b.strip, factored_intact_);
  build();
}

void NewtonKrylov::build() {
  const Body& b = body_;
  const double reach = kShortBond * b.lattice.dx;
  const auto index = [&](std::int64_t i, int p) { return int((p ? global_y_ : global_x_)[i]); };
  // Split over strips, each rank lists its points' entries (row, column, value), in point
  // order, and rank 0 gathers them in rank order: the serial run's list, so the same matrix.
  const bool split = b.strip.split();
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> flat;
  const auto add = [&](int p, int q, double v) {
    if (!split) {
      t.emplace_back(p, q, v);
      return;
    }
    flat.push_back(p), flat.push_back(q), flat.push_back(v);
  };
  std::size_t q = 0;  // position in near_coef_
  for (std::int64_t i = b.interior_begin(); i < b.interior_end(); ++i) {
    if (!b.present(i)) continue;
    const int di[2] = {index(i, 0), index(i, 1)};
    b.for_each_bond(
        i, [&](std::int64_t, std::int64_t j, double xix, double xiy, double len, double) {
          if (len > reach) return;
          const double coef = near_coef_[q++];
          if (coef == 0.0 || (di[0] < 0 && di[1] < 0)) return;
          // Row i weighted by V_i: the matrix is symmetric since V_i coef_ij = V_i V_j beta sf.
          const double kb = b.c * coef * b.volume[i] / len * std::sqrt(scale_[i] * scale_[j]);
          const double e[2] = {xix / len, xiy / len};
          const int dj[2] = {index(j, 0), index(j, 1)};
          for (int p = 0; p < 2; ++p) {
            if (di[p] < 0) continue;
            for (int r = 0; r < 2; ++r) {
              const double v = kb * e[p] * e[r];
              if (di[r] >= 0) add(di[p], di[r], v);
              if (dj[r] >= 0) add(di[p], dj[r], -v);
            }
          }
        });
  }
  if (split) {
    flat = comm::gather(b.strip, flat);
    if (b.strip.rank != 0) return;  // the factor lives on rank 0 (precondition)
    t.reserve(flat.size() / 3);
    for (std::size_t e = 0; e < flat.size(); e += 3)
      t.emplace_back(int(flat[e]), int(flat[e + 1]), flat[e + 2]);
    std::vector<double>().swap(flat);
  }
  const int m = int(dofs_);
  Eigen::SparseMatrix<double> P(m, m);
  P.setFromTriplets(t.begin(), t.end());
  double mean = 0;
  for (int d = 0; d < m; ++d) mean += P.coeff(d, d);
  mean = m > 0 ? mean / m : 1.0;
  // A degree of freedom without short bonds (a loose point) is decoupled, not singular.
  for (int d = 0; d < m; ++d) {
    const double diag = P.coeff(d, d);
    P.coeffRef(d, d) = (diag > 1e-12 * mean ? diag : mean) + kShift * mean;
  }
  factor_->set(P);
}

void NewtonKrylov::write(std::ostream& out) const {
  const std::int64_t sizes[2] = {std::int64_t(scale_.size()), std::int64_t(near_coef_.size())};
  out.write(reinterpret_cast<const char*>(&factored_intact_), sizeof factored_intact_);
  out.write(reinterpret_cast<const char*>(sizes), sizeof sizes);
  out.write(reinterpret_cast<const char*>(scale_.data()), std::streamsize(sizes[0] * 8));
  out.write(reinterpret_cast<const char*>(near_coef_.data()), std::streamsize(sizes[1] * 8));
}

void NewtonKrylov::read(std::istream& in) {
  std::int64_t sizes[2] = {0, 0};
  in.read(reinterpret_cast<char*>(&factored_intact_), sizeof factored_intact_);
  in.read(reinterpret_cast<char*>(sizes), sizeof sizes);
  if (!in || sizes[0] < 0 || sizes[0] > body_.n() || sizes[1] < 0 || sizes[1] > 64 * body_.n())
    throw std::runtime_error("checkpoint is truncated or does not match this case");
  scale_.resize(std::size_t(sizes[0]));
  near_coef_.resize(std::size_t(sizes[1]));
  in.read(reinterpret_cast<char*>(scale_.data()), std::streamsize(sizes[0] * 8));
  in.read(reinterpret_cast<char*>(near_coef_.data()), std::streamsize(sizes[1] * 8));
  if (in && factored_intact_ >= 0) build();
}

void NewtonKrylov::refresh(std::int64_t intact_bonds) {
  if (factored_intact_ < 0 ||
      double(factored_intact_ - intact_bonds) > kRefactorShare * double(factored_intact_))
    factorize();
}

void NewtonKrylov::gather_residual(const Fields& f, std::vector<double>& r) const {
  r.resize(dof_.size());
  for (std::size_t d = 0; d < dof_.size(); ++d) {
    const std::int64_t i = dof_[d] >> 1;
    r[d] = (dof_[d] & 1) ? f.fy[i] + f.by[i] : f.fx[i] + f.bx[i];
  }
}

void NewtonKrylov::apply(const std::vector<double>& v, std::vector<double>& out) {
  std::fill(work_.vx.begin(), work_.vx.end(), 0.0);
  std::fill(work_.vy.begin(), work_.vy.end(), 0.0);
  for (std::size_t d = 0; d < dof_.size(); ++d) {
    const std::int64_t i = dof_[d] >> 1;
    ((dof_[d] & 1) ? work_.vy[i] : work_.vx[i]) = v[d];
  }
  comm::exchange_halo(body_, work_.vx, work_.vy);
  const auto t0 = std::chrono::steady_clock::now();
  stiffness_product(body_, stiffness_, work_.vx, work_.vy, work_.fx, work_.fy);
  probe_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.resize(dof_.size());
  for (std::size_t d = 0; d < dof_.size(); ++d) {
    const std::int64_t i = dof_[d] >> 1;
    out[d] = -((dof_[d] & 1) ? work_.fy[i] : work_.fx[i]);
  }
}

void NewtonKrylov::precondition(const std::vector<double>& r, std::vector<double>& z) const {
  std::vector<double> w(r.size());
  for (std::size_t d = 0; d < r.size(); ++d) w[d] = weight_[d] * r[d];
  if (!body_.strip.split()) return factor_->solve(w, z);
  // Over strips: rank 0 solves with the whole residual (gathered in the whole body's order)
  // and hands each rank its part of the solution.
  const std::vector<double> all = comm::gather(body_.strip, w);
  std::vector<double> sol;
  if (body_.strip.rank == 0) factor_->solve(all, sol);
  z.resize(r.size());
  comm::scatter(body_.strip, sol, z);
}

NewtonKrylov::Step NewtonKrylov::step(Fields& f, ForceModel& forces, double residual, double eta) {
  Step out;
  probe_s_ = 0;
  const std::size_t m = dof_.size();
  std::vector<double> r0;
  gather_residual(f, r0);
  {  // the tangent at f, bond by bond, for every product of this step
    const auto t0 = std::chrono::steady_clock::now();
    forces.tangent(f, stiffness_);
    probe_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++out.evaluations;
  }

  // Right-preconditioned GMRES on A x = R, A = -J, from x = 0 (Saad, Iterative Methods, §9.3).
  const double beta = std::sqrt(dot(r0, r0));
  std::vector<std::vector<double>> V(1, r0), Z;
  for (double& x : V[0]) x /= beta;
  std::vector<std::vector<double>> H;  // H[j] = column j, j + 2 entries
  std::vector<double> cs, sn, g{beta};
  std::vector<double> w;
  int k = 0;
  for (; k < kKrylovMax; ++k) {
    Z.emplace_back();
    precondition(V[k], Z[k]);
    apply(Z[k], w);
    ++out.evaluations;
    std::vector<double> h(k + 2, 0.0);
    for (int i = 0; i <= k; ++i) {  // modified Gram-Schmidt
      h[i] = dot(w, V[i]);
      for (std::size_t d = 0; d < m; ++d) w[d] -= h[i] * V[i][d];
    }
    h[k + 1] = std::sqrt(dot(w, w));
    for (int i = 0; i < k; ++i) {  // earlier rotations
      const double a = cs[i] * h[i] + sn[i] * h[i + 1];
      h[i + 1] = -sn[i] * h[i] + cs[i] * h[i + 1];
      h[i] = a;
    }
    const double rho = std::hypot(h[k], h[k + 1]);
    cs.push_back(rho > 0 ? h[k] / rho : 1.0);
    sn.push_back(rho > 0 ? h[k + 1] / rho : 0.0);
    const double hk1 = h[k + 1];
    h[k] = rho;
    h[k + 1] = 0;
    g.push_back(-sn[k] * g[k]);
    g[k] *= cs[k];
    H.push_back(std::move(h));
    if (std::abs(g[k + 1]) <= eta * beta || hk1 == 0.0) {
      ++k;
      break;
    }
    V.emplace_back(w);
    for (double& x : V.back()) x /= hk1;
  }
  out.krylov = k;
  std::vector<double> y(k, 0.0);
  for (int i = k - 1; i >= 0; --i) {
    double s = g[i];
    for (int j = i + 1; j < k; ++j) s -= H[j][i] * y[j];
    y[i] = s / H[i][i];
  }
  std::vector<double> x(m, 0.0);
  for (int j = 0; j < k; ++j)
    for (std::size_t d = 0; d < m; ++d) x[d] += y[j] * Z[j][d];

  // Backtracking line search on the relative residual.
  std::vector<double> u0(m);
  for (std::size_t d = 0; d < m; ++d) {
    const std::int64_t i = dof_[d] >> 1;
    u0[d] = (dof_[d] & 1) ? f.uy[i] : f.ux[i];
  }
  const auto& mx = load_.free_x();
  const auto& my = load_.free_y();
  const std::int64_t block = body_.is_mesh() ? kMeshBlock : body_.lattice.nx;
  double alpha = 1.0;
  for (int t = 0; t <= kBacktracks; ++t, alpha *= 0.5) {
    for (std::size_t d = 0; d < m; ++d) {
      const std::int64_t i = dof_[d] >> 1;
      ((dof_[d] & 1) ? f.uy[i] : f.ux[i]) = u0[d] + alpha * x[d];
    }
    const auto t0 = std::chrono::steady_clock::now();
    out.would_break = forces.trial(f);
    probe_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++out.evaluations;
    out.residual = relative_residual(body_, f, mx, my, block);
    if (out.residual <= (1.0 - kArmijo * alpha) * residual) {
      out.descent = true;
      break;
    }
  }
  out.force_s = probe_s_;
  return out;  // no decrease: f holds the last, shortest try with its forces
}

}  // namespace pdp
