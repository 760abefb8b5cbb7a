#include "runtime/log.h"

#include <gtest/gtest.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/sinks/ostream_sink.h>

#include <cstdlib>
#include <memory>
#include <mutex>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "runtime/deferred_log.h"

namespace roadrig::log {
namespace {

// The log of one test: Init on an ostream sink, read back after Flush.
class LogTest : public ::testing::Test {
 protected:
  void Start(const std::string& role, Level level) {
    Init(role, level, std::make_shared<spdlog::sinks::ostream_sink_mt>(out_, true));
  }
  // The log leaves out_ before out_ goes (the flush at exit would reach it).
  void TearDown() override {
    Init("test", Level::kOff, std::make_shared<spdlog::sinks::null_sink_mt>());
  }
  std::string Written() {
    Flush();
    return out_.str();
  }

  std::ostringstream out_;
};

// First in the file: a process that has not called Init yet (each test runs in a process of its
// own under ctest) still says what went wrong, on stderr.
TEST(LogBeforeInit, WritesToStderrAtOnce) {
  ::testing::internal::CaptureStderr();
  Error("{}: {}: must be > 0", "negative_mass.yaml", "m1_kg");
  Info("loaded");
  Debug("not at the default level");
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(err, "roadrig: error: negative_mass.yaml: m1_kg: must be > 0\nroadrig: loaded\n");
}

TEST(ParseLevel, ReadsTheSixNames) {
  Level level = Level::kOff;
  ASSERT_TRUE(ParseLevel("trace", &level));
  EXPECT_EQ(level, Level::kTrace);
  ASSERT_TRUE(ParseLevel("debug", &level));
  EXPECT_EQ(level, Level::kDebug);
  ASSERT_TRUE(ParseLevel("info", &level));
  EXPECT_EQ(level, Level::kInfo);
  ASSERT_TRUE(ParseLevel("warn", &level));
  EXPECT_EQ(level, Level::kWarn);
  ASSERT_TRUE(ParseLevel("error", &level));
  EXPECT_EQ(level, Level::kError);
  ASSERT_TRUE(ParseLevel("off", &level));
  EXPECT_EQ(level, Level::kOff);
  for (const Level l :
       {Level::kTrace, Level::kDebug, Level::kInfo, Level::kWarn, Level::kError, Level::kOff}) {
    ASSERT_TRUE(ParseLevel(LevelName(l), &level));
    EXPECT_EQ(level, l);
  }
}

TEST(ParseLevel, RefusesOtherTextAndLeavesTheLevel) {
  Level level = Level::kWarn;
  for (const char* text : {"", "INFO", "warning", "err", "verbose", " info", "info "}) {
    EXPECT_FALSE(ParseLevel(text, &level)) << "'" << text << "'";
    EXPECT_EQ(level, Level::kWarn);
  }
}

TEST_F(LogTest, LinesBelowTheLevelAreNotWritten) {
  Start("road", Level::kWarn);
  EXPECT_EQ(GetLevel(), Level::kWarn);
  Trace("trace line");
  Debug("debug line");
  Info("info line");
  Warn("warn line");
  Error("error line");
  const std::string text = Written();
  EXPECT_EQ(text.find("trace line"), std::string::npos) << text;
  EXPECT_EQ(text.find("debug line"), std::string::npos) << text;
  EXPECT_EQ(text.find("info line"), std::string::npos) << text;
  EXPECT_NE(text.find("warning: warn line"), std::string::npos) << text;
  EXPECT_NE(text.find("error: error line"), std::string::npos) << text;
}

TEST_F(LogTest, OffWritesNothing) {
  Start("road", Level::kOff);
  Error("error line");
  EXPECT_EQ(Written(), "");
}

TEST_F(LogTest, TraceWritesEveryLevel) {
  Start("road", Level::kTrace);
  Trace("t {}", 1);
  Debug("d {}", 2);
  const std::string text = Written();
  EXPECT_NE(text.find(" trace: t 1\n"), std::string::npos) << text;
  EXPECT_NE(text.find(" debug: d 2\n"), std::string::npos) << text;
}

TEST_F(LogTest, LineHoldsTimeRoleRunIdAndLevelWord) {
  Start("plant", Level::kInfo);
  SetRunId("lab1");
  Warn("held {} steps", 3);
  Info("in real time");
  Error("failed: {}", "stopped");
  const std::string stamp = R"(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d\.\d{3})";
  const std::regex expected(stamp + R"( roadrig plant \[run lab1\] warning: held 3 steps\n)" +
                            stamp + R"( roadrig plant \[run lab1\] in real time\n)" + stamp +
                            R"( roadrig plant \[run lab1\] error: failed: stopped\n)");
  const std::string text = Written();
  EXPECT_TRUE(std::regex_match(text, expected)) << text;
}

TEST_F(LogTest, NoRunIdNoBracket) {
  Start("sweep", Level::kInfo);
  Info("case {} failed", "a");
  const std::string text = Written();
  EXPECT_TRUE(std::regex_match(
      text, std::regex(R"(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d\.\d{3} roadrig sweep case a failed\n)")))
      << text;
}

TEST_F(LogTest, PercentInRunIdIsText) {
  Start("road", Level::kInfo);
  SetRunId("a%vb");
  Info("x");
  EXPECT_NE(Written().find(" roadrig road [run a%vb] x\n"), std::string::npos);
}

TEST_F(LogTest, EveryQueuedLineIsWrittenAfterFlush) {
  Start("monitor", Level::kInfo);
  constexpr int kLines = 5000;  // fewer than the queue holds: none is dropped
  for (int i = 0; i < kLines; ++i) Info("line {}", i);
  const std::string text = Written();
  int lines = 0;
  for (const char c : text) lines += c == '\n' ? 1 : 0;
  EXPECT_EQ(lines, kLines);
  EXPECT_NE(text.find(" line 0\n"), std::string::npos);
  EXPECT_NE(text.find(" line 4999\n"), std::string::npos);
}

// A process that calls exit() (or returns from main) without Flush still writes every line it
// queued: Init flushes at exit.
TEST(LogAtExit, QueuedLinesAreWrittenWhenTheProcessExits) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");  // the child is a fresh process
  EXPECT_EXIT(
      {
        Init("plant", Level::kInfo);
        for (int i = 0; i < 2000; ++i) Info("line {}", i);
        std::exit(0);
      },
      ::testing::ExitedWithCode(0), "roadrig plant line 1999\n$");
}

}  // namespace
}  // namespace roadrig::log

namespace roadrig::log {
namespace {

// The deferred log of a real-time loop: plain records posted on one thread, written in order on
// the log's own thread.
struct Posted {
  int n;
};

TEST(DeferredLog, WritesEveryRecordInOrderOnItsOwnThread) {
  std::vector<int> written;
  std::thread::id writer_thread;
  {
    auto write = [&](const Posted& p, std::uint64_t dropped) {
      EXPECT_EQ(dropped, 0u);
      writer_thread = std::this_thread::get_id();
      written.push_back(p.n);
    };
    DeferredLog<Posted, decltype(write), 64> deferred(write);
    for (int i = 0; i < 50; ++i) deferred.Post({i});
    deferred.Drain();
    ASSERT_EQ(written.size(), 50u);
    for (int i = 0; i < 50; ++i) EXPECT_EQ(written[static_cast<std::size_t>(i)], i);
    EXPECT_NE(writer_thread, std::this_thread::get_id());
    deferred.Post({50});
  }  // the destructor writes what is left
  EXPECT_EQ(written.size(), 51u);
}

TEST(DeferredLog, AFullRingDropsAndSaysHowMany) {
  // The writer is held until 8 records fill the ring; the 9th and 10th are dropped, and the
  // count comes with the next record written.
  std::mutex gate;
  std::unique_lock<std::mutex> held(gate);
  std::vector<std::pair<int, std::uint64_t>> written;
  auto write = [&](const Posted& p, std::uint64_t dropped) {
    std::lock_guard<std::mutex> wait(gate);
    written.emplace_back(p.n, dropped);
  };
  DeferredLog<Posted, decltype(write), 8> deferred(write);
  deferred.Post({0});
  // Until the writer holds record 0 (and waits at the gate), the ring may still hold it.
  for (int i = 1; i < 9; ++i) deferred.Post({i});
  deferred.Post({9});
  held.unlock();
  deferred.Drain();
  deferred.Post({10});
  deferred.Drain();
  ASSERT_GE(deferred.dropped(), 1u);
  std::uint64_t reported = 0;
  for (const auto& [n, dropped] : written) reported += dropped;
  EXPECT_EQ(reported, deferred.dropped());
  EXPECT_EQ(written.size() + deferred.dropped(), 11u);
  EXPECT_EQ(written.back().first, 10);
}

}  // namespace
}  // namespace roadrig::log
