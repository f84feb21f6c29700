// base::ProgressLine: one line rewritten in place on a terminal (a pseudo-terminal here), whole
// lines in a file: the first update, milestones, one per interval, the last state at the end.
#include "core/base/progress_line.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

namespace sdnav::base {
namespace {

std::string contents(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  for (int c; (c = std::fgetc(file)) != EOF;) text += static_cast<char>(c);
  return text;
}

TEST(ProgressLine, InAFileTheFirstUpdateMilestonesAndTheLastStateAreWholeLines) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    ProgressLine line(file, /*file_interval_seconds=*/3600);
    EXPECT_FALSE(line.on_terminal());
    line.show("episode 1/6");
    line.show("episode 2/6");
    line.show("episode 3/6", /*milestone=*/true);
    line.show("episode 4/6");
    line.show("episode 5/6");
  }  // the end writes the last state
  EXPECT_EQ(contents(file), "episode 1/6\nepisode 3/6\nepisode 5/6\n");
  std::fclose(file);
}

TEST(ProgressLine, InAFileAnUpdateAfterTheIntervalIsALine) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  // An interval long enough that no scheduling delay between the first two updates reaches it.
  ProgressLine line(file, /*file_interval_seconds=*/0.5);
  line.show("train done 0");
  line.show("train done 1");  // within the interval: kept for later
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  line.show("train done 2");
  line.finish();
  line.finish();  // nothing left to write
  line.show("evaluate done 0");  // a new display starts with a line of its own
  line.finish();
  EXPECT_EQ(contents(file), "train done 0\ntrain done 2\nevaluate done 0\n");
  std::fclose(file);
}

TEST(ProgressLine, OnATerminalItIsOneLineRewrittenInPlace) {
  int master = -1, slave = -1;
  ASSERT_EQ(::openpty(&master, &slave, nullptr, nullptr, nullptr), 0);
  std::FILE* terminal = ::fdopen(slave, "w");
  ASSERT_NE(terminal, nullptr);
  {
    ProgressLine line(terminal, /*file_interval_seconds=*/3600);
    EXPECT_TRUE(line.on_terminal());
    line.show("episode 9/10  ETA 12 s");
    line.show("episode 10/10");  // shorter: spaces over the rest
  }
  std::fclose(terminal);
  std::string seen;
  char chunk[256];
  ::fcntl(master, F_SETFL, O_NONBLOCK);
  for (ssize_t n; (n = ::read(master, chunk, sizeof chunk)) > 0;) seen.append(chunk, static_cast<size_t>(n));
  ::close(master);
  // The terminal turns the newline into "\r\n".
  EXPECT_EQ(seen, "\repisode 9/10  ETA 12 s\repisode 10/10         \r\n");
}

}  // namespace
}  // namespace sdnav::base
