// Tests for core/collision_registry: the leaderboard's CollisionTest rules (id memory 5 s,
// ignore within 3 m of a registered collision, forget a place beyond 5 m).
#include "core/collision_registry.hpp"

#include <gtest/gtest.h>

namespace sd {
namespace {

// Feeds one contact per tick (0.1 s) with actor `uid` at ego position (x, 0) from t0 for
// `seconds`; returns how many registered.
int Contact(CollisionRegistry& reg, int uid, double x, double t0, double seconds) {
  int n = 0;
  for (double t = t0; t < t0 + seconds - 1e-9; t += 0.1) {
    reg.Forget({x, 0}, t);
    n += reg.Register(uid, {x, 0}, t) ? 1 : 0;
  }
  return n;
}

TEST(CollisionRegistry, DefaultsAreTheLeaderboards) {
  const CollisionRules r;
  EXPECT_DOUBLE_EQ(r.min_area, 3.0);
  EXPECT_DOUBLE_EQ(r.max_area, 5.0);
  EXPECT_DOUBLE_EQ(r.id_memory, 5.0);
}

TEST(CollisionRegistry, OneLongContactIsOneCollision) {
  CollisionRegistry reg;
  EXPECT_EQ(Contact(reg, 7, 10, 0, 20), 1);  // 20 s standing in contact
}

TEST(CollisionRegistry, TheSameActorWithinFiveSecondsIsOne) {
  CollisionRegistry reg;
  ASSERT_TRUE(reg.Register(7, {0, 0}, 0));
  reg.Forget({20, 0}, 3.0);  // the ego moved on: the place is forgotten, the id is not
  EXPECT_FALSE(reg.Register(7, {20, 0}, 3.0));
  reg.Forget({40, 0}, 5.1);  // more than 5 s after the collision: the id is forgotten too
  EXPECT_TRUE(reg.Register(7, {40, 0}, 5.1));
}

TEST(CollisionRegistry, TwoActorsWithinThreeMetresAreOne) {
  CollisionRegistry reg;
  ASSERT_TRUE(reg.Register(1, {0, 0}, 0));
  reg.Forget({2.5, 0}, 1.0);
  EXPECT_FALSE(reg.Register(2, {2.5, 0}, 1.0));  // 2.5 m from the first: ignored
  reg.Forget({0, 2.9}, 9.0);
  EXPECT_FALSE(reg.Register(3, {0, 2.9}, 9.0));  // still within 3 m, whatever the time
}

TEST(CollisionRegistry, ASecondCollisionTenMetresOnIsTwo) {
  CollisionRegistry reg;
  EXPECT_EQ(Contact(reg, 1, 0, 0, 1), 1);
  EXPECT_EQ(Contact(reg, 2, 10, 2, 1), 1);
}

TEST(CollisionRegistry, APlaceIsKeptWithinFiveMetresAndForgottenBeyond) {
  CollisionRegistry reg;
  ASSERT_TRUE(reg.Register(1, {0, 0}, 0));
  reg.Forget({4.5, 0}, 1.0);  // within 5 m: the place stays
  reg.Forget({2.0, 0}, 2.0);
  EXPECT_FALSE(reg.Register(2, {2.0, 0}, 2.0));
  reg.Forget({6.0, 0}, 3.0);  // beyond 5 m: forgotten
  reg.Forget({2.0, 0}, 4.0);
  EXPECT_TRUE(reg.Register(3, {2.0, 0}, 4.0));
}

TEST(CollisionRegistry, ResetForgetsEverything) {
  CollisionRegistry reg;
  ASSERT_TRUE(reg.Register(1, {0, 0}, 0));
  reg.Reset();
  EXPECT_TRUE(reg.Register(1, {0, 0}, 0.1));
}

TEST(CollisionRegistry, RulesAreConfigurable) {
  CollisionRegistry reg(CollisionRules{.min_area = 0.0, .max_area = 0.0, .id_memory = 0.0});
  ASSERT_TRUE(reg.Register(1, {0, 0}, 0));
  reg.Forget({0.5, 0}, 0.1);
  EXPECT_TRUE(reg.Register(2, {0.5, 0}, 0.1));  // no area memory
  reg.Forget({1.0, 0}, 0.2);
  EXPECT_TRUE(reg.Register(2, {1.0, 0}, 0.2));  // no id memory either
}

}  // namespace
}  // namespace sd
