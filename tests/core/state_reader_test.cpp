// The one reader of saved training state's entries (core/state_reader.h): exact values back, and
// every malformed entry refused with its full key.
#include "core/state_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "core/base/number_text.h"

namespace sdnav::core {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TensorFile state_with(const std::string& key, const std::string& value) {
  TensorFile f;
  f.metadata[key] = value;
  return f;
}

template <class T>
void expect_refused(const std::string& text, const std::string& message) {
  const TensorFile f = state_with("agent.updates", text);
  EXPECT_THAT([&] { StateReader(f, "agent.").get<T>("updates"); }, ThrowsMessage<std::runtime_error>(HasSubstr(message)))
      << text;
}

TEST(StateReader, ReadsBackWhatTheWritersWrite) {
  TensorFile f;
  f.metadata["agent.updates"] = std::to_string(int64_t{9'007'199'254'740'993});
  f.metadata["agent.epsilon"] = nlohmann::json(0.1).dump();
  f.metadata["agent.ou"] = nlohmann::json(std::vector<double>{1e-300, -0.25, 3.0}).dump();
  f.metadata["wall_seconds"] = base::json_text(12345.678901234567);
  f.metadata["episodes_done"] = "2000";
  const StateReader agent(f, "agent.");
  EXPECT_EQ(agent.get<int64_t>("updates"), 9'007'199'254'740'993);
  EXPECT_EQ(agent.get<double>("epsilon"), 0.1);
  EXPECT_EQ(agent.get<std::vector<double>>("ou"), (std::vector<double>{1e-300, -0.25, 3.0}));
  EXPECT_EQ(StateReader(f).get<double>("wall_seconds"), 12345.678901234567);
  EXPECT_EQ(StateReader(f).get<int>("episodes_done"), 2000);
  EXPECT_EQ(StateReader(f).under("agent.").get<int64_t>("updates"), 9'007'199'254'740'993);
}

TEST(StateReader, CountsAreWholeNonNegativeNumbersOfTheirType) {
  const std::string rule = "checkpoint entry 'agent.updates' must be a whole number in [0, 9223372036854775807], got ";
  for (const char* text : {"", "12x", " 12", "-1", "1.5", "1e3", "0x10", "9223372036854775808"})
    expect_refused<int64_t>(text, rule + "'" + text + "'");
  expect_refused<int>("2147483648", "must be a whole number in [0, 2147483647], got '2147483648'");
  const std::string long_text(100, '7');
  expect_refused<int64_t>(long_text, "got '" + long_text.substr(0, 40) + "...'");
}

TEST(StateReader, NumbersAndListsAreFiniteJson) {
  for (const char* text : {"nan", "null", "\"0.1\"", "1e999", "0.1 0.2", "[0.1]"})
    expect_refused<double>(text, "checkpoint entry 'agent.updates' must be a finite number, got '");
  for (const char* text : {"0.1", "[0.1, null]", "[0.1,]", "{\"a\": 1}", "[[1]]"})
    expect_refused<std::vector<double>>(text, "must be a JSON list of finite numbers, got '");
  TensorFile f = state_with("config", R"({"a": 1, "a": 2})");
  EXPECT_THAT([&] { StateReader(f).json("config"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("checkpoint entry 'config' must be JSON (key \"a\" appears twice")));
}

TEST(StateReader, AMissingEntryIsNamed) {
  const TensorFile f;
  EXPECT_THAT([&] { StateReader(f, "replay.").get<int64_t>("size"); },
              ThrowsMessage<FormatError>(HasSubstr("missing metadata key 'replay.size'")));
}

}  // namespace
}  // namespace sdnav::core
