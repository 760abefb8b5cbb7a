#pragma once
// Log lines of a real-time loop, formatted elsewhere. The loop posts plain records (no text, no
// heap) into a ring allocated once; a thread of the log's own takes them out, turns each into
// its line and hands it to the process log (runtime/log.h). Posting never formats, allocates or
// writes; it takes no lock the formatting thread holds while it formats. A full ring drops the
// record and counts it (the count is logged with the next line that fits).
//
// One thread posts (the loop), one formats: a single-producer, single-consumer ring. The
// formatting thread sleeps on a condition variable; the loop wakes it after a post (a wake-up
// lost to the race between its check and its wait is made up within 100 ms, never by spinning).

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <thread>
#include <type_traits>

namespace roadrig::log {

/// `Record` a trivially copyable description of a line; `Writer` a callable that logs one
/// (called on the formatting thread only) as `writer(record, dropped_before)`.
template <class Record, class Writer, std::size_t kCapacity = 256>
class DeferredLog {
  static_assert(std::is_trivially_copyable_v<Record>, "records are copied as plain bytes");

 public:
  explicit DeferredLog(Writer writer) : writer_(std::move(writer)), thread_([this] { Run(); }) {}

  DeferredLog(const DeferredLog&) = delete;
  DeferredLog& operator=(const DeferredLog&) = delete;

  /// Writes what is still in the ring, then stops the thread.
  ~DeferredLog() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }

  /// From the loop's thread: never formats, allocates or blocks on the formatting thread.
  void Post(const Record& record) noexcept {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) >= kCapacity) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    ring_[head % kCapacity] = record;
    head_.store(head + 1, std::memory_order_release);
    wake_.notify_one();
  }

  /// Waits until every record posted before the call is written (tests, and before the loop's
  /// owner reports the run).
  void Drain() {
    const std::uint64_t target = head_.load(std::memory_order_acquire);
    std::unique_lock<std::mutex> lock(mutex_);
    drained_.wait(lock, [&] { return written_ >= target; });
  }

  /// Records dropped because the ring was full.
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }

 private:
  void Run() {
    std::uint64_t reported_drops = 0;
    for (;;) {
      bool stopping = false;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait_for(lock, std::chrono::milliseconds(100), [&] {
          return stopping_ || head_.load(std::memory_order_acquire) != tail_.load();
        });
        stopping = stopping_;
      }
      const std::uint64_t head = head_.load(std::memory_order_acquire);
      for (std::uint64_t tail = tail_.load(); tail != head; ++tail) {
        const Record record = ring_[tail % kCapacity];
        tail_.store(tail + 1, std::memory_order_release);
        const std::uint64_t drops = dropped_.load(std::memory_order_relaxed);
        writer_(record, drops - reported_drops);
        reported_drops = drops;
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        written_ = head;
      }
      drained_.notify_all();
      if (stopping && head_.load(std::memory_order_acquire) == head) return;
    }
  }

  Writer writer_;
  std::array<Record, kCapacity> ring_{};
  std::atomic<std::uint64_t> head_{0};  // next slot the loop writes
  std::atomic<std::uint64_t> tail_{0};  // next slot the thread reads
  std::atomic<std::uint64_t> dropped_{0};
  std::mutex mutex_;  // for the waits only; never held while posting or formatting
  std::condition_variable wake_;
  std::condition_variable drained_;
  std::uint64_t written_ = 0;
  bool stopping_ = false;
  std::thread thread_;  // last: starts once every member above exists
};

}  // namespace roadrig::log
