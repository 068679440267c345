// G_F of the bond laws (docs/fracture-energy.md): the closed forms against numerical
// integration of the laws' own g/c and of the 2D bond integral over a straight crack.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "core/micromodulus.hpp"
#include "materials/fracture_energy.hpp"
#include "materials/pmb.hpp"
#include "materials/rock.hpp"
#include "rock_params.hpp"

namespace pdp {
namespace {

constexpr double kH = 0.05, kDelta = 2e-3;  // thickness, horizon (m)

// Gauss-Legendre rule of order 20 on [a, b] applied to f, in n equal panels.
template <class F>
double gauss(F f, double a, double b, int n = 8) {
  static const double x[10] = {0.0765265211334973, 0.2277858511416451, 0.3737060887154195,
                               0.5108670019508271, 0.6360536807265150, 0.7463319064601508,
                               0.8391169718222188, 0.9122344282513259, 0.9639719272779138,
                               0.9931285991850949};
  static const double w[10] = {0.1527533871307258, 0.1491729864726037, 0.1420961093183820,
                               0.1316886384491766, 0.1181945319615184, 0.1019301198172404,
                               0.0832767415767048, 0.0626720483341091, 0.0406014298003869,
                               0.0176140071391521};
  const double h = (b - a) / n;
  double sum = 0.0;
  for (int p = 0; p < n; ++p) {
    const double mid = a + (p + 0.5) * h, r = 0.5 * h;
    for (int i = 0; i < 10; ++i) sum += w[i] * r * (f(mid - r * x[i]) + f(mid + r * x[i]));
  }
  return sum;
}

// G_F straight from its definition: 2 h int_0^delta dz int_z^delta dxi int_0^acos(z/xi) dtheta
// of omega_f(xi) xi, omega_f = c xi W_f. The inner xi integral is taken in t with
// xi = z + (delta - z) t^2, which removes the square-root kink of acos(z/xi) at xi = z.
double gf_by_quadrature(double c, double wf) {
  const auto over_xi = [&](double z) {
    return gauss(
        [&](double t) {
          const double xi = z + (kDelta - z) * t * t;
          const double theta = std::acos(z / xi);  // the theta integral of a constant
          return c * xi * wf * xi * theta * 2.0 * (kDelta - z) * t;
        },
        0.0, 1.0);
  };
  return 2.0 * kH * gauss(over_xi, 0.0, kDelta);
}

TEST(FractureEnergy, PmbMatchesTheBondIntegralAndHaBobaru) {
  MaterialSpec m;
  m.model = MaterialModel::Pmb;
  m.s0 = 1.3e-3;
  const double c = micromodulus(m.E, m.nu, kH, kDelta);
  // W_f by quadrature of the PMB law's own g/c from 0 to s0.
  PmbLaw law{m.s0};
  PmbLaw::History h;
  const double wf = gauss([&](double s) { return law.g_over_c(s, h); }, 0.0, m.s0);
  EXPECT_NEAR(fracture_work_over_c(m), wf, 1e-12 * wf);
  const double gf = fracture_energy(m, kH, kDelta);
  EXPECT_NEAR(gf, gf_by_quadrature(c, wf), 1e-6 * gf);
  // The known 2D closed form (Ha & Bobaru 2010): G0 = c s0^2 h delta^4 / 4.
  EXPECT_NEAR(gf, c * m.s0 * m.s0 * kH * std::pow(kDelta, 4) / 4.0, 1e-12 * gf);
}

class FractureEnergyRock : public ::testing::TestWithParam<test::RockParams> {};

TEST_P(FractureEnergyRock, ClosedFormMatchesQuadratureOfTheLaw) {
  const MaterialSpec m = GetParam().spec();
  const RockEnvelope env(m);
  const auto g = [&](double s) { return env.g_over_c(s); };
  // Split at the kink s1t so that each piece is smooth.
  const double wf = gauss(g, 0.0, env.s1t) + gauss(g, env.s1t, env.st);
  EXPECT_NEAR(fracture_work_over_c(m), wf, 1e-9 * wf);
  EXPECT_NEAR(fracture_work_over_c(m), env.work_over_c(env.st), 1e-9 * wf);
  const double c = micromodulus(m.E, m.nu, kH, kDelta);
  const double gf = fracture_energy(m, kH, kDelta);
  EXPECT_NEAR(gf, gf_by_quadrature(c, wf), 1e-6 * gf);
}

TEST_P(FractureEnergyRock, TargetRoundTrip) {
  MaterialSpec m = GetParam().spec();
  const double gf = fracture_energy(m, kH, kDelta);
  EXPECT_NEAR(beta_t_for_fracture_energy(m, kH, kDelta, gf), m.beta_t, 1e-9 * m.beta_t);
  for (double factor : {0.5, 2.0, 10.0}) {
    const double want = factor * gf;
    MaterialSpec fit = m;
    try {
      fit.beta_t = beta_t_for_fracture_energy(m, kH, kDelta, want);
    } catch (const CaseError&) {
      continue;  // below the reachable minimum; checked separately
    }
    EXPECT_NEAR(fracture_energy(fit, kH, kDelta), want, 1e-9 * want) << factor;
  }
  // Monotone: more beta_t, more G_F.
  MaterialSpec more = m;
  more.beta_t = m.beta_t * 1.1;
  EXPECT_GT(fracture_energy(more, kH, kDelta), gf);
}

INSTANTIATE_TEST_SUITE_P(Params, FractureEnergyRock,
                         ::testing::Values(test::kPaper41, test::kPaper43, test::kAsymmetric),
                         ::testing::PrintToStringParamName());

TEST(FractureEnergy, UnreachableTargetNamesBetaT) {
  const MaterialSpec m = test::kPaper41.spec();
  const double gf = fracture_energy(m, kH, kDelta);
  try {
    beta_t_for_fracture_energy(m, kH, kDelta, 1e-3 * gf);
    FAIL() << "a G_F far below the linear band's was reached";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key(), "material.beta_t");
  }
}

}  // namespace
}  // namespace pdp
