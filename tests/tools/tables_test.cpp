// The paper's comparison tables (tools/tables/tables.h): cell formats, the Table III and IV
// layouts in Markdown and CSV, and Table III/IV built from metric points.
#include "tools/tables/tables.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/tools/metric_fixtures.h"

namespace sdnav::tools::tables {
namespace {

ComparisonTable table_three() {
  ComparisonTable t;
  t.algorithms = {"sddpg", "ddpg"};
  t.blocks.push_back({"ENV-II",
                      {{"Success rate", CellFormat::kPercent, Better::kHigher,
                        {{0.936, Interval{0.881, 0.967}}, {0.358, Interval{0.3, 0.42}}}},
                       {"Path length (m)", CellFormat::kPlain, Better::kLower, {{1176.11, std::nullopt}, {1217.89, std::nullopt}}}}});
  t.blocks.push_back({"ENV-III",
                      {{"Success rate", CellFormat::kPercent, Better::kHigher, {{0.893, std::nullopt}, {TableCell{}}}},
                       {"Path length (m)", CellFormat::kPlain, Better::kLower, {{2387.69, std::nullopt}, {2425.31, std::nullopt}}}}});
  return t;
}

TEST(Tables, CellFormats) {
  EXPECT_EQ(format_cell({0.936, Interval{0.881, 0.967}}, CellFormat::kPercent, 1), "93.6 % [88.1, 96.7]");
  EXPECT_EQ(format_cell({1176.11, std::nullopt}, CellFormat::kPlain, 2), "1176.11");
  EXPECT_EQ(format_cell(TableCell{}, CellFormat::kPercent, 1), "n/a");
}

TEST(Tables, TableThreeMarkdownLayout) {
  EXPECT_EQ(markdown_metric_rows(table_three()),
            "| Environment | Performance | SDDPG-NAV | DDPG |\n"
            "| --- | --- | --- | --- |\n"
            "| ENV-II | Success rate | **93.6 %** [88.1, 96.7] | 35.8 % [30.0, 42.0] |\n"
            "|  | Path length (m) | **1176.1** | 1217.9 |\n"
            "| ENV-III | Success rate | **89.3 %** | n/a |\n"
            "|  | Path length (m) | **2387.7** | 2425.3 |\n");
}

// A path length from a single success has no interval and must not win the bold over measured ones.
TEST(Tables, ACellWithoutItsIntervalDoesNotWinTheBold) {
  ComparisonTable t;
  t.algorithms = {"sddpg", "ddpg"};
  t.blocks.push_back({"ENV-I",
                      {{"Path length (m)", CellFormat::kPlain, Better::kLower,
                        {{2712.0, Interval{2217.6, 3247.1}}, {246.3, std::nullopt}}}}});
  EXPECT_EQ(markdown_metric_rows(t),
            "| Environment | Performance | SDDPG-NAV | DDPG |\n"
            "| --- | --- | --- | --- |\n"
            "| ENV-I | Path length (m) | **2712.0** [2217.6, 3247.1] | 246.3 |\n");
}

TEST(Tables, CsvCarriesTheNumbersExactly) {
  const std::string csv = csv_metric_rows(table_three());
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "Environment,Performance,SDDPG-NAV,SDDPG-NAV lo,SDDPG-NAV hi,DDPG,DDPG lo,DDPG hi");
  EXPECT_NE(csv.find("ENV-II,Success rate,0.936,0.881,0.967,0.358,0.3,0.42\n"), std::string::npos);
  EXPECT_NE(csv.find("ENV-III,Success rate,0.893,,,,,\n"), std::string::npos);
}

TEST(Tables, TableFourLayoutHasOneRowPerBlock) {
  ComparisonTable t;
  t.block_header = "Refresh interval";
  t.algorithms = {"sddpg", "td3"};
  for (int f : {50, 10}) {
    t.blocks.push_back({std::to_string(f),
                        {{"Success rate", CellFormat::kPercent, Better::kHigher, {{f / 100.0 + 0.4, std::nullopt}, {f / 100.0, std::nullopt}}},
                         {"Stray rate", CellFormat::kPercent, Better::kLower, {{0.0, std::nullopt}, {0.0, std::nullopt}}}}});
  }
  EXPECT_EQ(markdown_metric_columns(t),
            "| Refresh interval | Success rate: SDDPG-NAV | Success rate: TD3 | Stray rate: SDDPG-NAV | Stray rate: TD3 |\n"
            "| --- | --- | --- | --- | --- |\n"
            "| 50 | **90.0 %** | 50.0 % | **0.0 %** | **0.0 %** |\n"
            "| 10 | **50.0 %** | 10.0 % | **0.0 %** | **0.0 %** |\n");
  EXPECT_NE(csv_metric_columns(t).find("\n10,0.5,,,0.1,,,0,,,0,,\n"), std::string::npos);
  t.blocks[1].metrics.pop_back();
  EXPECT_THROW(markdown_metric_columns(t), std::runtime_error);
}

TEST(Tables, RejectsARowWithTheWrongCellCount) {
  ComparisonTable t = table_three();
  t.blocks[0].metrics[0].cells.pop_back();
  EXPECT_THROW(markdown_metric_rows(t), std::runtime_error);
  EXPECT_THROW(csv_metric_rows(t), std::runtime_error);
}

using testing_metrics::point;
using testing_metrics::two_algorithms;

TEST(Tables, MetricTableCarriesTheEvaluationNumbers) {
  const ComparisonTable t = metric_table("Environment", {"ENV-II", "ENV-III"}, two_algorithms());
  ASSERT_EQ(t.blocks.size(), 2u);
  ASSERT_EQ(t.blocks[0].metrics.size(), 4u);
  EXPECT_EQ(t.blocks[0].metrics[0].cells[0].value, 0.936);
  EXPECT_EQ(t.blocks[0].metrics[0].cells[0].interval->lo, wilson_interval(936, 1000).lo);
  EXPECT_EQ(t.blocks[1].metrics[2].cells[1].value, 0.1);
  const std::string md = markdown_metric_rows(t);
  EXPECT_NE(md.find("| ENV-II | Success rate | **93.6 %** [91.9, 95.0] | 35.8 % [32.9, 38.8] |"), std::string::npos) << md;
  EXPECT_NE(md.find("|  | Path length (m) | **2387.7** | n/a |"), std::string::npos) << md;
  EXPECT_NE(csv_metric_rows(t).find("ENV-II,Collision rate,0.058,"), std::string::npos);
  EXPECT_THROW(metric_table("Environment", {"ENV-II"}, two_algorithms()), std::runtime_error);
}

}  // namespace
}  // namespace sdnav::tools::tables
