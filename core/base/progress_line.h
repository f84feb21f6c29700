// A command's progress on a stream (stderr), for a person at a terminal and for a log file alike
// (nohup, Slurm's job logs, CI). On a terminal it is one line, rewritten in place at every update.
// Anywhere else it is whole lines: the first update, each update the caller marks as a milestone,
// otherwise at most one per file interval, and at finish() the last state if it is not written
// yet. So the log of a long run is a few dozen lines that read well and that `tail -f` follows,
// not one line of every update joined by carriage returns.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace sdnav::base {

class ProgressLine {
 public:
  static constexpr double kFileIntervalSeconds = 10;

  // Whether `stream` is a terminal decides the form (isatty).
  explicit ProgressLine(std::FILE* stream = stderr, double file_interval_seconds = kFileIntervalSeconds);
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine() { finish(); }

  void show(const std::string& text, bool milestone = false);
  // Ends the display (a terminal's line gets its newline, a file the last state); a later show()
  // starts a new one.
  void finish();

  bool on_terminal() const { return terminal_; }

 private:
  using Clock = std::chrono::steady_clock;

  void write_line(const std::string& text);

  std::FILE* stream_;
  bool terminal_;
  Clock::duration interval_;
  size_t shown_width_ = 0;   // terminal: the length of the line on screen (0: none)
  bool any_line_ = false;    // file: a line of this display is written
  Clock::time_point last_line_;
  std::string pending_;      // file: the latest state, not written yet
};

}  // namespace sdnav::base
