#include "core/base/progress_line.h"

#include <unistd.h>

namespace sdnav::base {

ProgressLine::ProgressLine(std::FILE* stream, double file_interval_seconds)
    : stream_(stream),
      terminal_(::isatty(::fileno(stream)) == 1),
      interval_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(file_interval_seconds))) {}

void ProgressLine::show(const std::string& text, bool milestone) {
  if (terminal_) {
    // Spaces over what is left of a longer line before.
    const std::string blank(shown_width_ > text.size() ? shown_width_ - text.size() : 0, ' ');
    std::fprintf(stream_, "\r%s%s", text.c_str(), blank.c_str());
    std::fflush(stream_);
    shown_width_ = text.size();
    return;
  }
  if (!any_line_ || milestone || Clock::now() - last_line_ >= interval_) {
    write_line(text);
  } else {
    pending_ = text;
  }
}

void ProgressLine::write_line(const std::string& text) {
  std::fprintf(stream_, "%s\n", text.c_str());
  std::fflush(stream_);
  any_line_ = true;
  last_line_ = Clock::now();
  pending_.clear();
}

void ProgressLine::finish() {
  if (terminal_ && shown_width_ > 0) {
    std::fprintf(stream_, "\n");
    std::fflush(stream_);
  }
  if (!terminal_ && !pending_.empty()) write_line(pending_);
  shown_width_ = 0;
  any_line_ = false;
}

}  // namespace sdnav::base
