#include "runtime/log.h"

#include <spdlog/async.h>
#include <spdlog/async_logger.h>
#include <spdlog/details/thread_pool.h>
#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/sink.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <string_view>
#include <vector>

namespace roadrig::log {

namespace {

constexpr std::size_t kQueueLines = 8192;
constexpr std::chrono::seconds kFlushTimeout{5};

spdlog::level::level_enum ToSpdlog(Level level) {
  switch (level) {
    case Level::kTrace:
      return spdlog::level::trace;
    case Level::kDebug:
      return spdlog::level::debug;
    case Level::kInfo:
      return spdlog::level::info;
    case Level::kWarn:
      return spdlog::level::warn;
    case Level::kError:
      return spdlog::level::err;
    case Level::kOff:
      return spdlog::level::off;
  }
  return spdlog::level::info;
}

// `%*`: the level as a word before the text ("warning: "), nothing for info.
class LevelWord final : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm& /*time*/,
              spdlog::memory_buf_t& dest) override {
    std::string_view word;
    switch (msg.level) {
      case spdlog::level::trace:
        word = "trace: ";
        break;
      case spdlog::level::debug:
        word = "debug: ";
        break;
      case spdlog::level::warn:
        word = "warning: ";
        break;
      case spdlog::level::err:
        word = "error: ";
        break;
      case spdlog::level::critical:
        word = "critical: ";
        break;
      default:
        break;
    }
    dest.append(word.data(), word.data() + word.size());
  }
  std::unique_ptr<custom_flag_formatter> clone() const override {
    return std::make_unique<LevelWord>();
  }
};

// `%&`: who writes, "roadrig plant [run lab1]" (a flag rather than pattern text, so that a '%'
// in a run id is not read as a flag).
class Origin final : public spdlog::custom_flag_formatter {
 public:
  explicit Origin(std::string text) : text_(std::move(text)) {}
  void format(const spdlog::details::log_msg& /*msg*/, const std::tm& /*time*/,
              spdlog::memory_buf_t& dest) override {
    dest.append(text_.data(), text_.data() + text_.size());
  }
  std::unique_ptr<custom_flag_formatter> clone() const override {
    return std::make_unique<Origin>(text_);
  }

 private:
  std::string text_;
};

std::unique_ptr<spdlog::formatter> MakeFormatter(const std::string& role,
                                                 const std::string& run_id) {
  std::string origin = "roadrig " + role;
  if (!run_id.empty()) origin += " [run " + run_id + "]";
  auto formatter = std::make_unique<spdlog::pattern_formatter>();
  formatter->add_flag<LevelWord>('*');
  formatter->add_flag<Origin>('&', std::move(origin));
  formatter->set_pattern("%Y-%m-%d %H:%M:%S.%e %& %*%v");
  return formatter;
}

// The sink of the barrier logger: its lines are the tickets of Flush calls, written by the
// pool's one thread after every line queued before them.
class BarrierSink final : public spdlog::sinks::sink {
 public:
  void log(const spdlog::details::log_msg& msg) override {
    std::uint64_t ticket = 0;
    const char* end = msg.payload.data() + msg.payload.size();
    if (std::from_chars(msg.payload.data(), end, ticket).ec != std::errc()) return;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (ticket > done_) done_ = ticket;
    }
    written_.notify_all();
  }
  void flush() override {}
  void set_pattern(const std::string& /*pattern*/) override {}
  void set_formatter(std::unique_ptr<spdlog::formatter> /*formatter*/) override {}

  // True once `ticket` (or a later one) went through the queue.
  bool WaitFor(std::uint64_t ticket, std::chrono::steady_clock::duration timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return written_.wait_for(lock, timeout, [&] { return done_ >= ticket; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable written_;
  std::uint64_t done_ = 0;
};

// Everything the log owns. Never destroyed: a thread may still log while the process exits,
// and a logger it reached through Current() must stay valid; replaced loggers are kept too.
struct State {
  State() {
    auto sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
    early = std::make_shared<spdlog::logger>("roadrig", std::move(sink));
    auto formatter = std::make_unique<spdlog::pattern_formatter>();
    formatter->add_flag<LevelWord>('*');
    formatter->set_pattern("roadrig: %*%v");
    early->set_formatter(std::move(formatter));
    early->set_level(spdlog::level::info);
  }

  std::mutex mutex;  // all below
  std::shared_ptr<spdlog::logger> early;
  // One writer thread: the lines, the flushes and the barrier tickets leave the queue in the
  // order they entered it.
  std::shared_ptr<spdlog::details::thread_pool> pool;
  std::shared_ptr<BarrierSink> barrier_sink;
  std::shared_ptr<spdlog::async_logger> barrier;
  std::shared_ptr<spdlog::async_logger> async;  // the log since Init; null before
  std::vector<std::shared_ptr<spdlog::logger>> retired;
  std::string role;
  std::string run_id;
  Level level = Level::kInfo;
  std::uint64_t tickets = 0;
  bool at_exit = false;
};

State& GetState() {
  static State* const state = new State;  // see State
  return *state;
}

std::atomic<spdlog::logger*> g_current{nullptr};

void FlushAtExit() {
  Flush();
  // Lines logged from here on (a static destructor, a thread still running) are written at
  // once, not queued for a writer thread that may not get to them.
  State& s = GetState();
  const std::lock_guard<std::mutex> lock(s.mutex);
  if (!s.async) return;
  auto sync =
      std::make_shared<spdlog::logger>("roadrig", s.async->sinks().begin(), s.async->sinks().end());
  sync->set_formatter(MakeFormatter(s.role, s.run_id));
  sync->set_level(ToSpdlog(s.level));
  s.retired.push_back(sync);
  g_current.store(sync.get(), std::memory_order_release);
}

}  // namespace

bool ParseLevel(const std::string& text, Level* level) {
  for (const Level l :
       {Level::kTrace, Level::kDebug, Level::kInfo, Level::kWarn, Level::kError, Level::kOff}) {
    if (text == LevelName(l)) {
      *level = l;
      return true;
    }
  }
  return false;
}

const char* LevelName(Level level) {
  switch (level) {
    case Level::kTrace:
      return "trace";
    case Level::kDebug:
      return "debug";
    case Level::kInfo:
      return "info";
    case Level::kWarn:
      return "warn";
    case Level::kError:
      return "error";
    case Level::kOff:
      return "off";
  }
  return "info";
}

Level GetLevel() {
  State& s = GetState();
  const std::lock_guard<std::mutex> lock(s.mutex);
  return s.level;
}

void Init(const std::string& role, Level level) {
  Init(role, level, std::make_shared<spdlog::sinks::stderr_sink_mt>());
}

void Init(const std::string& role, Level level, spdlog::sink_ptr sink) {
  State& s = GetState();
  const std::lock_guard<std::mutex> lock(s.mutex);
  if (!s.pool) {
    s.pool = std::make_shared<spdlog::details::thread_pool>(kQueueLines, 1);
    s.barrier_sink = std::make_shared<BarrierSink>();
    // Never blocks either: a ticket lost to a full queue ends Flush's wait by its timeout.
    s.barrier = std::make_shared<spdlog::async_logger>(
        "roadrig-flush", s.barrier_sink, s.pool, spdlog::async_overflow_policy::overrun_oldest);
    s.barrier->set_level(spdlog::level::trace);
  }
  s.role = role;
  s.run_id.clear();
  s.level = level;
  auto logger = std::make_shared<spdlog::async_logger>(
      "roadrig", std::move(sink), s.pool, spdlog::async_overflow_policy::overrun_oldest);
  logger->set_formatter(MakeFormatter(s.role, s.run_id));
  logger->set_level(ToSpdlog(level));
  if (s.async) s.retired.push_back(s.async);
  s.async = logger;
  spdlog::set_default_logger(logger);
  g_current.store(logger.get(), std::memory_order_release);
  if (!s.at_exit) {
    // After spdlog's registry came to be (set_default_logger above): runs before it goes.
    std::atexit(&FlushAtExit);
    s.at_exit = true;
  }
}

void SetRunId(const std::string& run_id) {
  State& s = GetState();
  const std::lock_guard<std::mutex> lock(s.mutex);
  s.run_id = run_id;
  // Each sink swaps its formatter under its own mutex: safe while the writer thread writes.
  if (s.async) s.async->set_formatter(MakeFormatter(s.role, s.run_id));
}

void Flush() {
  State& s = GetState();
  std::uint64_t ticket = 0;
  std::shared_ptr<BarrierSink> barrier_sink;
  {
    const std::lock_guard<std::mutex> lock(s.mutex);
    if (!s.async) {
      s.early->flush();
      return;
    }
    // The flush request, then the ticket, enter the queue behind every line logged so far.
    s.async->flush();
    ticket = ++s.tickets;
    s.barrier->info("{}", ticket);
    barrier_sink = s.barrier_sink;
  }
  barrier_sink->WaitFor(ticket, kFlushTimeout);
}

namespace internal {

spdlog::logger* Current() {
  spdlog::logger* logger = g_current.load(std::memory_order_acquire);
  return logger != nullptr ? logger : GetState().early.get();
}

}  // namespace internal

}  // namespace roadrig::log
