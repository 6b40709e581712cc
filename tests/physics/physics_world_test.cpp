#include "mrta/physics/physics_world.hpp"
#include "random_maps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mrta::physics {
namespace {

constexpr double kRadius = 0.4;

PhysicsDef def_with(bool collisions) {
  PhysicsDef def;
  def.agent_radius = kRadius;
  def.agent_collisions = collisions;
  return def;
}

/// A 20x10 map whose column x = 10 is a wall from top to bottom: its left face is x = 10.
GridMap wall_map() {
  GridMap map(20, 10);
  for (int y = 0; y < 10; ++y) map.set_blocked({10, y}, true);
  return map;
}

// Empty 20x10 map, body at (5.5, 5.5), velocity (1, 0) for 10 steps: it ends at (15.5, 5.5).
TEST(PhysicsWorld, FreeBodyMovesExactlyOneUnitPerStep) {
  PhysicsWorld world(GridMap(20, 10), def_with(false));
  const int a = world.add_agent(Vec2(5.5, 5.5));
  for (int k = 0; k < 10; ++k) {
    world.set_velocity(a, Vec2(1.0, 0.0));
    world.step();
    EXPECT_NEAR(world.position(a).x(), 6.5 + k, 1e-4);
  }
  EXPECT_NEAR(world.position(a).x(), 15.5, 1e-4);
  EXPECT_NEAR(world.position(a).y(), 5.5, 1e-4);
}

// The engine's way, far from the origin where float is coarsest: aim each step at the next
// point 1 unit along a line from (470.3, 10.1) (path points in double) with velocity =
// target - position. Every step lands within 2e-5 of its target (half a float ulp at 480 is
// 1.5e-5) and the error does not grow over 400 steps.
TEST(PhysicsWorld, SteeringToPathPointsIsExactToFloatPrecision) {
  PhysicsWorld world(GridMap(480, 480), def_with(false));
  const Vec2 start(470.3, 10.1);
  const Vec2 dir = Vec2(-0.6, 0.8);  // unit length: 1 unit of path per step
  const int a = world.add_agent(start);
  double worst = 0.0;
  for (int k = 1; k <= 400; ++k) {
    const Vec2 target = start + k * dir;
    world.set_velocity(a, target - world.position(a));
    world.step();
    worst = std::max(worst, (world.position(a) - target).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 2e-5);
  EXPECT_GT(worst, 0.0);  // float really is coarser than double here
}

// b2_maxTranslation: velocity (1.9, 0) moves 1.9 in one step, (3, 0) only kMaxSpeed = 2.
TEST(PhysicsWorld, SpeedIsCappedAtMaxTranslation) {
  PhysicsWorld world(GridMap(20, 10), def_with(false));
  const int a = world.add_agent(Vec2(2.5, 2.5));
  const int b = world.add_agent(Vec2(2.5, 7.5));
  world.set_velocity(a, Vec2(1.9, 0.0));
  world.set_velocity(b, Vec2(3.0, 0.0));
  world.step();
  EXPECT_NEAR(world.position(a).x(), 4.4, 1e-5);
  EXPECT_NEAR(world.position(b).x(), 2.5 + PhysicsWorld::kMaxSpeed, 1e-5);
}

// A body at (5.5, 5.5) driven right at 1 unit per step for 10 steps meets the wall face
// x = 10: it stops at 10 - 0.4 = 9.6 (within 0.01) and never reaches past the face. Also
// from x = 5.25, where a step would end inside the wall (9.25 + 1 = 10.25).
TEST(PhysicsWorld, WallStopsBodyAtFaceMinusRadius) {
  for (double start_x : {5.5, 5.25}) {
    PhysicsWorld world(wall_map(), def_with(false));
    const int a = world.add_agent(Vec2(start_x, 5.5));
    for (int k = 0; k < 10; ++k) {
      world.set_velocity(a, Vec2(1.0, 0.0));
      world.step();
      EXPECT_LE(world.position(a).x() + kRadius, 10.0) << "start " << start_x << " step " << k;
    }
    EXPECT_NEAR(world.position(a).x(), 10.0 - kRadius, 0.01) << "start " << start_x;
    EXPECT_NEAR(world.position(a).y(), 5.5, 1e-4);
  }
}

// Diagonal into the wall, velocity (1, 0.5): the body stops at x = 9.6 and, with no
// friction, keeps sliding down at 0.5 per step until the bottom border holds it at y = 9.6.
TEST(PhysicsWorld, BodySlidesAlongWallWithoutFriction) {
  PhysicsWorld world(wall_map(), def_with(false));
  const int a = world.add_agent(Vec2(7.5, 2.5));
  for (int k = 0; k < 20; ++k) {
    world.set_velocity(a, Vec2(1.0, 0.5));
    world.step();
    EXPECT_LE(world.position(a).x() + kRadius, 10.0);
  }
  EXPECT_NEAR(world.position(a).x(), 10.0 - kRadius, 0.01);
  EXPECT_NEAR(world.position(a).y(), 10.0 - kRadius, 0.01);
}

// Empty 10x10 map: driven at speed 2 towards each side for 20 steps, a body stays on the map
// and rests at radius distance from the border (0.4 or 9.6 within 0.01).
TEST(PhysicsWorld, BorderKeepsBodiesOnTheMap) {
  const Vec2 pushes[] = {Vec2(-2, 0), Vec2(2, 0), Vec2(0, -2), Vec2(0, 2), Vec2(1.4, 1.4)};
  for (const Vec2& push : pushes) {
    PhysicsWorld world(GridMap(10, 10), def_with(false));
    const int a = world.add_agent(Vec2(5.0, 5.0));
    for (int k = 0; k < 20; ++k) {
      world.set_velocity(a, push);
      world.step();
      const Vec2 p = world.position(a);
      ASSERT_TRUE(p.minCoeff() >= kRadius - 1e-4 && p.maxCoeff() <= 10.0 - kRadius + 1e-4) << p.transpose();
    }
    for (int i = 0; i < 2; ++i) {
      const double expected = push[i] < 0 ? kRadius : push[i] > 0 ? 10.0 - kRadius : 5.0;
      EXPECT_NEAR(world.position(a)[i], expected, 0.01) << "push " << push.transpose();
    }
  }
}

// Two agents 10 apart driven head-on at 1 unit per step for 10 steps: with contacts off
// (the default) they pass through each other and swap places exactly.
TEST(PhysicsWorld, AgentsPassThroughWithCollisionsOff) {
  PhysicsWorld world(GridMap(20, 10), def_with(false));
  const int a = world.add_agent(Vec2(5.5, 5.5));
  const int b = world.add_agent(Vec2(15.5, 5.5));
  for (int k = 0; k < 10; ++k) {
    world.set_velocity(a, Vec2(1.0, 0.0));
    world.set_velocity(b, Vec2(-1.0, 0.0));
    world.step();
  }
  EXPECT_NEAR(world.position(a).x(), 15.5, 1e-4);
  EXPECT_NEAR(world.position(b).x(), 5.5, 1e-4);
}

// The same head-on drive with contacts on, straight and with a 0.3 offset, and at the 1.4
// diagonal speed: the centres never come closer than 2r - 0.02 = 0.78, and straight on
// neither gets past the other.
TEST(PhysicsWorld, AgentsNeverOverlapWithCollisionsOn) {
  for (double offset : {0.0, 0.3}) {
    for (double speed : {1.0, 1.4}) {
      PhysicsWorld world(GridMap(20, 10), def_with(true));
      const int a = world.add_agent(Vec2(5.5, 5.0));
      const int b = world.add_agent(Vec2(15.5, 5.0 + offset));
      for (int k = 0; k < 12; ++k) {
        world.set_velocity(a, Vec2(speed, 0.0));
        world.set_velocity(b, Vec2(-speed, 0.0));
        world.step();
        EXPECT_GE(distance(world.position(a), world.position(b)), 2 * kRadius - 0.02)
            << "offset " << offset << " speed " << speed << " step " << k;
      }
      if (offset == 0.0) {
        EXPECT_LT(world.position(a).x(), world.position(b).x());
      }
    }
  }
}

// set_position teleports: (3.25, 4.75) is read back exactly, and the next step starts there.
TEST(PhysicsWorld, SetPositionMovesBodyExactly) {
  PhysicsWorld world(GridMap(20, 10), def_with(false));
  const int a = world.add_agent(Vec2(1.5, 1.5));
  world.set_velocity(a, Vec2(0.0, 1.0));
  world.step();
  world.set_position(a, Vec2(3.25, 4.75));
  EXPECT_EQ(world.position(a), Vec2(3.25, 4.75));
  world.step();  // the velocity is kept
  EXPECT_EQ(world.position(a), Vec2(3.25, 5.75));
  EXPECT_EQ(world.velocity(a), Vec2(0.0, 1.0));
}

/// Runs 4 colliding agents on a blob map for 200 steps of pseudo-random commands.
std::vector<Vec2> scripted_run(const GridMap& map) {
  PhysicsWorld world(map, def_with(true));
  const Vec2 starts[] = {Vec2(5.5, 5.5), Vec2(58.5, 5.5), Vec2(5.5, 58.5), Vec2(58.5, 58.5)};
  for (const Vec2& s : starts) world.add_agent(s);
  Rng rng(7);
  std::vector<Vec2> trace;
  for (int k = 0; k < 200; ++k) {
    for (int i = 0; i < world.agent_count(); ++i) {
      world.set_velocity(i, Vec2(2.0 * rng.uniform() - 1.0, 2.0 * rng.uniform() - 1.0));
      if (k == 100) world.set_position(i, starts[i]);
    }
    world.step();
    for (int i = 0; i < world.agent_count(); ++i) trace.push_back(world.position(i));
  }
  return trace;
}

// Determinism: the same commands in two worlds give bit-identical positions at every step.
TEST(PhysicsWorld, SameCommandsGiveBitIdenticalPositions) {
  GridMap map = testing::blob_map(64, 64, 0.25, 3);
  for (Cell c : {Cell{5, 5}, Cell{58, 5}, Cell{5, 58}, Cell{58, 58}}) map.set_blocked(c, false);
  const std::vector<Vec2> first = scripted_run(map);
  const std::vector<Vec2> second = scripted_run(map);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    ASSERT_EQ(first[i].x(), second[i].x()) << i;
    ASSERT_EQ(first[i].y(), second[i].y()) << i;
  }
  EXPECT_NE(first.front(), first.back());
}

// The world holds exactly the merged rectangles (border not counted).
TEST(PhysicsWorld, ObstacleRectanglesMatchMerge) {
  const GridMap map = testing::blob_map(120, 80, 0.3, 5);
  PhysicsWorld world(map, def_with(false));
  EXPECT_EQ(world.obstacle_rectangles(), merge_obstacles(map).size());
  EXPECT_GT(world.obstacle_rectangles(), 0u);
  EXPECT_EQ(PhysicsWorld(GridMap(10, 10), def_with(false)).obstacle_rectangles(), 0u);
}

// Asking for an agent that does not exist, or a radius <= 0, is an error.
TEST(PhysicsWorld, RejectsBadInput) {
  PhysicsWorld world(GridMap(10, 10), def_with(false));
  EXPECT_THROW(world.position(0), std::out_of_range);
  PhysicsDef bad;
  bad.agent_radius = 0.0;
  EXPECT_THROW(PhysicsWorld(GridMap(10, 10), bad), std::invalid_argument);
}

}  // namespace
}  // namespace mrta::physics
