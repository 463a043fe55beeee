// RouteResample: a route model's channel maps onto an observation of another resolution over
// the same metres by an integer factor (max pool / nearest for the inputs, bilinear / average
// for the logits); other geometries are refused naming the key.
#include "perception/route_resample.hpp"

#include <gtest/gtest.h>

#include "core/config_error.hpp"

namespace sd {
namespace {

const BevSpec kFine = DefaultBevSpec();          // 192 px at 5 px/m
const BevSpec kCoarse = ScaledBevSpec(96, 2.5);  // 96 px at 2.5 px/m: the same 38.4 m

TEST(RouteResample, MapsTheSameMetresByAnIntegerFactorEitherWay) {
  const RouteResample down = PlanRouteResample(kCoarse, kFine, "observation.route");
  EXPECT_EQ(down.model_size, 96);
  EXPECT_EQ(down.obs_size, 192);
  EXPECT_FALSE(down.identity());
  const RouteResample up = PlanRouteResample(kFine, kCoarse, "observation.route");
  EXPECT_EQ(up.model_size, 192);
  EXPECT_EQ(up.obs_size, 96);
  EXPECT_TRUE(PlanRouteResample(kCoarse, kCoarse, "observation.route").identity());
}

TEST(RouteResample, RefusesOtherMetresOrFactorsNamingTheKey) {
  auto refused = [](const BevSpec& model, const BevSpec& obs) {
    try {
      PlanRouteResample(model, obs, "observation.route");
    } catch (const ConfigError& e) {
      EXPECT_NE(e.problem().find(std::to_string(model.width) + "x"), std::string::npos) << e.problem();
      return e.key();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(refused(kCoarse, ScaledBevSpec(96, 5.0)), "observation.route") << "19.2 m, not 38.4 m";
  EXPECT_EQ(refused(kCoarse, ScaledBevSpec(144, 3.75)), "observation.route") << "factor 1.5";
  BevSpec shifted = kFine;
  shifted.ego_from_bottom = 60;  // the ego 12 m above the bottom, not 8 m
  EXPECT_EQ(refused(kCoarse, shifted), "observation.route");
}

TEST(RouteResample, InputsAreOrPooledOrRepeatedAndLogitsComeBackAtTheObservationSize) {
  torch::Tensor fine = torch::zeros({1, 2, 192, 192});
  fine[0][0][10][21] = 1;  // one pixel of the 2x2 block (5, 10)
  fine[0][1][100][100] = 1;
  const RouteResample down = PlanRouteResample(kCoarse, kFine, "k");
  const torch::Tensor in = RouteInputToModel(fine, down);
  ASSERT_EQ(in.sizes(), (std::vector<std::int64_t>{1, 2, 96, 96}));
  EXPECT_EQ(in[0][0][5][10].item<float>(), 1.0f) << "any set pixel sets its block";
  EXPECT_EQ(in[0][1][50][50].item<float>(), 1.0f);
  EXPECT_EQ(in.sum().item<float>(), 2.0f);
  EXPECT_TRUE(OrPool(fine, 1).equal(fine));

  const RouteResample up = PlanRouteResample(kFine, kCoarse, "k");
  const torch::Tensor coarse = in;
  const torch::Tensor rep = RouteInputToModel(coarse, up);
  ASSERT_EQ(rep.sizes(), (std::vector<std::int64_t>{1, 2, 192, 192}));
  EXPECT_EQ(rep[0][0].narrow(0, 10, 2).narrow(1, 20, 2).sum().item<float>(), 4.0f) << "each pixel becomes 2x2";
  EXPECT_EQ(rep.sum().item<float>(), 8.0f);

  const torch::Tensor logits = torch::arange(96.0 * 96.0).view({1, 1, 96, 96});
  const torch::Tensor back = RouteLogitsToObservation(logits, down);
  ASSERT_EQ(back.sizes(), (std::vector<std::int64_t>{1, 1, 192, 192}));
  const torch::Tensor pooled = RouteLogitsToObservation(back, up);
  ASSERT_EQ(pooled.sizes(), (std::vector<std::int64_t>{1, 1, 96, 96}));
  // Bilinear up then 2x2 mean gives the interior back (a linear ramp).
  EXPECT_NEAR(pooled[0][0][40][40].item<float>(), logits[0][0][40][40].item<float>(), 1e-3);
}

}  // namespace
}  // namespace sd
