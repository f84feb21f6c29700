// tools/reproduce/paper_outputs: every figure kind from a small fixture folder (real missions flown by
// the baselines, filed under learned series names), pixel checks inside the images, and tables
// that carry exactly the eval JSON's numbers.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "envs/scene_io.h"
#include "envs/trajectory.h"
#include "nets/controllers/controller_registry.h"
#include "nets/policies/policy.h"
#include "nets/training/run_directory.h"
#include "tools/reproduce/paper_outputs.h"
#include "tools/reproduce/layout.h"
#include "tools/reproduce/wall_outputs.h"
#include "tools/plot/palette.h"

namespace sdnav::tools {
namespace {

namespace fs = std::filesystem;

EvalResult flown(const std::string& controller, const std::string& series, const std::string& env_name,
                 const envs::EnvConfig& env, const std::string& trajectories) {
  auto policy = nets::make_baseline_policy(controller, env);
  EvalProtocol p;
  p.scenes = 1;
  p.missions = 4;
  p.trajectories_dir = trajectories;
  p.trajectory_limit = 1;
  EvalResult r = run_missions(*policy, env, p);
  r.series = series;
  r.env_name = env_name;
  return r;
}

class FiguresFixture : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("sdnav_figures_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    for (const std::string algo : {"sddpg", "td3"})
      for (int seed = 0; seed < 2; ++seed) {
        fs::create_directories(run_dir(root_, algo, seed));
        const nets::RunDirectory run(run_dir(root_, algo, seed).string());
        run.start_episodes();
        for (int e = 1; e <= 40; ++e) {
          nets::EpisodeRecord r;
          r.episode = e;
          r.episode_return = algo == "sddpg" ? 10.0 * e : -5.0 * e + seed;
          r.steps = 10;
          r.outcome = envs::Outcome::stray;
          r.final_distance = 1;
          run.append_episode(r);
        }
      }
    for (const auto& env_name : kPaperEnvironments) {
      const auto env = envs::EnvConfig::preset(env_name);
      for (const auto& [controller, name] : std::vector<std::pair<std::string, std::string>>{
               {"apf", "sddpg_seed0"}, {"straight", "sddpg_seed1"}, {"straight", "td3_seed0"}, {"apf", "apf"}}) {
        const EvalResult r = flown(controller, series_of(name), env_name, env, trajectory_dir(root_, env_name, name).string());
        fs::create_directories(eval_path(root_, env_name, name).parent_path());
        write_eval_json(eval_path(root_, env_name, name).string(), r);
      }
    }
    // Fig. 11's task, flown by every mission as sdnav reproduce does.
    envs::EnvConfig dynamic = envs::EnvConfig::preset("ENV-I");
    dynamic.refresh_interval = kDynamicFlightRefresh;
    for (const auto& [controller, name] :
         std::vector<std::pair<std::string, std::string>>{{"apf", "sddpg_seed0"}, {"straight", "td3_seed0"}}) {
      auto policy = nets::make_baseline_policy(controller, dynamic);
      EvalProtocol p;
      p.scenes = 1;
      p.missions = kDynamicFlightMissions;
      p.trajectories_dir = trajectory_dir(root_, kDynamicFlights, name).string();
      run_missions(*policy, dynamic, p);
    }
    auto apf = nets::make_baseline_policy("apf", envs::EnvConfig::preset("ENV-I"));
    EvalProtocol p;
    p.scenes = 1;
    p.missions = 2;
    for (SweepKind k : kSweeps) {
      SweepResult s = run_sweep({apf.get()}, envs::EnvConfig::preset("ENV-I"), "ENV-I", k,
                                k == SweepKind::density ? std::vector<double>{0.2, 0.6}
                                : k == SweepKind::area  ? std::vector<double>{1, 2}
                                                        : std::vector<double>{10, 40},
                                p);
      fs::create_directories(sweep_path(root_, k, "apf").parent_path());
      write_sweep_files(sweep_path(root_, k, "apf").string(), s);
    }
    entries_ = write_paper_outputs(root_, root_ / "out");
    paper_only_walls_ = write_wall_outputs(root_, root_ / "out");  // no walls evaluation yet: nothing
    // The walls worlds, as the paper budget evaluates them: their first missions' flights kept.
    for (const auto& env_name : kWallEnvironments) {
      const auto env = envs::EnvConfig::preset(env_name);
      for (const auto& [controller, name] :
           std::vector<std::pair<std::string, std::string>>{
               {"straight", "sddpg_seed0"}, {"apf", "apf"}, {"wallfollow", "wallfollow"}}) {
        auto policy = nets::make_baseline_policy(controller, env);
        EvalProtocol walls;
        walls.scenes = 1;
        walls.missions = 3;
        walls.seed = 7;
        walls.trajectories_dir = trajectory_dir(root_, env_name, name).string();
        EvalResult r = run_missions(*policy, env, walls);
        r.series = series_of(name);
        r.env_name = env_name;
        fs::create_directories(eval_path(root_, env_name, name).parent_path());
        write_eval_json(eval_path(root_, env_name, name).string(), r);
      }
    }
    walls_ = write_wall_outputs(root_, root_ / "out");
    entries_.insert(entries_.end(), walls_.begin(), walls_.end());
    write_index(root_ / "out", entries_, "# test\n\n");
  }
  static void TearDownTestSuite() {
    if (!std::getenv("SDNAV_KEEP_TEST_FILES")) fs::remove_all(root_);
  }

  static cv::Mat image(const std::string& file) { return cv::imread((root_ / "out" / file).string(), cv::IMREAD_COLOR); }

  // Pixels within 12 of the series colour in every channel, inside the rectangle.
  static int colour_pixels(const cv::Mat& img, const std::string& series, cv::Rect inside) {
    const cv::Scalar c = plot::series_style(series).color;
    int n = 0;
    for (int y = inside.y; y < inside.y + inside.height; ++y)
      for (int x = inside.x; x < inside.x + inside.width; ++x) {
        const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
        if (std::abs(p[0] - c[0]) < 12 && std::abs(p[1] - c[1]) < 12 && std::abs(p[2] - c[2]) < 12) ++n;
      }
    return n;
  }

  static fs::path root_;
  static std::vector<IndexEntry> entries_, walls_, paper_only_walls_;
};

fs::path FiguresFixture::root_;
std::vector<IndexEntry> FiguresFixture::entries_, FiguresFixture::walls_, FiguresFixture::paper_only_walls_;

TEST_F(FiguresFixture, EveryFigureAndTableIsWrittenAndIndexed) {
  std::ifstream in(root_ / "out/README.md");
  std::stringstream index;
  index << in.rdbuf();
  for (const IndexEntry& e : entries_) {
    ASSERT_FALSE(e.file.empty()) << e.caption << " skipped: " << e.note;
    EXPECT_TRUE(fs::exists(root_ / "out" / e.file)) << e.file;
    EXPECT_NE(index.str().find("(" + e.file + ")"), std::string::npos) << e.file;
  }
  EXPECT_EQ(entries_.size(), 15u);  // 7 figures, Tables III and IV as MD + CSV, the seed table; the walls' table and figure
  EXPECT_TRUE(paper_only_walls_.empty());  // a folder without walls evaluations gets none of their outputs
  ASSERT_EQ(walls_.size(), 3u);
  EXPECT_EQ(walls_[0].file, "tables/walls.md");
  EXPECT_EQ(walls_[2].file, "figures/walls_flights.png");
}

TEST_F(FiguresFixture, FigureSizesAndSeriesColoursInsideThePlots) {
  const cv::Mat fig5 = image("figures/fig5_convergence.png");
  ASSERT_EQ(fig5.size(), cv::Size(640, 480));
  EXPECT_GT(colour_pixels(fig5, "sddpg", {80, 40, 520, 380}), 100);
  EXPECT_GT(colour_pixels(fig5, "td3", {80, 40, 520, 380}), 100);
  for (const std::string f : {"figures/fig7_metrics.png", "figures/fig9_density.png", "figures/fig10_area.png"}) {
    const cv::Mat m = image(f);
    ASSERT_EQ(m.size(), cv::Size(1280, 1030)) << f;
    EXPECT_GT(colour_pixels(m, "apf", {60, 60, 1200, 900}), 200) << f;  // bars or lines and bands
  }
  const cv::Mat fig7 = image("figures/fig7_metrics.png");
  EXPECT_GT(colour_pixels(fig7, "sddpg", {60, 60, 1200, 900}), 200);
  EXPECT_GT(colour_pixels(fig7, "td3", {60, 60, 1200, 900}), 200);
  const cv::Mat fig6 = image("figures/fig6_trajectories.png");
  ASSERT_EQ(fig6.size(), cv::Size(1280, 550));
  // The flown path on the maps (TD3 is drawn last; in this fixture it covers SDDPG's identical path).
  EXPECT_GT(colour_pixels(fig6, "td3", {60, 40, 1180, 440}), 20);
  const cv::Mat fig8 = image("figures/fig8_environments.png");
  ASSERT_EQ(fig8.size(), cv::Size(1280, 1030));
  EXPECT_GT(colour_pixels(fig8, "apf", {60, 40, 1180, 940}), 40);
  // Fig. 11: a row of four moments per algorithm that flew the dynamic task.
  const cv::Mat fig11 = image("figures/fig11_dynamic.png");
  ASSERT_EQ(fig11.size(), cv::Size(2560, 1030));
  EXPECT_GT(colour_pixels(fig11, "sddpg", {60, 40, 2440, 450}), 20);
  EXPECT_GT(colour_pixels(fig11, "td3", {60, 500, 2440, 450}), 20);
  EXPECT_EQ(colour_pixels(fig11, "td3", {60, 40, 2440, 450}), 0);
}

// The obstacle sets one recorded flight of the dynamic task met (1 + the refreshes before it ended).
size_t dynamic_sets_met(const fs::path& root, const std::string& name, int mission) {
  const fs::path dir = mission_dir(trajectory_dir(root, kDynamicFlights, name).string(), 0, mission);
  const envs::Scene scene = envs::read_scene_json((dir / "scene.json").string());
  const auto rows = envs::read_trajectory_csv((dir / "trajectory.csv").string());
  size_t sets = 0;
  for (const auto& set : scene.obstacle_sets) sets += set.from_step <= rows.back().step ? 1 : 0;
  return sets;
}

TEST_F(FiguresFixture, Fig11FliesTheFirstTaskInWhichSddpgMetThreeObstacleSets) {
  const auto entry = std::find_if(entries_.begin(), entries_.end(),
                                  [](const IndexEntry& e) { return e.file == "figures/fig11_dynamic.png"; });
  ASSERT_NE(entry, entries_.end());
  const size_t at = entry->note.find("mission ");
  ASSERT_NE(at, std::string::npos) << entry->note;
  const int chosen = std::stoi(entry->note.substr(at + 8));
  std::vector<size_t> sets;
  for (int m = 0; m < kDynamicFlightMissions; ++m) sets.push_back(dynamic_sets_met(root_, "sddpg_seed0", m));
  ASSERT_GT(*std::max_element(sets.begin(), sets.end()), 1u) << "no fixture flight lasted past a refresh";
  int expected = 0;
  for (int m = 0; m < kDynamicFlightMissions; ++m) {
    if (sets[m] > sets[expected]) expected = m;
    if (sets[expected] >= 3) break;
  }
  EXPECT_EQ(chosen, expected) << entry->note;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

TEST_F(FiguresFixture, TableThreeCarriesThePooledEvalNumbersExactly) {
  // SDDPG-NAV's ENV-II success: the missions of both of its eval files pooled.
  std::vector<EvalResult> seeds = {read_eval_json(eval_path(root_, "ENV-II", "sddpg_seed0").string()),
                                   read_eval_json(eval_path(root_, "ENV-II", "sddpg_seed1").string())};
  const EvalSummary pooled = pooled_summary(seeds);
  EXPECT_EQ(pooled.missions, 8);
  const auto csv = read_csv(root_ / "out/tables/table3.csv");
  ASSERT_GT(csv.size(), 1u);
  const auto& header = csv[0];
  const auto col = std::find(header.begin(), header.end(), "SDDPG-NAV") - header.begin();
  ASSERT_LT(col, static_cast<long>(header.size()));
  bool found = false;
  for (const auto& row : csv)
    if (row.size() > 2 && row[0] == "ENV-II" && row[1] == "Success rate") {
      found = true;
      EXPECT_DOUBLE_EQ(std::stod(row[col]), pooled.success.rate);
      EXPECT_DOUBLE_EQ(std::stod(row[col + 1]), pooled.success.ci.lo);
      EXPECT_DOUBLE_EQ(std::stod(row[col + 2]), pooled.success.ci.hi);
    }
  EXPECT_TRUE(found);
}

TEST_F(FiguresFixture, TheWallsTableHasEveryWallsWorldAndTheFigureShowsApfFailing) {
  const auto csv = read_csv(root_ / "out/tables/walls.csv");
  std::vector<std::string> worlds;
  for (const auto& row : csv)
    if (row.size() > 1 && row[1] == "Success rate") worlds.push_back(row[0]);
  EXPECT_EQ(worlds, kWallEnvironments);
  // The controllers flown in the walls worlds alone have their column there.
  std::ifstream table(root_ / "out/tables/walls.md");
  std::stringstream markdown;
  markdown << table.rdbuf();
  EXPECT_NE(markdown.str().find("Wall-follower"), std::string::npos);
  for (const auto& env : kWallEnvironments) {
    const int shown = shown_wall_mission(root_, env);
    const EvalResult apf = read_eval_json(eval_path(root_, env, "apf").string());
    int first_failure = 0;
    while (first_failure < 3 && apf.rows[first_failure].outcome == envs::Outcome::success) ++first_failure;
    EXPECT_EQ(shown, first_failure == 3 ? 0 : first_failure) << env;
  }
  const cv::Mat fig = image("figures/walls_flights.png");
  ASSERT_EQ(fig.size(), cv::Size(1280, 1030));
  EXPECT_GT(colour_pixels(fig, "apf", {60, 40, 1180, 940}), 40);
}

TEST_F(FiguresFixture, TableFourHasOneRowPerRefreshInterval) {
  const auto csv = read_csv(root_ / "out/tables/table4.csv");
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[1][0], "10");
  EXPECT_EQ(csv[2][0], "40");
  const SweepResult s = read_sweep_json(sweep_path(root_, SweepKind::refresh, "apf").string());
  EXPECT_DOUBLE_EQ(std::stod(csv[2][1]), s.entries[1].result.summary.success.rate);
}

// The best-kept models' Table III is drawn from best/eval/ alone: its numbers are the best models'
// missions, never pooled with the final models' of eval/; the validation table names the first
// best validation, as the trainer keeps it.
TEST(BestModelOutputs, TableThreeOfTheBestModelsCarriesOnlyTheirMissionsAndTheValidationTableTheFirstBest) {
  const fs::path root = fs::temp_directory_path() / ("sdnav_best_outputs_test_" + std::to_string(::getpid()));
  fs::remove_all(root);
  EXPECT_TRUE(write_best_model_outputs(root, root / "out").empty());  // nothing validated: no tables
  for (const auto& env_name : kPaperEnvironments) {
    const auto env = envs::EnvConfig::preset(env_name);
    const EvalResult best = flown("apf", "sddpg", env_name, env, "");
    const EvalResult final_model = flown("straight", "sddpg", env_name, env, "");
    fs::create_directories(eval_path(best_models_root(root), env_name, "x").parent_path());
    fs::create_directories(eval_path(root, env_name, "x").parent_path());
    write_eval_json(eval_path(best_models_root(root), env_name, "sddpg_seed0").string(), best);
    write_eval_json(eval_path(root, env_name, "sddpg_seed0").string(), final_model);
  }
  const nets::RunDirectory run((fs::create_directories(run_dir(root, "sddpg", 0)), run_dir(root, "sddpg", 0)).string());
  run.start_validation();
  for (const nets::RunDirectory::Validation& v : {nets::RunDirectory::Validation{100, 0.5, 0.5, 0},
                                                  nets::RunDirectory::Validation{200, 0.9, 0.1, 0},
                                                  nets::RunDirectory::Validation{300, 0.9, 0.1, 0},
                                                  nets::RunDirectory::Validation{400, 0.7, 0.3, 0}})
    run.append_validation(v);

  const std::vector<IndexEntry> entries = write_best_model_outputs(root, root / "out");
  ASSERT_EQ(entries.size(), 4u);  // Table III (MD, CSV), the seed table, the validation table
  EXPECT_EQ(entries[1].file, "tables/table3_best.csv");
  const EvalSummary best_ii = pooled_summary({read_eval_json(eval_path(best_models_root(root), "ENV-II", "sddpg_seed0").string())});
  const EvalSummary final_ii = pooled_summary({read_eval_json(eval_path(root, "ENV-II", "sddpg_seed0").string())});
  ASSERT_NE(best_ii.success.rate, final_ii.success.rate) << "the fixture cannot tell the two apart";
  const auto csv = read_csv(root / "out/tables/table3_best.csv");
  const auto col = std::find(csv.at(0).begin(), csv.at(0).end(), "SDDPG-NAV") - csv.at(0).begin();
  bool found = false;
  for (const auto& row : csv)
    if (row.size() > 2 && row[0] == "ENV-II" && row[1] == "Success rate") {
      found = true;
      EXPECT_DOUBLE_EQ(std::stod(row.at(col)), best_ii.success.rate);
    }
  EXPECT_TRUE(found);
  std::ifstream in(root / "out/tables/validation.md");
  std::stringstream validation;
  validation << in.rdbuf();
  EXPECT_NE(validation.str().find("| SDDPG-NAV | 1 | 90.0 | 200 [200, 200] | 70.0 |"), std::string::npos) << validation.str();
  fs::remove_all(root);
}

TEST(FiguresConversions, PathViewMarksTheOutcomeOnlyWhenTheFlightEnded) {
  std::vector<envs::TrajectoryRow> rows(3);
  rows[2].event = envs::Outcome::collision;
  EXPECT_EQ(path_view("sddpg", rows, 1).outcome, "");
  EXPECT_EQ(path_view("sddpg", rows, 1).points.size(), 2u);
  EXPECT_EQ(path_view("sddpg", rows, 2).outcome, "collision");
}

}  // namespace
}  // namespace sdnav::tools
