// The project's one strict JSON reader (core/base/json_file.h): the document nlohmann's own parser
// builds, with what that parser takes silently refused, in time linear in the text.
#include "core/base/json_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ctime>
#include <string>

namespace sdnav::base {
namespace {

using ::testing::HasSubstr;

JsonError::Rule rule_of(std::string_view text, const JsonLimits& limits = {}) {
  try {
    parse_json_strict(text, limits);
  } catch (const JsonError& e) {
    return e.rule();
  }
  ADD_FAILURE() << "accepted: " << text;
  return JsonError::Rule::syntax;
}

TEST(StrictJson, BuildsTheDocumentNlohmannBuilds) {
  const std::string text = R"({"b": [1, -2, 3.5, "x", true, null, {"c": {}}, []], "a": {"d": [[]], "e": 18446744073709551615}})";
  const nlohmann::json strict = parse_json_strict(text);
  EXPECT_EQ(strict, nlohmann::json::parse(text));
  EXPECT_EQ(strict.dump(), nlohmann::json::parse(text).dump());
  EXPECT_TRUE(strict["a"]["e"].is_number_unsigned());
  EXPECT_EQ(parse_json_strict("7"), 7);
  EXPECT_EQ(parse_json_strict(R"("only a string")"), "only a string");
}

TEST(StrictJson, RefusesADuplicateKeyNamingItsPath) {
  try {
    parse_json_strict(R"({"env": {"density": 0.3, "list": [{"x": 1}], "density": 0.9}})");
    FAIL() << "accepted a duplicate key";
  } catch (const JsonError& e) {
    EXPECT_EQ(e.rule(), JsonError::Rule::duplicate_key);
    EXPECT_EQ(e.key(), "density");
    EXPECT_STREQ(e.what(), "key \"env.density\" appears twice in one object");
  }
  // Equal keys in different objects are no duplicate.
  EXPECT_NO_THROW(parse_json_strict(R"({"a": {"k": 1}, "b": {"k": 2}, "k": [{"k": 3}, {"k": 4}]})"));
}

TEST(StrictJson, BoundsDepthValuesAndSize) {
  EXPECT_EQ(rule_of("[[[1]]]", {.max_depth = 2}), JsonError::Rule::too_deep);
  EXPECT_NO_THROW(parse_json_strict("[[1]]", {.max_depth = 2}));
  EXPECT_EQ(rule_of("[1, 2, 3]", {.max_values = 3}), JsonError::Rule::too_many_values);  // the list counts too
  EXPECT_NO_THROW(parse_json_strict("[1, 2]", {.max_values = 3}));
  EXPECT_EQ(rule_of("[1,    2]", {.max_bytes = 8}), JsonError::Rule::too_large);
  EXPECT_THAT([] { parse_json_strict(std::string(100000, '[')); },
              ::testing::ThrowsMessage<JsonError>(HasSubstr("nests deeper than 16 levels")));
}

TEST(StrictJson, RefusesWhatIsNotOneJsonDocument) {
  for (const char* text : {"", "{", "{\"a\": 1,}", "[1] [2]", "{'a': 1}", "nan", "[1, 2", "\"\xff\""})
    EXPECT_EQ(rule_of(text), JsonError::Rule::syntax) << text;
}

// nlohmann's parse callback walks the parent object at every closing brace, which made a model
// header of 80,000 tensor entries (5 MB) take over a minute. This reader is linear: the same
// header is read in well under a second of CPU time (a generous ceiling; about 0.3 s on a loaded
// 2-vCPU machine).
TEST(StrictJson, AFiveMegabyteObjectOfEightyThousandEntriesIsReadInWellUnderASecond) {
  std::string text = "{";
  for (int i = 0; i < 80000; ++i) {  // appended piece by piece: GCC 12 warns falsely on a + chain here
    text.append(i ? "," : "").append("\"tensor.").append(std::to_string(i));
    text.append(R"(":{"dtype":"F32","shape":[1],"data_offsets":[)").append(std::to_string(4 * i)).append(",");
    text.append(std::to_string(4 * i + 4)).append("]}");
  }
  text += "}";
  ASSERT_GT(text.size(), 5'000'000u);
  const std::clock_t start = std::clock();  // CPU time: what other work on the machine takes does not count
  const nlohmann::json j = parse_json_strict(text);
  const double seconds = double(std::clock() - start) / CLOCKS_PER_SEC;
  EXPECT_EQ(j.size(), 80000u);
  EXPECT_EQ(j["tensor.79999"]["data_offsets"][1], 320000);
  EXPECT_LT(seconds, 1.0);
}

}  // namespace
}  // namespace sdnav::base
