#include "nets/episode_record.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/base/csv.h"
#include "core/base/files.h"
#include "core/base/number_text.h"

namespace sdnav::nets {
namespace {

// Lets std::visit take one lambda per alternative.
template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;  // clang before 17 deduces no aggregate's arguments

std::vector<EpisodeColumn> make_columns() {
  using R = EpisodeRecord;
  std::vector<EpisodeColumn> columns = {
      {"episode", &R::episode},         {"return", &R::episode_return},   {"steps", &R::steps},
      {"outcome", &R::outcome},         {"final_distance", &R::final_distance}, {"epsilon", &R::epsilon},
      {"critic_loss", &R::critic_loss}, {"actor_loss", &R::actor_loss}};
  for (const auto& [name, term] : envs::kRewardTerms) columns.push_back({"return_" + std::string(name), term});
  columns.push_back({"wall_seconds", &R::wall_seconds, EpisodeColumn::Text::milliseconds});
  return columns;
}

bool only_in_layout_2(const EpisodeColumn& column) {
  return std::holds_alternative<double envs::RewardTerms::*>(column.field);
}

std::string field_text(const EpisodeRecord& r, const EpisodeColumn& column) {
  return std::visit(Overloaded{[&](int EpisodeRecord::*m) { return std::to_string(r.*m); },
                               [&](double EpisodeRecord::*m) {
                                 if (column.text == EpisodeColumn::Text::exact) return base::json_text(r.*m);
                                 char text[32];
                                 std::snprintf(text, sizeof text, "%.3f", r.*m);
                                 return std::string(text);
                               },
                               [&](envs::Outcome EpisodeRecord::*m) { return std::string(envs::to_string(r.*m)); },
                               [&](double envs::RewardTerms::*m) { return base::json_text(r.return_terms.*m); }},
                    column.field);
}

double number(const std::string& text) {
  const std::optional<double> v = base::number_field(text);
  if (!v) throw std::runtime_error("episodes.csv row is not a number where one belongs");
  return *v;
}

int whole(const std::string& text) {
  const double v = number(text);
  if (!(v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max()) || v != std::floor(v))
    throw std::runtime_error("episodes.csv row is not a whole number where one belongs");
  return static_cast<int>(v);
}

void read_field(const std::string& text, const EpisodeColumn::Field& field, EpisodeRecord& r) {
  std::visit(Overloaded{[&](int EpisodeRecord::*m) { r.*m = whole(text); },
                        [&](double EpisodeRecord::*m) { r.*m = number(text); },
                        [&](envs::Outcome EpisodeRecord::*m) { r.*m = envs::outcome_from_string(text); },
                        [&](double envs::RewardTerms::*m) { r.return_terms.*m = number(text); }},
             field);
}

// Where each of episode_columns() stands in a file, found by the header's names.
class ColumnPositions {
 public:
  explicit ColumnPositions(const std::vector<std::string>& header) : width_(header.size()) {
    for (const EpisodeColumn& column : episode_columns()) {
      const auto it = std::find(header.begin(), header.end(), column.name);
      if (it != header.end())
        positions_.emplace_back(&column, static_cast<size_t>(it - header.begin()));
      else if (!only_in_layout_2(column))
        throw std::runtime_error("no '" + column.name + "' column in the header");
    }
  }

  // Throws saying what is wrong with the row (its caller says where it is).
  EpisodeRecord record(const std::vector<std::string>& fields) const {
    if (fields.size() != width_)
      throw std::runtime_error("episodes.csv row has " + std::to_string(fields.size()) + " fields, not " +
                               std::to_string(width_));
    EpisodeRecord r;
    for (const auto& [column, at] : positions_) read_field(fields[at], column->field, r);
    return r;
  }

 private:
  size_t width_;
  std::vector<std::pair<const EpisodeColumn*, size_t>> positions_;
};

// The text up to its last newline (none: nothing): what a reader may take while a row is being appended.
std::string_view complete_lines(std::string_view text) { return text.substr(0, text.rfind('\n') + 1); }

}  // namespace

const std::vector<EpisodeColumn>& episode_columns() {
  static const std::vector<EpisodeColumn> columns = make_columns();
  return columns;
}

std::string EpisodeRecord::csv_header() {
  std::string header;
  for (const EpisodeColumn& column : episode_columns()) header.append(header.empty() ? "" : ",").append(column.name);
  return header;
}

std::string EpisodeRecord::csv_row() const {
  std::string row;
  for (const EpisodeColumn& column : episode_columns())
    row.append(row.empty() ? "" : ",").append(field_text(*this, column));
  return row;
}

EpisodeRecord EpisodeRecord::from_csv_row(const std::string& row) {
  static const ColumnPositions current(base::split_fields(csv_header()));
  try {
    return current.record(base::split_fields(row));
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()) + ": " + row);
  }
}

int episodes_csv_rows(const std::string& path) {
  const size_t lines = base::csv_lines(complete_lines(base::read_file_bytes(path))).size();
  return lines > 0 ? static_cast<int>(lines) - 1 : 0;  // the header
}

std::vector<EpisodeRecord> read_episodes_csv(const std::string& path) {
  const std::string text = base::read_file_bytes(path);
  const std::vector<base::CsvLine> lines = base::csv_lines(complete_lines(text));
  std::vector<EpisodeRecord> out;
  if (lines.empty()) return out;
  const base::CsvLine* at = &lines.front();
  try {
    const ColumnPositions columns(at->fields);
    for (size_t i = 1; i < lines.size(); ++i) {
      at = &lines[i];
      out.push_back(columns.record(at->fields));
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(path + " line " + std::to_string(at->number) + ": " + e.what());
  }
  return out;
}

}  // namespace sdnav::nets
