// core/base/record_table.h: a table's rows read back by the header's names, whatever their order;
// a column an older file may lack keeps its default; every other problem is one line naming the
// file, the line and the column.
#include "core/base/record_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace sdnav::base {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

struct Row {
  int step = 0;
  double value = 0;
  double added_later = -1;
};

RecordTable<Row> table() {
  Column<Row> later = number_column("added_later", &Row::added_later);
  later.may_be_absent = true;
  return RecordTable<Row>({whole_column("step", &Row::step), number_column("value", &Row::value), later});
}

std::vector<Row> read(const std::string& text) { return table().read_rows(csv_lines(text), "f.csv"); }

TEST(RecordTable, WritesItsHeaderAndRowsAndReadsThemBackExactly) {
  const std::vector<Row> rows = {{1, 0.1, 2.5}, {2, 1e-300, -0.0}};
  const std::string text = table().text(rows);
  EXPECT_EQ(text, "step,value,added_later\n1,0.1,2.5\n2,1e-300,-0.0\n");
  const std::vector<Row> back = read(text);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].step, 2);
  EXPECT_EQ(back[1].value, 1e-300);
  EXPECT_EQ(back[0].added_later, 2.5);
}

TEST(RecordTable, FindsColumnsByNameAndLeavesAnAbsentOptionalColumnAtItsDefault) {
  const std::vector<Row> back = read("value,extra,step\n0.5,x,7\n");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].step, 7);
  EXPECT_EQ(back[0].value, 0.5);
  EXPECT_EQ(back[0].added_later, -1);
}

TEST(RecordTable, RefusesInOneLineNamingTheFileLineAndColumn) {
  EXPECT_THAT([] { read("step,added_later\n1,2\n"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("f.csv line 1: no 'value' column in the header")));
  EXPECT_THAT([] { read("step,value\n1,2\n3\n"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("f.csv line 3: the row has 1 fields, not 2")));
  EXPECT_THAT([] { read("step,value\n1.5,2\n"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("f.csv line 2: column 'step': not a whole number: '1.5'")));
  EXPECT_THAT([] { read("step,value\n1,two\n"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("f.csv line 2: column 'value': not a number: 'two'")));
}

TEST(RecordTable, AWrittenOnlyColumnIsNeverRead) {
  const RecordTable<Row> written({{"step", [](const Row& r) { return std::to_string(r.step); }, {}}});
  EXPECT_EQ(written.text({{4, 0, 0}}), "step\n4\n");
  EXPECT_THAT([&] { written.read_rows(csv_lines("step\n4\n"), "f.csv"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("column 'step' is written only")));
}

}  // namespace
}  // namespace sdnav::base
