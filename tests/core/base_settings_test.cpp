// The settings visitors (core/base/settings.h), the ranges' words (core/base/setting_range.h) and
// the one list of random streams (core/base/random_streams.h).
#include "core/base/settings.h"

#include <gtest/gtest.h>

#include <array>
#include <set>
#include <vector>

#include "core/base/random_streams.h"

namespace sdnav::base {
namespace {

enum class Shape { round, square };
constexpr NameTable<Shape, 2> kShapeNames{{{"round", Shape::round}, {"square", Shape::square}}};

struct Example {
  double size = 1.5;
  int count = 3;
  std::vector<double> angles{0.5, 1.0};
  Shape shape = Shape::round;
  bool flag = false;
  struct Inner {
    double rate = 0.25;
  } inner;
};

template <class Config, class V>
void visit_settings(Config& c, V& v) {
  v("size", c.size, SettingRange::above(0).in_units("m"));
  v("count", c.count, SettingRange::at_least(1));
  v("angles", c.angles, SettingRange::finite());
  v("shape", c.shape, kShapeNames);
  v("flag", c.flag);
  v.section("inner", [&](auto& s) { s("rate", c.inner.rate, SettingRange::closed(0, 1)); });
}

std::string range_error(const Example& e) {
  try {
    SettingsRangeCheck check("example");
    visit_settings(e, check);
  } catch (const std::exception& error) {
    return error.what();
  }
  return "";
}

std::string load_error(const nlohmann::json& j) {
  try {
    Example e;
    SettingsLoader loader(j, "example");
    visit_settings(e, loader);
    loader.finish();
  } catch (const std::exception& error) {
    return error.what();
  }
  return "";
}

TEST(SettingRange, SaysItsRuleInOneWording) {
  EXPECT_EQ(SettingRange::closed(0, 1).text(), "in [0, 1]");
  EXPECT_EQ(SettingRange::left_open(0, 100).text(), "in (0, 100]");
  EXPECT_EQ(SettingRange::above(0).in_units("m/step").text(), "> 0 m/step");
  EXPECT_EQ(SettingRange::at_least(0).whole_numbers().noting("0 = static").text(), "a whole number >= 0 (0 = static)");
  EXPECT_EQ(SettingRange::exactly(12).noting("fixed").text(), "12 (fixed)");
  EXPECT_EQ(SettingRange::finite().text(), "finite");
  EXPECT_EQ(SettingRange::closed(0, 3.14159).spelled("in [0, pi] rad").text(), "in [0, pi] rad");
  EXPECT_FALSE(SettingRange::finite().contains(std::nan("")));
  EXPECT_FALSE(SettingRange::at_least(1).whole_numbers().contains(1.5));
}

TEST(SettingsVisitors, WriteReadAndCheckTheSameKeys) {
  Example e;
  e.size = 2.0;
  e.shape = Shape::square;
  SettingsWriter writer;
  visit_settings(e, writer);
  const nlohmann::json j = writer.take();
  EXPECT_EQ(j.dump(), R"({"angles":[0.5,1.0],"count":3,"flag":false,"inner":{"rate":0.25},"shape":"square","size":2.0})");
  Example back;
  SettingsLoader loader(j, "example");
  visit_settings(back, loader);
  loader.finish();
  EXPECT_EQ(back.size, 2.0);
  EXPECT_EQ(back.shape, Shape::square);
  EXPECT_EQ(range_error(back), "");
}

TEST(SettingsVisitors, RefuseInTheOneFormatNamingTheDottedKey) {
  Example e;
  e.size = -3;
  EXPECT_EQ(range_error(e), "config key example.size must be > 0 m, got -3");
  e = {};
  e.count = 0;
  EXPECT_EQ(range_error(e), "config key example.count must be >= 1, got 0");
  e = {};
  e.angles = {0.1, std::nan("")};
  EXPECT_EQ(range_error(e), "config key example.angles must be finite, got nan");
  e = {};
  e.inner.rate = 1.0000000000000002;  // the value as it reads back, not rounded to six digits ("1")
  EXPECT_EQ(range_error(e), "config key example.inner.rate must be in [0, 1], got 1.0000000000000002");
  e.inner.rate = 1e6 + 0.5;
  EXPECT_EQ(range_error(e), "config key example.inner.rate must be in [0, 1], got 1000000.5");

  EXPECT_EQ(load_error({{"shape", "oval"}}), "config key example.shape must be \"round\" or \"square\", got \"oval\"");
  EXPECT_EQ(load_error({{"count", 2.5}}), "config key example.count must be a whole number, got 2.5");
  EXPECT_EQ(load_error({{"inner", {{"rat", 1}}}}), "unknown config key example.inner.rat");
  EXPECT_EQ(load_error({{"sizes", 1}}), "unknown config key example.sizes");
}

TEST(RandomStreams, NoTwoShareAKeyAndTheItemSeedsAreThePublishedOnes) {
  std::set<std::uint64_t> keys;
  for (const RandomStream& s : kRandomStreams) EXPECT_TRUE(keys.insert(s.key).second) << s.name;
  EXPECT_EQ(stream_seed(7, kReplayStream), 7 ^ 0xd6e8feb86659fd93ULL);
  // Evaluations of every earlier version drew their scenes and tasks from these seeds.
  EXPECT_EQ(item_seed(1000, kSceneStream, 0), 0xc5fe6a1c2fc9b651ULL);
  EXPECT_EQ(item_seed(1000, kTaskStream, 1000003ULL * 3 + 7), 0xf648b7f706dc3bf0ULL);
  EXPECT_EQ(item_seed(7, kHelperStream, 5), 0x853655ec9b47256aULL);
}

}  // namespace
}  // namespace sdnav::base
