// Doubles as text. Each format has one purpose; the files the project writes are compared byte for
// byte (episodes.csv by the regression tests), so a format never changes once it is in use.
#pragma once

#include <string>

namespace sdnav::base {

// Six significant digits, printf's %g: messages, labels, table captions ("0.4", "1e-05").
std::string short_text(double v);

// The shortest text that reads back to the same double, as nlohmann::json writes it ("0.1", "1.0",
// "1e-05"): episodes.csv, config values quoted in messages.
std::string json_text(double v);

// The shortest text that reads back to the same double, as std::to_chars writes it ("0.1", "1",
// "1e-05"); empty for NaN, a missing value: the CSV tables of tools/plot.
std::string shortest_text(double v);

// 17 significant digits, enough to read back the same double; empty for a non-finite value: the
// sweep CSV.
std::string digits17_text(double v);

}  // namespace sdnav::base
