// What an actor sees of the world's observation: the identity, or the goal distance clipped.
#include "nets/agent/observation_mapping.h"

#include <gtest/gtest.h>

namespace sdnav::nets {
namespace {

envs::Observation with_distance(float d) {
  envs::Observation o{};
  for (int i = 0; i < envs::kObservationSize; ++i) o[i] = 0.01f * static_cast<float>(i);
  o[envs::kGoalDistance] = d;
  return o;
}

TEST(ObservationMapping, TheIdentityAndNoLimitChangeNothing) {
  const envs::EnvConfig world;
  for (const ObservationMapping& m : {ObservationMapping(), ObservationMapping(0, world)})
    for (float d : {0.0f, 0.7f, 3.5f}) EXPECT_EQ(m.to_actor(with_distance(d)), with_distance(d)) << d;
}

TEST(ObservationMapping, ClipsOnlyTheGoalDistanceAtTheLimitInTheWorldsUnits) {
  envs::EnvConfig world;
  world.target_distance_scale = 1000;  // an observed distance of 1 is 1 km
  const ObservationMapping m(2500, world);
  EXPECT_EQ(m.to_actor(with_distance(1.0f)), with_distance(1.0f));  // 1 km: within the limit
  EXPECT_EQ(m.to_actor(with_distance(7.0f)), with_distance(2.5f));  // 7 km looks like 2.5 km
  envs::Observation row = with_distance(4.0f);
  m.to_actor(row.data());
  EXPECT_EQ(row, with_distance(2.5f));
}

}  // namespace
}  // namespace sdnav::nets
