// Beta distribution closed forms against independent computations: std::lgamma for the
// density, numerical integration for entropy and KL, the textbook mode and mean.
#include "rl/beta_distribution.hpp"

#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace sd {
namespace {

double Pdf(double a, double b, double x) {
  return std::exp((a - 1) * std::log(x) + (b - 1) * std::log1p(-x) -
                  (std::lgamma(a) + std::lgamma(b) - std::lgamma(a + b)));
}

// Midpoint rule on (0, 1) with a fine grid (the integrands below are smooth for a, b >= 1.5).
double Integrate(const std::function<double(double)>& f) {
  const int n = 200000;
  double s = 0;
  for (int i = 0; i < n; ++i) s += f((i + 0.5) / n);
  return s / n;
}

BetaDistribution Make(double a, double b) {
  return {torch::full({1, 1}, a, torch::kFloat64), torch::full({1, 1}, b, torch::kFloat64)};
}

TEST(BetaDistribution, LogProbMatchesTheDensity) {
  for (auto [a, b, x] : {std::tuple{2.0, 3.0, 0.3}, {0.7, 1.8, 0.05}, {5.0, 1.2, 0.9}}) {
    const double lp = Make(a, b).LogProb(torch::full({1, 1}, x, torch::kFloat64)).item<double>();
    EXPECT_NEAR(lp, std::log(Pdf(a, b, x)), 1e-9) << a << " " << b << " " << x;
  }
}

TEST(BetaDistribution, EntropyMatchesNumericalIntegral) {
  for (auto [a, b] : {std::pair{2.0, 3.0}, {1.5, 1.5}, {4.0, 2.5}}) {
    const double h = -Integrate([&](double x) {
      const double p = Pdf(a, b, x);
      return p * std::log(p);
    });
    EXPECT_NEAR(Make(a, b).Entropy().item<double>(), h, 1e-4) << a << " " << b;
  }
  EXPECT_NEAR(Make(1, 1).Entropy().item<double>(), 0.0, 1e-12);  // uniform
}

TEST(BetaDistribution, KlMatchesNumericalIntegralAndIsZeroForEqual) {
  for (auto [a1, b1, a2, b2] : {std::tuple{2.0, 3.0, 2.5, 1.5}, {1.5, 4.0, 3.0, 3.0}}) {
    const double kl = Integrate([&](double x) {
      const double p = Pdf(a1, b1, x), q = Pdf(a2, b2, x);
      return p * std::log(p / q);
    });
    EXPECT_NEAR(BetaKl(Make(a1, b1), Make(a2, b2)).item<double>(), kl, 1e-4);
  }
  EXPECT_NEAR(BetaKl(Make(2.2, 3.3), Make(2.2, 3.3)).item<double>(), 0.0, 1e-12);
  EXPECT_GT(BetaKl(Make(2, 5), Make(5, 2)).item<double>(), 0.1);
}

TEST(BetaDistribution, ModeFollowsRoachsCases) {
  EXPECT_NEAR(Make(3, 2).Mode().item<double>(), 2.0 / 3.0, 1e-12);      // (a-1)/(a+b-2)
  EXPECT_EQ(Make(0.5, 2).Mode().item<double>(), 0.0);                   // only b > 1
  EXPECT_EQ(Make(2, 0.5).Mode().item<double>(), 1.0);                   // only a > 1
  EXPECT_NEAR(Make(0.5, 0.8).Mode().item<double>(), 0.5 / 1.3, 1e-12);  // the mean
  EXPECT_NEAR(Make(1, 1).Mode().item<double>(), 0.5, 1e-12);
}

TEST(BetaDistribution, SamplesHaveTheMeanAndAreReproducible) {
  BetaDistribution d{torch::full({20000, 1}, 2.0), torch::full({20000, 1}, 6.0)};
  at::Generator g1 = at::make_generator<at::CPUGeneratorImpl>(7), g2 = at::make_generator<at::CPUGeneratorImpl>(7);
  const torch::Tensor s1 = d.Sample(g1), s2 = d.Sample(g2);
  EXPECT_TRUE(torch::equal(s1, s2));
  EXPECT_NEAR(s1.mean().item<double>(), 0.25, 0.005);
  EXPECT_GE(s1.min().item<double>(), 0.0);
  EXPECT_LE(s1.max().item<double>(), 1.0);
}

}  // namespace
}  // namespace sd
