// The paper's comparison tables as Markdown and CSV, from plain structs of metric values with
// intervals. Table III layout: one block of metric rows per environment, one column per
// algorithm. Table IV layout: one row per block (refresh interval), one column per metric and
// algorithm. Markdown is for reading ("93.6 % [88.1, 96.7]", best value in bold); CSV keeps the
// numbers exactly as given (shortest round-trip form, rates as fractions) for machines.
#pragma once

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tools/results/metrics.h"

namespace sdnav::tools::tables {

enum class CellFormat {
  kPercent,  // value and interval are fractions in [0, 1], printed as percentages
  kPlain,    // printed as they are (path length in m)
};

struct TableCell {
  double value = std::numeric_limits<double>::quiet_NaN();  // NaN: no value ("n/a")
  std::optional<Interval> interval;
};

struct MetricRow {
  std::string metric;  // "Success rate", "Path length (m)"
  CellFormat format = CellFormat::kPercent;
  Better better = Better::kNone;  // which value is set in bold
  std::vector<TableCell> cells;   // one per algorithm, in ComparisonTable::algorithms order
};

struct TableBlock {
  std::string label;  // "ENV-II", or a refresh interval "50"
  std::vector<MetricRow> metrics;
};

struct ComparisonTable {
  std::string block_header = "Environment";  // "Refresh interval" for Table IV
  std::string metric_header = "Performance";
  std::vector<std::string> algorithms;       // series keys; headers use their display names
  std::vector<TableBlock> blocks;
  int percent_decimals = 1;
  int plain_decimals = 1;
  bool bold_best = true;
};

// "93.6 % [88.1, 96.7]", "1176.1 [1150.2, 1201.9]", "n/a".
std::string format_cell(const TableCell& cell, CellFormat format, int decimals);

// Throws when a row has not one cell per algorithm, or Table IV blocks list different metrics.
void validate(const ComparisonTable& table);

std::string markdown_metric_rows(const ComparisonTable& table);     // Table III layout
std::string markdown_metric_columns(const ComparisonTable& table);  // Table IV layout
std::string csv_metric_rows(const ComparisonTable& table);
std::string csv_metric_columns(const ComparisonTable& table);

// Tables III and IV from the metric points the figures draw: four metric rows per block (success,
// collision, stray with their Wilson intervals; path length with its interval if given), one
// column per algorithm; best values bold.
ComparisonTable metric_table(const std::string& block_header, const std::vector<std::string>& block_labels,
                             const std::vector<AlgorithmMetrics>& algorithms);

}  // namespace sdnav::tools::tables
