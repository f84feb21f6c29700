// The one reader of the project's delimited text files: episodes.csv, trajectory.csv, the states
// `sdnav act` reads, the Slurm state's tab-separated list. Fields are split at every delimiter
// and nothing is quoted, since every field the project writes is a number or a word.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sdnav::base {

// "a,,b," -> {"a", "", "b", ""}; "" -> {""}. A trailing '\r' (a line of a Windows file) is dropped.
std::vector<std::string> split_fields(std::string_view line, char delimiter = ',');

struct CsvLine {
  int number = 0;  // 1-based line number in the text, for messages
  std::vector<std::string> fields;
};

// Every line of `text` split into fields; blank lines (nothing but spaces, tabs or '\r') are left out.
std::vector<CsvLine> csv_lines(std::string_view text, char delimiter = ',');

// The number a whole field spells as strtod reads it ("1e3", "-0.5", "inf"), or nothing for an
// empty field, blanks or anything after the number ("1e3x"), or a number beyond a double's range
// ("1e999", "1e-400").
std::optional<double> number_field(std::string_view field);

}  // namespace sdnav::base
