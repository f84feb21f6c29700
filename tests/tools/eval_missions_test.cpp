// tools/eval/missions and sweep: counts, Wilson intervals, determinism, shared tasks, JSON, files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>

#include "envs/trajectory.h"
#include "nets/controllers/controller_registry.h"
#include "nets/policies/policy.h"
#include "tools/eval/missions.h"
#include "tools/eval/sweep.h"

namespace sdnav::tools {
namespace {

namespace fs = std::filesystem;

EvalProtocol small_protocol() {
  EvalProtocol p;
  p.scenes = 2;
  p.missions = 3;
  p.seed = 77;
  return p;
}

TEST(EvalMissions, CountsAndIntervalsMatchTheRows) {
  const auto env = envs::EnvConfig::preset("ENV-I");
  auto policy = nets::make_baseline_policy("straight", env);
  const EvalResult r = run_missions(*policy, env, small_protocol());
  ASSERT_EQ(r.rows.size(), 6u);
  EXPECT_EQ(r.series, "straight");
  std::int64_t s = 0, c = 0, st = 0;
  for (const MissionRow& row : r.rows) {
    EXPECT_NE(row.outcome, envs::Outcome::none);
    EXPECT_GT(row.straight_distance, 200.0);  // the generator keeps start and goal >= 200 m apart
    s += row.outcome == envs::Outcome::success;
    c += row.outcome == envs::Outcome::collision;
    st += row.outcome == envs::Outcome::stray;
  }
  EXPECT_EQ(r.summary.missions, 6);
  EXPECT_EQ(r.summary.success.successes, s);
  EXPECT_EQ(r.summary.collision.successes, c);
  EXPECT_EQ(r.summary.stray.successes, st);
  EXPECT_EQ(s + c + st, 6);
  const Interval w = wilson_interval(s, 6);
  EXPECT_DOUBLE_EQ(r.summary.success.ci.lo, w.lo);
  EXPECT_DOUBLE_EQ(r.summary.success.ci.hi, w.hi);
}

TEST(EvalMissions, WilsonOfNoSuccessInTwoMissionsIsTheKnownValue) {
  std::vector<MissionRow> rows(2);
  rows[0].outcome = envs::Outcome::collision;
  rows[1].outcome = envs::Outcome::stray;
  const EvalSummary s = summarize_missions(rows);
  EXPECT_DOUBLE_EQ(s.success.rate, 0.0);
  EXPECT_NEAR(s.success.ci.hi, kZ95 * kZ95 / (2 + kZ95 * kZ95), 1e-12);  // 0.6576
  EXPECT_TRUE(std::isnan(s.mean_path_length));
  EXPECT_FALSE(s.path_length_ci.has_value());
}

TEST(EvalMissions, DeterministicAndEveryPolicyFliesTheSameTasks) {
  const auto env = envs::EnvConfig::preset("ENV-I");
  auto straight = nets::make_baseline_policy("straight", env);
  auto apf = nets::make_baseline_policy("apf", env);
  const EvalResult a = run_missions(*straight, env, small_protocol());
  const EvalResult b = run_missions(*straight, env, small_protocol());
  const EvalResult c = run_missions(*apf, env, small_protocol());
  for (size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_EQ(a.rows[i].path_length, b.rows[i].path_length);
    EXPECT_EQ(a.rows[i].outcome, b.rows[i].outcome);
    EXPECT_EQ(a.rows[i].straight_distance, c.rows[i].straight_distance);  // same start and goal
  }
  // Missions of one scene have different tasks.
  EXPECT_NE(a.rows[0].straight_distance, a.rows[1].straight_distance);
}

TEST(EvalMissions, JsonRoundTripKeepsRowsAndSummary) {
  const auto env = envs::EnvConfig::preset("ENV-II");
  auto policy = nets::make_baseline_policy("apf", env);
  EvalResult r = run_missions(*policy, env, small_protocol());
  r.env_name = "ENV-II";
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(j.at("missions").size(), 6u);
  EXPECT_EQ(j.at("summary").at("success").at("count").get<int>(), r.summary.success.successes);
  EXPECT_DOUBLE_EQ(j.at("summary").at("collision").at("ci95").at(1).get<double>(), r.summary.collision.ci.hi);
  const EvalResult back = eval_result_from_json(nlohmann::json::parse(j.dump()));
  EXPECT_EQ(back.env_name, "ENV-II");
  EXPECT_EQ(back.env.density, 0.8);
  ASSERT_EQ(back.rows.size(), r.rows.size());
  EXPECT_EQ(back.summary.stray.successes, r.summary.stray.successes);
  EXPECT_DOUBLE_EQ(back.summary.mean_straight_distance, r.summary.mean_straight_distance);
  nlohmann::json bad = j;
  bad["missions"][0]["outcome"] = "none";
  EXPECT_THROW(eval_result_from_json(bad), std::runtime_error);
}

// A result of an early build is refused in one line naming what marks it, not read with guesses.
TEST(EvalMissions, AResultOfAnEarlyBuildIsRefusedNamingWhatMarksIt) {
  const auto env = envs::EnvConfig::preset("ENV-I");
  auto policy = nets::make_baseline_policy("straight", env);
  const nlohmann::json j = to_json(run_missions(*policy, env, small_protocol()));
  const std::vector<std::pair<std::function<void(nlohmann::json&)>, std::string>> early = {
      {[](nlohmann::json& e) { e.erase("env_name"); }, "(no 'env_name')"},
      {[](nlohmann::json& e) { e["env"]["speed_action"] = "change"; }, "(its env holds 'speed_action')"},
      {[](nlohmann::json& e) { e["missions"][4].erase("contact"); }, "(no 'contact' in missions[4])"}};
  for (const auto& [edit, marks] : early) {
    nlohmann::json e = j;
    edit(e);
    EXPECT_THAT([&] { eval_result_from_json(e); },
                testing::ThrowsMessage<std::runtime_error>(testing::HasSubstr("a result of an early sdnav build " + marks)));
  }
}

TEST(EvalMissions, TrajectoryFilesForTheFirstMissionsOnly) {
  const fs::path dir = fs::temp_directory_path() / ("sdnav_eval_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto env = envs::EnvConfig::preset("ENV-I");
  auto policy = nets::make_baseline_policy("straight", env);
  EvalProtocol p = small_protocol();
  p.trajectories_dir = dir.string();
  p.trajectory_limit = 2;
  const EvalResult r = run_missions(*policy, env, p);
  EXPECT_TRUE(fs::exists(dir / "scene_00/mission_000/scene.json"));
  EXPECT_TRUE(fs::exists(dir / "scene_00/mission_001/trajectory.csv"));
  EXPECT_FALSE(fs::exists(dir / "scene_00/mission_002"));
  const auto rows = envs::read_trajectory_csv((dir / "scene_00/mission_001/trajectory.csv").string());
  EXPECT_EQ(static_cast<int>(rows.size()), r.rows[1].steps + 1);
  EXPECT_EQ(rows.back().event, r.rows[1].outcome);
  fs::remove_all(dir);
}

TEST(EvalSweep, OneEntryPerPolicyAndValueWithTheSettingApplied) {
  const auto env = envs::EnvConfig::preset("ENV-I");
  auto policy = nets::make_baseline_policy("straight", env);
  EvalProtocol p;
  p.scenes = 1;
  p.missions = 2;
  const SweepResult s = run_sweep({policy.get()}, env, "ENV-I", SweepKind::refresh, {10, 50}, p);
  ASSERT_EQ(s.entries.size(), 2u);
  EXPECT_EQ(s.entries[1].result.env.refresh_interval, 50);
  EXPECT_EQ(s.entries[0].result.rows.size(), 2u);
  const SweepResult back = sweep_from_json(nlohmann::json::parse(to_json(s).dump()));
  EXPECT_EQ(back.kind, SweepKind::refresh);
  EXPECT_EQ(back.entries[1].x, 50);
  const std::string csv = sweep_csv(s);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_THROW(apply_sweep_value(env, SweepKind::refresh, 2.5), std::runtime_error);
  EXPECT_THROW(sweep_kind_from_string("speed"), std::runtime_error);
}

}  // namespace
}  // namespace sdnav::tools
