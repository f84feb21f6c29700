// sdnav reproduce --budget tiny: every file of the index exists, and a re-run skips finished work.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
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
  EXPECT_EQ(links, 12);  // 7 figures, Tables III/IV (MD + CSV), seed table
  for (const char* f : {"fig5_convergence", "fig6_trajectories", "fig7_metrics", "fig8_environments", "fig9_density",
                        "fig10_area", "fig11_dynamic"})
    EXPECT_TRUE(fs::exists(dir / "figures" / (std::string(f) + ".png"))) << f;
  EXPECT_TRUE(fs::exists(dir / "runs/td3/seed_1/model.safetensors"));
  EXPECT_TRUE(fs::exists(dir / "sweeps/area/apf.csv"));

  const auto trained = fs::last_write_time(dir / "runs/sddpg/seed_0/episodes.csv");
  const auto evaluated = fs::last_write_time(dir / "eval/ENV-III/ddpg_seed1.json");
  fs::remove(dir / "eval/ENV-II/straight.json");  // one missing result: only it is redone
  const std::string again = std::string(SDNAV_BINARY) + " reproduce --budget tiny --out " + dir.string() + " > " +
                            (dir.string() + ".stdout") + " 2>&1";
  ASSERT_EQ(std::system(again.c_str()), 0) << read(dir.string() + ".stdout");
  EXPECT_NE(read(dir.string() + ".stdout").find("train      nothing left to do"), std::string::npos);
  EXPECT_EQ(fs::last_write_time(dir / "runs/sddpg/seed_0/episodes.csv"), trained);
  EXPECT_EQ(fs::last_write_time(dir / "eval/ENV-III/ddpg_seed1.json"), evaluated);
  EXPECT_TRUE(fs::exists(dir / "eval/ENV-II/straight.json"));
  fs::remove_all(dir);
  fs::remove(dir.string() + ".stdout");
}

}  // namespace
