// The one CSV reader (core/base/csv.h): fields, line numbers, blank lines, numbers.
#include "core/base/csv.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sdnav::base {
namespace {

using Fields = std::vector<std::string>;

TEST(Csv, SplitsAtEveryDelimiterAndKeepsEmptyFields) {
  EXPECT_EQ(split_fields("a,,b,"), (Fields{"a", "", "b", ""}));
  EXPECT_EQ(split_fields(""), (Fields{""}));
  EXPECT_EQ(split_fields(" a , b "), (Fields{" a ", " b "}));  // no trimming: a caller that wants it trims
  EXPECT_EQ(split_fields("x\ty\tz", '\t'), (Fields{"x", "y", "z"}));
  EXPECT_EQ(split_fields("1,2\r"), (Fields{"1", "2"}));  // a Windows line end is not part of the field
}

TEST(Csv, NumbersTheLinesOfTheTextAndLeavesOutBlankOnes) {
  const std::vector<CsvLine> lines = csv_lines("h1,h2\n\n1,2\n  \t\r\n3,4");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].number, 1);
  EXPECT_EQ(lines[0].fields, (Fields{"h1", "h2"}));
  EXPECT_EQ(lines[1].number, 3);
  EXPECT_EQ(lines[2].number, 5);  // the last line needs no newline
  EXPECT_EQ(lines[2].fields, (Fields{"3", "4"}));
  EXPECT_TRUE(csv_lines("").empty());
  EXPECT_TRUE(csv_lines("\n\n").empty());
}

TEST(Csv, ANumberFieldIsTheWholeFieldAndWithinADoublesRange) {
  EXPECT_EQ(number_field("1e3"), 1000.0);
  EXPECT_EQ(number_field("-0.5"), -0.5);
  EXPECT_TRUE(std::isinf(*number_field("inf")));
  for (const char* bad : {"", " 1", "1 ", "1e3x", "abc", "1e999", "1e-400", "--1"})
    EXPECT_FALSE(number_field(bad).has_value()) << "'" << bad << "'";
}

}  // namespace
}  // namespace sdnav::base
