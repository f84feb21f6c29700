// sdnav reproduce --budget tiny: every file of the index exists, and a re-run skips finished work.
// Ctrl-C (SIGINT to reproduce alone) stops its training children cleanly: each writes a checkpoint,
// reproduce exits 130.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "nets/agent/recipe.h"
#include "nets/training/run_config.h"
#include "nets/training/run_directory.h"

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int csv_rows(const fs::path& csv) {
  const std::string text = read(csv);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n')) - 1;  // the header
}

TEST(ReproduceTiny, WritesEveryIndexedFileAndSkipsFinishedWorkOnRerun) {
  const fs::path dir = fs::temp_directory_path() / ("sdnav_reproduce_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string cmd = std::string(SDNAV_BINARY) + " reproduce --budget tiny --quiet --out " + dir.string() + " > " +
                          (dir.string() + ".stdout") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(dir.string() + ".stdout");
  EXPECT_NE(read(dir.string() + ".stdout").find((dir / "README.md").string()), std::string::npos);  // prints the index
  const std::string index = read(dir / "README.md");
  EXPECT_EQ(index.find("not drawn"), std::string::npos) << index;
  const std::regex link(R"(\]\(([^)]+)\))");
  int links = 0;
  for (auto it = std::sregex_iterator(index.begin(), index.end(), link); it != std::sregex_iterator(); ++it, ++links)
    EXPECT_TRUE(fs::exists(dir / (*it)[1].str())) << (*it)[1].str();
  EXPECT_EQ(links, 16);  // 7 figures, Tables III/IV (MD + CSV), seed table; the best-kept models' Table III, seeds, validation
  for (const char* f : {"fig5_convergence", "fig6_trajectories", "fig7_metrics", "fig8_environments", "fig9_density",
                        "fig10_area", "fig11_dynamic"})
    EXPECT_TRUE(fs::exists(dir / "figures" / (std::string(f) + ".png"))) << f;
  EXPECT_TRUE(fs::exists(dir / "runs/td3/seed_1/model.safetensors"));
  // tiny validates once, at its last episode: every run keeps a best model, flown in ENV-I..IV
  EXPECT_TRUE(fs::exists(dir / "runs/td3/seed_1/best.safetensors"));
  EXPECT_EQ(csv_rows(dir / "runs/sddpg/seed_0/validation.csv"), 1);
  EXPECT_TRUE(fs::exists(dir / "best/eval/ENV-IV/sddpg_seed1.json"));
  EXPECT_FALSE(fs::exists(dir / "best/eval/WALLS-SPARSE"));
  EXPECT_TRUE(fs::exists(dir / "sweeps/area/apf.csv"));

  EXPECT_FALSE(fs::exists(dir / "eval/WALLS-SPARSE"));  // tiny flies no walls world
  EXPECT_FALSE(fs::exists(dir / "tables/walls.md"));

  // A model trained in a walls world with a local map, as --walls-models takes one.
  const fs::path models = dir.string() + "_walls_models";
  fs::create_directories(models);
  sdnav::nets::RunConfig walls = sdnav::nets::RunConfig::defaults("sddpg");
  walls.env_preset = "WALLS-SPARSE";
  walls.env = sdnav::nets::recipe_training_world(walls.recipe, "WALLS-SPARSE");
  walls.agent.actor_memory = "local_map";
  std::ofstream(models / "config.json") << walls.to_json().dump();
  const std::string train = std::string(SDNAV_BINARY) + " train --config " + (models / "config.json").string() +
                            " --episodes 2 --quiet --out " + (models / "run").string() + " > " + dir.string() + ".stdout 2>&1";
  ASSERT_EQ(std::system(train.c_str()), 0) << read(dir.string() + ".stdout");
  fs::rename(models / "run/model.safetensors", models / "sddpg-WALLS-SPARSE-seed0.safetensors");
  fs::remove_all(models / "run");
  fs::remove(models / "config.json");

  const auto trained = fs::last_write_time(dir / "runs/sddpg/seed_0/episodes.csv");
  const auto evaluated = fs::last_write_time(dir / "eval/ENV-III/ddpg_seed1.json");
  fs::remove(dir / "eval/ENV-II/straight.json");  // one missing result: only it is redone
  const std::string again = std::string(SDNAV_BINARY) + " reproduce --budget tiny --out " + dir.string() +
                            " --walls-models " + models.string() + " > " + (dir.string() + ".stdout") + " 2>&1";
  ASSERT_EQ(std::system(again.c_str()), 0) << read(dir.string() + ".stdout");
  // The walls model flies the walls worlds alone, under its memory's series, into their table.
  for (const char* env : {"WALLS-SPARSE", "WALLS-DENSE", "WALLS-DYNAMIC"}) {
    std::vector<std::string> flown;
    for (const auto& f : fs::directory_iterator(dir / "eval" / env)) flown.push_back(f.path().filename().string());
    EXPECT_EQ(flown, std::vector<std::string>{"sddpg-WALLS-SPARSE-seed0.json"}) << env;
  }
  EXPECT_FALSE(fs::exists(dir / "eval/ENV-I/sddpg-WALLS-SPARSE-seed0.json"));
  EXPECT_NE(read(dir / "eval/WALLS-DENSE/sddpg-WALLS-SPARSE-seed0.json").find("\"series\": \"sddpg+local_map\""),
            std::string::npos);
  EXPECT_NE(read(dir / "tables/walls.md").find("SDDPG-NAV + local map"), std::string::npos) << read(dir / "tables/walls.md");
  fs::remove_all(models);
  const std::string none = std::string(SDNAV_BINARY) + " reproduce --budget tiny --out " + dir.string() +
                           " --walls-models " + models.string() + " > " + (dir.string() + ".stdout") + " 2>&1";
  const int refused = std::system(none.c_str());
  ASSERT_TRUE(WIFEXITED(refused));
  EXPECT_EQ(WEXITSTATUS(refused), 2) << read(dir.string() + ".stdout");
  EXPECT_NE(read(dir.string() + ".stdout").find("--walls-models " + models.string()), std::string::npos);
  EXPECT_NE(read(dir.string() + ".stdout").find("train      nothing left to do"), std::string::npos);
  EXPECT_EQ(fs::last_write_time(dir / "runs/sddpg/seed_0/episodes.csv"), trained);
  EXPECT_EQ(fs::last_write_time(dir / "eval/ENV-III/ddpg_seed1.json"), evaluated);
  EXPECT_TRUE(fs::exists(dir / "eval/ENV-II/straight.json"));
  fs::remove_all(dir);
  fs::remove(dir.string() + ".stdout");
}

TEST(ReproduceRecipe, TrainsUnderTheNamedRecipeAndRefusesToMixRecipesInOneFolder) {
  const fs::path dir = fs::temp_directory_path() / ("sdnav_reproduce_recipe_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string log = dir.string() + ".stdout";
  const std::string paper = std::string(SDNAV_BINARY) + " reproduce --budget tiny --recipe paper --quiet --jobs 1 --out " +
                            dir.string() + " > " + log + " 2>&1";
  ASSERT_EQ(std::system(paper.c_str()), 0) << read(log);
  for (const char* algo : {"sddpg", "ddpg", "td3"})
    EXPECT_NE(read(dir / "runs" / algo / "seed_1/config.json").find("\"recipe\": \"paper\""), std::string::npos) << algo;
  EXPECT_NE(read(dir / "README.md").find("recipe: paper"), std::string::npos);
  const auto trained = fs::last_write_time(dir / "runs/sddpg/seed_0/episodes.csv");
  const std::string other = std::string(SDNAV_BINARY) + " reproduce --budget tiny --recipe sdnav-2 --quiet --out " +
                            dir.string() + " > " + log + " 2>&1";
  const int status = std::system(other.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << read(log);
  EXPECT_NE(read(log).find("holds recipe paper's runs"), std::string::npos) << read(log);
  EXPECT_EQ(fs::last_write_time(dir / "runs/sddpg/seed_0/episodes.csv"), trained);  // nothing was touched
  fs::remove_all(dir);
  fs::remove(log);
}

TEST(ReproduceInterrupt, SigintStopsTrainingChildrenWithCheckpointsAndExits130) {
  const fs::path dir = fs::temp_directory_path() / ("sdnav_reproduce_int_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string out = (dir / "out").string(), log = (dir / "stderr").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDERR_FILENO);
    ::dup2(fd, STDOUT_FILENO);
    // quick: training takes minutes, so the signal surely lands mid-run
    ::execl(SDNAV_BINARY, SDNAV_BINARY, "reproduce", "--budget", "quick", "--jobs", "2", "--out", out.c_str(), nullptr);
    ::_exit(127);
  }
  // Wait until both children have finished an episode: before that a child may still be loading
  // (exec to its signal handler), and a signal then ends it with nothing to checkpoint. Under a
  // loaded CI machine the second child can lag the first by more than a second.
  const fs::path first = dir / "out/runs/sddpg/seed_0/episodes.csv";
  const fs::path second = dir / "out/runs/ddpg/seed_0/episodes.csv";
  const auto both_running = [&] {
    return fs::exists(first) && csv_rows(first) >= 2 && fs::exists(second) && csv_rows(second) >= 1;
  };
  for (int i = 0; i < 12000 && !both_running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(both_running()) << read(log);
  ::kill(pid, SIGINT);  // reproduce only, not its process group: it must pass the signal on
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << read(log);
  EXPECT_EQ(WEXITSTATUS(status), 130) << read(log);
  EXPECT_NE(read(log).find("sdnav: stopped by SIGINT during train"), std::string::npos) << read(log);
  int stopped = 0;
  for (const std::string algo : {"sddpg", "ddpg"}) {  // the two jobs running with --jobs 2
    const fs::path run_dir = dir / "out/runs" / algo / "seed_0";
    const std::string child_log = read(dir / "out/logs" / ("train_" + algo + "_seed0.log"));
    if (child_log.find("stopped by SIGINT after episode") == std::string::npos) continue;
    ++stopped;
    const std::string checkpoint = sdnav::nets::RunDirectory(run_dir.string()).checkpoint_path(csv_rows(run_dir / "episodes.csv"));
    EXPECT_TRUE(fs::exists(checkpoint)) << algo << ": " << checkpoint;
  }
  EXPECT_EQ(stopped, 2) << "both running training children stop with a checkpoint";
  fs::remove_all(dir);
}

}  // namespace
