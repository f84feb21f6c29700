#include "core/base/csv.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <string>

namespace sdnav::base {

std::vector<std::string> split_fields(std::string_view line, char delimiter) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  std::vector<std::string> fields;
  for (size_t from = 0;;) {
    const size_t at = line.find(delimiter, from);
    fields.emplace_back(line.substr(from, at == std::string_view::npos ? std::string_view::npos : at - from));
    if (at == std::string_view::npos) return fields;
    from = at + 1;
  }
}

std::vector<CsvLine> csv_lines(std::string_view text, char delimiter) {
  std::vector<CsvLine> lines;
  int number = 0;
  for (size_t from = 0; from < text.size();) {
    const size_t end = std::min(text.find('\n', from), text.size());
    const std::string_view line = text.substr(from, end - from);
    ++number;
    from = end + 1;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    lines.push_back({number, split_fields(line, delimiter)});
  }
  return lines;
}

std::optional<double> number_field(std::string_view field) {
  if (field.empty() || std::isspace(static_cast<unsigned char>(field.front()))) return std::nullopt;
  const std::string text(field);  // strtod needs the terminating zero
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE) return std::nullopt;
  return value;
}

}  // namespace sdnav::base
