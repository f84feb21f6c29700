#include "envs/env_config.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sdnav::envs {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(EnvConfig, DefaultsAreThePapersValues) {
  const EnvConfig c;
  EXPECT_EQ(c.area_side, 1800.0);
  EXPECT_EQ(c.grid_period, 180.0);
  EXPECT_EQ(c.cylinder_radius, 60.0);
  EXPECT_EQ(c.range_finder_max_range, 100.0);
  EXPECT_EQ(c.stray_distance, 10000.0);
  EXPECT_EQ(c.obstacle_penalty_scale, 50.0);
  EXPECT_EQ(c.step_reward, -5.0);
  EXPECT_EQ(c.stray_penalty, -30.0);
  EXPECT_EQ(c.max_steps, 300);
  EXPECT_NO_THROW(c.validate());
  // Heights 53..237 m lie in the paper's 30-240 m; the tallest rise above the ceiling.
  EXPECT_GE(c.height_base + c.height_step, 30.0);
  EXPECT_LE(c.height_base + c.height_step * c.height_levels, 240.0);
  EXPECT_LT(c.ceiling, c.height_base + c.height_step * c.height_levels);
  EXPECT_NEAR(c.range_finder_angles[3], M_PI / 2, 1e-12);
}

TEST(EnvConfig, PresetsMatchSectionIVD) {
  EXPECT_EQ(EnvConfig::preset("ENV-I").density, 0.4);
  EXPECT_EQ(EnvConfig::preset("ENV-II").density, 0.8);
  const EnvConfig three = EnvConfig::preset("ENV-III");
  EXPECT_EQ(three.density, 0.6);
  EXPECT_EQ(three.area_factor, 8.0);
  EXPECT_NEAR(three.world_side() * three.world_side(), 8 * 1800.0 * 1800.0, 1e-6);  // x_a multiplies the area
  EXPECT_EQ(EnvConfig::preset("ENV-IV").refresh_interval, 45);
  EXPECT_EQ(EnvConfig::preset("ENV-I").refresh_interval, 0);
  const std::string e = error_of([] { EnvConfig::preset("ENV-V"); });
  EXPECT_NE(e.find("ENV-V"), std::string::npos) << e;
}

TEST(EnvConfig, JsonRoundTripKeepsEveryField) {
  EnvConfig c = EnvConfig::preset("ENV-III");
  c.reward_mode = RewardMode::sparse;
  c.box_random_yaw = true;
  c.range_finder_angles[2] = 0.25;
  const EnvConfig back = EnvConfig::from_json(c.to_json());
  EXPECT_EQ(back.to_json(), c.to_json());
  EXPECT_EQ(back.reward_mode, RewardMode::sparse);
  EXPECT_EQ(back.range_finder_angles[2], 0.25);
}

TEST(EnvConfig, OverridesApplyOnTopOfABase) {
  const EnvConfig c = EnvConfig::from_json({{"ceiling", 200.0}, {"refresh_interval", 10}}, EnvConfig::preset("ENV-II"));
  EXPECT_EQ(c.ceiling, 200.0);
  EXPECT_EQ(c.refresh_interval, 10);
  EXPECT_EQ(c.density, 0.8);
}

TEST(EnvConfig, UnknownKeysAndBadValuesNameThemselves) {
  std::string e = error_of([] { EnvConfig::from_json({{"densty", 0.3}}); });
  EXPECT_NE(e.find("densty"), std::string::npos) << e;
  e = error_of([] { EnvConfig::from_json({{"density", "high"}}); });
  EXPECT_NE(e.find("density"), std::string::npos) << e;
  e = error_of([] { EnvConfig::from_json({{"max_steps", 2.5}}); });
  EXPECT_NE(e.find("max_steps"), std::string::npos) << e;
  e = error_of([] { EnvConfig::from_json({{"reward_mode", "dense"}}); });
  EXPECT_NE(e.find("dense"), std::string::npos) << e;
  e = error_of([] { EnvConfig::from_json({{"range_finder_angles", {1.0, 2.0}}}); });
  EXPECT_NE(e.find("range_finder_angles"), std::string::npos) << e;
}

// The world's settings are read by the one strict reader (core/base/settings_reader.h) and say so
// in its words, as the agent's and the run's do.
TEST(EnvConfig, ReadingIsStrictWithTheSettingsReadersMessages) {
  EXPECT_EQ(error_of([] { EnvConfig::from_json({{"densty", 0.3}}); }), "unknown config key env.densty");
  EXPECT_EQ(error_of([] { EnvConfig::from_json({{"density", true}}); }), "config key env.density must be a number, got true");
  EXPECT_EQ(error_of([] { EnvConfig::from_json({{"max_steps", 2.5}}); }), "config key env.max_steps must be a whole number, got 2.5");
  EXPECT_EQ(error_of([] { EnvConfig::from_json({{"max_steps", 1e12}}); }), "config key env.max_steps must be a whole number, got 1000000000000.0");
  EXPECT_EQ(error_of([] { EnvConfig::from_json({{"max_steps", 5000000000}}); }),
            "config key env.max_steps must be a whole number in [-2147483648, 2147483647], got 5000000000");
  EXPECT_EQ(error_of([] { EnvConfig::from_json({{"sense_boundary", 1}}); }), "config key env.sense_boundary must be true or false, got 1");
  EXPECT_EQ(error_of([] { EnvConfig::from_json({{"reward_mode", "dense"}}); }),
            "config key env.reward_mode must be \"shaped\" or \"sparse\", got \"dense\"");
  EXPECT_EQ(error_of([] { EnvConfig::from_json({{"range_finder_angles", std::vector<double>(13, 0.0)}}); }),
            "config key env.range_finder_angles must be a list of 12 numbers, got [0.0,0.0,0.0,0.0,0.0,0.0,0.0,0.0,0.0,0.0,0.0,0.0,0.0]");
  EXPECT_EQ(error_of([] { EnvConfig::from_json({{"density", 1.5}}); }), "config key env.density must be in [0, 1], got 1.5");
  EXPECT_EQ(error_of([] { EnvConfig::from_json({{"ceiling", -3.0}}); }), "config key env.ceiling must be > 0 m, got -3");
  EXPECT_EQ(error_of([] { EnvConfig::from_json(nlohmann::json::array()); }), "config key env must be a JSON object, got []");
}

TEST(EnvConfig, ImpossibleSettingsNameTheField) {
  const std::pair<const char*, nlohmann::json> cases[] = {
      {"density", 1.5},          {"ceiling", -3.0},          {"start_goal_altitude_max", 500.0},
      {"range_finder_count", 8}, {"grid_period", 100.0},     {"min_speed", 60.0},
      {"max_steps", 0},          {"area_factor", 0.0},       {"arrival_radius", 0.0}};
  for (const auto& [key, value] : cases) {
    const std::string e = error_of([&] { EnvConfig::from_json({{key, value}}); });
    EXPECT_NE(e.find(key), std::string::npos) << key << ": " << e;
  }
}

}  // namespace
}  // namespace sdnav::envs
