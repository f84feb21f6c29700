#include "nets/training/episode_record.h"

#include <cstdio>
#include <stdexcept>

#include "core/base/csv.h"
#include "core/base/files.h"
#include "core/base/number_text.h"

namespace sdnav::nets {
namespace {

base::RecordTable<EpisodeRecord> make_table() {
  using R = EpisodeRecord;
  std::vector<EpisodeColumn> columns = {
      base::whole_column("episode", &R::episode),
      base::number_column("return", &R::episode_return),
      base::whole_column("steps", &R::steps),
      {"outcome", [](const R& r) { return std::string(envs::to_string(r.outcome)); },
       [](const std::string& text, R& r) { r.outcome = envs::outcome_from_string(text); }},
      base::number_column("final_distance", &R::final_distance),
      base::number_column("epsilon", &R::epsilon),
      base::number_column("critic_loss", &R::critic_loss),
      base::number_column("actor_loss", &R::actor_loss)};
  for (const auto& reward_term : envs::kRewardTerms) {
    const auto term = reward_term.second;
    columns.push_back({"return_" + std::string(reward_term.first), [term](const R& r) { return base::json_text(r.return_terms.*term); },
                       [term](const std::string& text, R& r) { r.return_terms.*term = base::number_in(text); },
                       /*may_be_absent=*/true});  // layout 1
  }
  columns.push_back({"wall_seconds",
                     [](const R& r) {
                       char text[32];
                       std::snprintf(text, sizeof text, "%.3f", r.wall_seconds);
                       return std::string(text);
                     },
                     [](const std::string& text, R& r) { r.wall_seconds = base::number_in(text); }});
  return base::RecordTable<EpisodeRecord>(std::move(columns));
}

// The text up to its last newline (none: nothing): what a reader may take while a row is being appended.
std::string_view complete_lines(std::string_view text) { return text.substr(0, text.rfind('\n') + 1); }

}  // namespace

const base::RecordTable<EpisodeRecord>& episode_table() {
  static const base::RecordTable<EpisodeRecord> table = make_table();
  return table;
}

std::string EpisodeRecord::csv_header() { return episode_table().header(); }

std::string EpisodeRecord::csv_row() const { return episode_table().row(*this); }

EpisodeRecord EpisodeRecord::from_csv_row(const std::string& row) {
  static const base::RecordTable<EpisodeRecord>::Reader current(episode_table(), base::split_fields(csv_header()));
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
  return episode_table().read_rows(base::csv_lines(complete_lines(base::read_file_bytes(path))), path);
}

}  // namespace sdnav::nets
