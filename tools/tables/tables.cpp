#include "tools/tables/tables.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/base/number_text.h"
#include "tools/results/series.h"

namespace sdnav::tools::tables {
namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

int decimals_of(const ComparisonTable& t, CellFormat f) {
  return f == CellFormat::kPercent ? t.percent_decimals : t.plain_decimals;
}

// Index set of the best cells of a row (ties all best); empty when the row has no preference.
// When some cells carry an interval, a cell without one (a mean of a single mission, say) does
// not compete: one lucky short path must not be set in bold over well-measured ones.
std::vector<bool> best_cells(const MetricRow& row, bool enabled) {
  std::vector<bool> best(row.cells.size(), false);
  if (!enabled || row.better == Better::kNone) return best;
  bool any_interval = false;
  for (const auto& c : row.cells) any_interval |= c.interval.has_value();
  double target = std::numeric_limits<double>::quiet_NaN();
  for (const auto& c : row.cells) {
    if (std::isnan(c.value) || (any_interval && !c.interval)) continue;
    if (std::isnan(target) || (row.better == Better::kHigher ? c.value > target : c.value < target)) target = c.value;
  }
  for (std::size_t i = 0; i < row.cells.size(); ++i)
    best[i] = !std::isnan(target) && row.cells[i].value == target && (!any_interval || row.cells[i].interval);
  return best;
}

std::string markdown_cell(const ComparisonTable& t, const MetricRow& row, std::size_t i, bool best) {
  const std::string text = format_cell(row.cells[i], row.format, decimals_of(t, row.format));
  if (!best) return text;
  // Bold the value only, not its interval.
  const std::size_t cut = text.find(" [");
  return cut == std::string::npos ? "**" + text + "**" : "**" + text.substr(0, cut) + "**" + text.substr(cut);
}

// The two texts a table is written as: Markdown for reading, CSV with the exact numbers.
enum class Text { kMarkdown, kCsv };

// A table as lines of fields: the header, then the body rows.
struct Lines {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> body;
};

// The header fields of one algorithm's column: its name, and in CSV its interval's two ends.
void append_column_header(std::vector<std::string>& fields, const std::string& name, Text text) {
  fields.push_back(name);
  if (text == Text::kMarkdown) return;
  fields.push_back(name + " lo");
  fields.push_back(name + " hi");
}

// A row's cells: "93.6 % [88.1, 96.7]" (best in bold) in Markdown; value, lo, hi in CSV.
void append_cells(std::vector<std::string>& fields, const ComparisonTable& t, const MetricRow& row, Text text) {
  if (text == Text::kCsv) {
    for (const auto& c : row.cells) {
      fields.push_back(base::shortest_text(c.value));
      fields.push_back(c.interval ? base::shortest_text(c.interval->lo) : "");
      fields.push_back(c.interval ? base::shortest_text(c.interval->hi) : "");
    }
    return;
  }
  const std::vector<bool> best = best_cells(row, t.bold_best);
  for (std::size_t i = 0; i < row.cells.size(); ++i) fields.push_back(markdown_cell(t, row, i, best[i]));
}

// Table III layout: a line per metric row of every block. Markdown names the block on its first
// row only, as the paper does; CSV on every row, so that each line stands alone.
Lines metric_rows_lines(const ComparisonTable& t, Text text) {
  validate(t);
  Lines lines;
  lines.header = {t.block_header, t.metric_header};
  for (const auto& a : t.algorithms) append_column_header(lines.header, display_name(a), text);
  for (const auto& b : t.blocks) {
    for (std::size_t r = 0; r < b.metrics.size(); ++r) {
      std::vector<std::string> fields = {r == 0 || text == Text::kCsv ? b.label : "", b.metrics[r].metric};
      append_cells(fields, t, b.metrics[r], text);
      lines.body.push_back(std::move(fields));
    }
  }
  return lines;
}

// Table IV layout needs every block to list the same metrics in the same order.
void validate_metric_columns(const ComparisonTable& t) {
  validate(t);
  if (t.blocks.empty()) return;
  const auto& metrics = t.blocks.front().metrics;
  for (const auto& b : t.blocks) {
    if (b.metrics.size() != metrics.size()) {
      throw std::runtime_error("table: block '" + b.label + "' has " + std::to_string(b.metrics.size()) +
                               " metrics, the first block has " + std::to_string(metrics.size()));
    }
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      if (b.metrics[m].metric != metrics[m].metric) {
        throw std::runtime_error("table: block '" + b.label + "' lists metric '" + b.metrics[m].metric +
                                 "' where the first block has '" + metrics[m].metric + "'");
      }
    }
  }
}

// Table IV layout: a line per block, a column per metric and algorithm.
Lines metric_columns_lines(const ComparisonTable& t, Text text) {
  validate_metric_columns(t);
  Lines lines;
  if (t.blocks.empty()) return lines;
  lines.header = {t.block_header};
  for (const auto& m : t.blocks.front().metrics) {
    for (const auto& a : t.algorithms) append_column_header(lines.header, m.metric + ": " + display_name(a), text);
  }
  for (const auto& b : t.blocks) {
    std::vector<std::string> fields = {b.label};
    for (const auto& row : b.metrics) append_cells(fields, t, row, text);
    lines.body.push_back(std::move(fields));
  }
  return lines;
}

std::string markdown_row(const std::vector<std::string>& fields) {
  std::string line = "|";
  for (const auto& f : fields) line += " " + f + " |";
  return line + "\n";
}

std::string markdown_text(const Lines& lines) {
  if (lines.header.empty()) return "";
  std::string out = markdown_row(lines.header) + "|";
  for (std::size_t i = 0; i < lines.header.size(); ++i) out += " --- |";
  out += "\n";
  for (const auto& fields : lines.body) out += markdown_row(fields);
  return out;
}

std::string csv_row(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    line += csv_field(fields[i]);
  }
  return line + "\n";
}

std::string csv_text(const Lines& lines) {
  if (lines.header.empty()) return "";
  std::string out = csv_row(lines.header);
  for (const auto& fields : lines.body) out += csv_row(fields);
  return out;
}

}  // namespace

std::string format_cell(const TableCell& cell, CellFormat format, int decimals) {
  if (std::isnan(cell.value)) return "n/a";
  const double k = format == CellFormat::kPercent ? 100.0 : 1.0;
  std::string s = fixed(cell.value * k, decimals);
  if (format == CellFormat::kPercent) s += " %";
  if (cell.interval) s += " [" + fixed(cell.interval->lo * k, decimals) + ", " + fixed(cell.interval->hi * k, decimals) + "]";
  return s;
}

void validate(const ComparisonTable& t) {
  for (const auto& b : t.blocks) {
    for (const auto& m : b.metrics) {
      if (m.cells.size() != t.algorithms.size()) {
        throw std::runtime_error("table: row '" + b.label + " / " + m.metric + "' needs " +
                                 std::to_string(t.algorithms.size()) + " cells (one per algorithm), got " +
                                 std::to_string(m.cells.size()));
      }
    }
  }
}

std::string markdown_metric_rows(const ComparisonTable& t) {
  return markdown_text(metric_rows_lines(t, Text::kMarkdown));
}

std::string markdown_metric_columns(const ComparisonTable& t) {
  return markdown_text(metric_columns_lines(t, Text::kMarkdown));
}

std::string csv_metric_rows(const ComparisonTable& t) { return csv_text(metric_rows_lines(t, Text::kCsv)); }

std::string csv_metric_columns(const ComparisonTable& t) { return csv_text(metric_columns_lines(t, Text::kCsv)); }

ComparisonTable metric_table(const std::string& block_header, const std::vector<std::string>& block_labels,
                             const std::vector<AlgorithmMetrics>& algorithms) {
  require_points(algorithms, block_labels.size(), "metric_table");
  ComparisonTable table;
  table.block_header = block_header;
  for (const auto& a : algorithms) table.algorithms.push_back(a.key);
  for (std::size_t b = 0; b < block_labels.size(); ++b) {
    TableBlock block{block_labels[b], {}};
    for (int m = 0; m < static_cast<int>(kMetrics.size()); ++m) {
      const bool rate = m < kPathLengthMetric;
      MetricRow row{std::string(kMetrics[m].row), rate ? CellFormat::kPercent : CellFormat::kPlain, kMetrics[m].better, {}};
      for (const auto& a : algorithms) {
        const MetricPoint& p = a.points[b];
        row.cells.push_back(rate ? TableCell{p.rate(m).rate, p.rate(m).ci} : TableCell{p.path_length, p.path_length_ci});
      }
      block.metrics.push_back(row);
    }
    table.blocks.push_back(block);
  }
  return table;
}

}  // namespace sdnav::tools::tables
