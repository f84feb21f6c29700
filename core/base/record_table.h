// One table per record kind of a delimited text file (episodes.csv, validation.csv,
// trajectory.csv): each column's name, how its field is written and how it is read back, named
// once. The header, the writer, the reader and the tests all go through the table, so a column is
// added in one place and a reader finds columns by the header's names, never by position.
//
//   const RecordTable<Row> table({number_column("x", &Row::x), whole_column("step", &Row::step)});
//   text = table.header() + "\n" + table.row(r) + "\n";
//   rows = table.read_rows(base::csv_lines(text), "trajectory.csv 'f'");
//
// A column marked `may_be_absent` may be missing from an older file's header: its field then
// keeps the record's default. Any other missing column, a row of another width or a field that
// does not read is refused in one line naming the file, the line and the column.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base/csv.h"
#include "core/base/number_text.h"

namespace sdnav::base {

template <class Record>
struct Column {
  std::string name;
  std::function<std::string(const Record&)> write;
  // Sets the record's field from its text; throws std::runtime_error saying what is wrong. Empty
  // in a table that is only written (the sweep CSV).
  std::function<void(const std::string&, Record&)> read;
  bool may_be_absent = false;
};

// The number a field spells (base::number_field's rule), or a throw saying it is none.
inline double number_in(const std::string& text) {
  const std::optional<double> v = number_field(text);
  if (!v) throw std::runtime_error("not a number: '" + text.substr(0, 40) + "'");
  return *v;
}

inline int whole_number_in(const std::string& text) {
  const double v = number_in(text);
  if (!(v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max()) || v != std::floor(v))
    throw std::runtime_error("not a whole number: '" + text.substr(0, 40) + "'");
  return static_cast<int>(v);
}

// A double member written as the shortest text that reads back the same (base::json_text).
template <class Record>
Column<Record> number_column(std::string name, double Record::*field) {
  return {std::move(name), [field](const Record& r) { return json_text(r.*field); },
          [field](const std::string& text, Record& r) { r.*field = number_in(text); }};
}

template <class Record>
Column<Record> whole_column(std::string name, int Record::*field) {
  return {std::move(name), [field](const Record& r) { return std::to_string(r.*field); },
          [field](const std::string& text, Record& r) { r.*field = whole_number_in(text); }};
}

template <class Record>
class RecordTable {
 public:
  explicit RecordTable(std::vector<Column<Record>> columns) : columns_(std::move(columns)) {}

  const std::vector<Column<Record>>& columns() const { return columns_; }

  std::string header() const {
    std::string h;
    for (const Column<Record>& c : columns_) h.append(h.empty() ? "" : ",").append(c.name);
    return h;
  }

  std::string row(const Record& r) const {
    std::string out;
    for (const Column<Record>& c : columns_) out.append(out.empty() ? "" : ",").append(c.write(r));
    return out;
  }

  // The header line and one line per record, each ending in a newline.
  std::string text(const std::vector<Record>& records) const {
    std::string out = header() + "\n";
    for (const Record& r : records) out += row(r) + "\n";
    return out;
  }

  // Where this table's columns stand in a file whose header is `header`.
  class Reader {
   public:
    Reader(const RecordTable& table, const std::vector<std::string>& header) : width_(header.size()) {
      for (const Column<Record>& c : table.columns_) {
        const auto it = std::find(header.begin(), header.end(), c.name);
        if (!c.read) throw std::runtime_error("column '" + c.name + "' is written only");
        if (it != header.end())
          positions_.emplace_back(&c, static_cast<size_t>(it - header.begin()));
        else if (!c.may_be_absent)
          throw std::runtime_error("no '" + c.name + "' column in the header");
      }
    }
    // One row; throws saying what is wrong with it (the caller says where it is).
    Record record(const std::vector<std::string>& fields) const {
      if (fields.size() != width_)
        throw std::runtime_error("the row has " + std::to_string(fields.size()) + " fields, not " + std::to_string(width_));
      Record r{};
      for (const auto& [column, at] : positions_) {
        try {
          column->read(fields[at], r);
        } catch (const std::exception& e) {
          throw std::runtime_error("column '" + column->name + "': " + e.what());
        }
      }
      return r;
    }

   private:
    size_t width_;
    std::vector<std::pair<const Column<Record>*, size_t>> positions_;
  };

  // Every record of `lines` (its first line the header); a problem throws one line starting with
  // `what` (the file's name) and the line's number.
  std::vector<Record> read_rows(const std::vector<CsvLine>& lines, const std::string& what) const {
    std::vector<Record> out;
    if (lines.empty()) return out;
    const CsvLine* at = &lines.front();
    try {
      const Reader reader(*this, at->fields);
      for (size_t i = 1; i < lines.size(); ++i) {
        at = &lines[i];
        out.push_back(reader.record(at->fields));
      }
    } catch (const std::exception& e) {
      throw std::runtime_error(what + " line " + std::to_string(at->number) + ": " + e.what());
    }
    return out;
  }

 private:
  std::vector<Column<Record>> columns_;
};

}  // namespace sdnav::base
