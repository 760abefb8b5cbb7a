#pragma once
// The bus seam of the runtime: what a role's node does with its topics (write a sample, take
// samples, wait for readers, flush, watch a peer's liveliness) as interfaces, implemented over
// Fast DDS for processes (runtime/dds_bus.h) and in memory on a simulated clock for tests
// (runtime/memory_bus.h). The QoS each topic has is the contract both keep, written once in
// runtime/topics.h (kTopics) and checked against the Fast DDS profiles of deploy/qos; the same
// cases run on both buses (tests/runtime/bus_contract_test.cc):
//   road, state       reliable, KEEP_ALL 1024 (a full reader holds up the writer; in real time
//                     KEEP_LAST 1024, never blocking), writer liveliness MANUAL_BY_TOPIC
//   driver            the same, with exclusive ownership (the strongest alive writer steers;
//                     over DDS of those that have written, in memory from its creation)
//   progress          reliable, transient local, KEEP_LAST 1, writer liveliness
//   control, metrics, plant report, status
//                     reliable, transient local, KEEP_LAST 1 per writer (a reader keeps 32)
// Errors of construction are exceptions (runtime::Error); calls on the step path return a
// status and never throw (but for ProcessKilled, which only a simulated kill raises).

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "idl/roadrig.h"
#include "runtime/clock.h"
#include "runtime/header.h"
#include "runtime/topics.h"

namespace roadrig::runtime {

/// A failure to set up the bus or an endpoint; the message names what failed.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown out of every bus call of a process that a test killed (runtime/memory_bus.h), so that
/// its role stops where it is, as a SIGKILLed process would. Not a std::exception: no handler of
/// errors catches it.
struct ProcessKilled {};

/// What a reader learns of a sample besides its data.
struct SampleInfo {
  /// Publish to receive (the writer's and this reader's host clocks: across machines only as
  /// good as their synchronization).
  std::chrono::nanoseconds latency{0};
  /// A hash of the sample's writer: equal for the samples of one writer.
  std::uint64_t writer = 0;
  /// A hash of the writer's participant (its process): equal for every writer of one process.
  std::uint64_t participant = 0;
};

/// A writer of one topic, its samples passed untyped (Writer<T> types them).
class UntypedWriter {
 public:
  virtual ~UntypedWriter() = default;
  /// Publishes; a full reader of a KEEP_ALL topic blocks the call for 100 ms (back-pressure),
  /// then false. Fast DDS holds up the writer only once its own history (1024) is full as well,
  /// after 2048 samples unread; the in-memory bus holds no writer history, after 1024.
  virtual bool Write(const void* sample) = 0;
  /// Readers matched now.
  virtual int matched() const = 0;
  /// Blocks until at least `count` readers are matched, or `timeout`.
  virtual bool WaitForReaders(int count, std::chrono::nanoseconds timeout) = 0;
  /// Blocks until a reader of each process in `participants` (SampleInfo::participant of its
  /// samples) is matched, or `timeout`: readers of others (another program's) do not count.
  virtual bool WaitForReadersOf(const std::vector<std::uint64_t>& participants,
                                std::chrono::nanoseconds timeout) = 0;
  /// Blocks until every matched reader acknowledged what was written, or `timeout`.
  virtual bool Flush(std::chrono::nanoseconds timeout) = 0;
};

/// A reader of one topic, its samples passed untyped (Reader<T> types them).
class UntypedReader {
 public:
  using Each = void (*)(const void* sample, const SampleInfo& info, void* context);
  virtual ~UntypedReader() = default;
  /// Takes the next sample; blocks up to `timeout` (zero: never) until one is there or Wake().
  virtual bool Take(void* sample, std::chrono::nanoseconds timeout, SampleInfo* info) = 0;
  /// Hands every sample there (at most `max`) to `each`; never blocks. The number taken.
  virtual int TakeAll(Each each, void* context, int max) = 0;
  /// Wakes a Take blocked on this reader.
  virtual void Wake() = 0;
  virtual int matched() const = 0;
  /// Writers alive now (liveliness) and matched.
  virtual int alive_writers() const = 0;
};

/// How a writer takes part in its topic.
struct WriterOptions {
  /// For the topic of exclusive ownership (the driver's): this writer's strength.
  std::uint32_t ownership_strength = 0;
};

/// Another participant this process discovered on its domain, whatever its run (for the
/// diagnosis of a start that found nobody: node::DescribeHeard). What its name tells of a process
/// of the project is read once, where the bus learns of it (ParticipantNamed).
struct Participant {
  /// "roadrig plant run t1" for a process of the project (ParticipantName), or
  /// another program's participant name.
  std::string name;
  /// A process of the project: a participant named "roadrig WHAT run RUN".
  bool roadrig = false;
  /// What a process of the project is, as its name says, for messages: "plant", "doctor";
  /// empty for another program's participant.
  std::string process;
  /// Its role in its run: kRoleNone for another program's participant and for a process of the
  /// project that takes none (roadrig doctor).
  msg::Role role = msg::kRoleNone;
  /// The run it is of (its --run-id; "*" for roadrig doctor); empty for another program's.
  std::string run_id;
  /// Its first unicast IPv4 address, or "" when it announced none (shared memory only).
  std::string address;
  /// Every unicast IPv4 address it announced (a host with several interfaces).
  std::vector<std::string> addresses;
  /// It has left since (its process ended, or its lease expired).
  bool left = false;
  /// It left because its lease expired (it did not say it was leaving).
  bool lease_ended = false;
  /// DDS Security refused it: it failed authentication (`name` then says its GUID prefix).
  bool refused = false;
  /// What its participant's user data says: "roadrig 0.1.0+abc1234" for a process of the
  /// project (kVersionPrefix), "" for most other programs.
  std::string version;
};

/// The start of the user data every process of the project announces, followed by its version.
inline constexpr const char* kVersionPrefix = "roadrig ";

/// The participant name of a process of the project: "roadrig plant run t1" for `base`
/// "roadrig plant" on run t1, so that a process of another run tells what it heard.
inline std::string ParticipantName(const std::string& base, const std::string& run_id) {
  return base + " run " + run_id;
}

/// A participant discovered under `name`, with what the name tells of a process of the project
/// ("roadrig ROLE run RUN": Participant::roadrig, process, role, run_id); for another program's
/// participant the name alone. The buses make every Participant with it.
inline Participant ParticipantNamed(std::string name) {
  static constexpr char kPrefix[] = "roadrig ";
  constexpr std::size_t kPrefixSize = sizeof kPrefix - 1;
  Participant p;
  const std::size_t at = name.find(" run ");
  if (name.rfind(kPrefix, 0) == 0 && at != std::string::npos && at >= kPrefixSize) {
    p.roadrig = true;
    p.process = name.substr(kPrefixSize, at - kPrefixSize);
    p.role = msg::RoleNamed(p.process);
    p.run_id = name.substr(at + 5);
  }
  p.name = std::move(name);
  return p;
}

/// One process's view of the bus of its run: endpoints in the run's partition, the process's
/// clock and its stop request.
class Bus {
 public:
  virtual ~Bus() = default;
  /// Throws Error when the endpoint cannot be made.
  virtual std::unique_ptr<UntypedWriter> CreateWriter(TopicId topic,
                                                      const WriterOptions& options) = 0;
  virtual std::unique_ptr<UntypedReader> CreateReader(TopicId topic) = 0;
  /// The clock every loop of this process reads and sleeps on.
  virtual Clock& clock() = 0;
  virtual const std::string& run_id() const = 0;
  /// Whether this process was asked to stop (SIGINT/SIGTERM, or a test's stop).
  virtual bool stop_requested() const = 0;
  /// The participants of other processes discovered so far, of every run, those that left
  /// since included (a peer that gave up first is still worth naming).
  virtual std::vector<Participant> Participants() const = 0;
  /// Whether the participant authenticates its peers (DDS Security): a peer discovered but
  /// never heard may then be a handshake that stalled (node::Control, kUnheardPlantRejoin).
  virtual bool secured() const { return false; }
};

/// A typed writer of T on its topic.
template <class T>
class Writer {
 public:
  explicit Writer(Bus* bus, std::uint32_t ownership_strength = 0)
      : impl_(bus->CreateWriter(TopicOf<T>::kId, WriterOptions{ownership_strength})) {}
  bool Write(const T& sample) { return impl_->Write(&sample); }
  int matched() const { return impl_->matched(); }
  bool WaitForReaders(int count, std::chrono::nanoseconds timeout) {
    return impl_->WaitForReaders(count, timeout);
  }
  bool WaitForReadersOf(const std::vector<std::uint64_t>& participants,
                        std::chrono::nanoseconds timeout) {
    return impl_->WaitForReadersOf(participants, timeout);
  }
  bool Flush(std::chrono::nanoseconds timeout) { return impl_->Flush(timeout); }

 private:
  std::unique_ptr<UntypedWriter> impl_;
};

/// A typed reader of T on its topic.
///
/// One run per run id (docs/protocol.md): another run's processes may share the topic for a
/// while. Accept() names the writers' participants whose samples this process takes; the others
/// are dropped (and counted) before they are seen. Hold() keeps this reader from holding up the
/// writers while its process waits (at its barrier): it takes what is there into the reader's own
/// queue, which Take and TakeAll hand out first.
template <class T>
class Reader {
 public:
  /// Whether samples of a writer of `participant` (SampleInfo::participant) are taken; "not
  /// known yet" must say true (Hold keeps them, Take asks again).
  using Accept = std::function<bool(std::uint64_t participant)>;
  /// Hold keeps at most this many samples; past it the writers are held up again (back-pressure:
  /// none is lost).
  static constexpr std::size_t kHoldLimit = 65536;

  explicit Reader(Bus* bus) : impl_(bus->CreateReader(TopicOf<T>::kId)), clock_(&bus->clock()) {}
  void AcceptOnly(Accept accept) { accept_ = std::move(accept); }
  /// Never blocks.
  bool TryTake(T* sample, SampleInfo* info = nullptr) {
    return Take(sample, std::chrono::nanoseconds::zero(), info);
  }
  /// Blocks up to `timeout` for a sample (or a Wake); true with one.
  bool Take(T* sample, std::chrono::nanoseconds timeout, SampleInfo* info = nullptr) {
    SampleInfo local;
    SampleInfo* i = info != nullptr ? info : &local;
    if (TakeHeld(sample, i)) return true;
    if (!accept_) return impl_->Take(sample, timeout, i);
    const TimePoint deadline = clock_->Now() + timeout;
    for (;;) {
      if (!impl_->Take(sample, timeout, i)) return false;
      if (Accepted(*i)) return true;
      const TimePoint now = clock_->Now();
      timeout = now < deadline
                    ? std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - now)
                    : std::chrono::nanoseconds::zero();
    }
  }
  /// Every sample there (at most `max`) to `each(const T&, const SampleInfo&)`; never blocks.
  /// The number handed over.
  template <class Each>
  int TakeAll(Each each, int max = 256) {
    int n = 0;
    while (n < max && !held_.empty()) {
      Held h = std::move(held_.front());
      held_.pop_front();
      if (Accepted(h.info)) {
        each(h.sample, h.info);
        ++n;
      }
    }
    if (n >= max) return n;
    struct Context {
      Each* each;
      Reader* self;
      int handed;
    } context{&each, this, 0};
    impl_->TakeAll(
        [](const void* s, const SampleInfo& info, void* c) {
          auto* x = static_cast<Context*>(c);
          if (!x->self->Accepted(info)) return;
          (*x->each)(*static_cast<const T*>(s), info);
          ++x->handed;
        },
        &context, max - n);
    return n + context.handed;
  }
  /// Takes every sample there into this reader's queue (those Accept refuses dropped), so that
  /// no writer waits for this reader; never blocks.
  void Hold() {
    while (held_.size() < kHoldLimit) {
      Held h;
      if (!impl_->Take(&h.sample, std::chrono::nanoseconds::zero(), &h.info)) return;
      if (Accepted(h.info)) held_.push_back(std::move(h));
    }
  }
  /// Samples dropped as Accept refused their writers.
  std::uint64_t dropped() const { return dropped_; }
  void Wake() { impl_->Wake(); }
  int matched() const { return impl_->matched(); }
  int alive_writers() const { return impl_->alive_writers(); }

 private:
  struct Held {
    T sample;
    SampleInfo info;
  };
  // Whether AcceptOnly takes a sample of `info`'s writer; a refused one is counted.
  bool Accepted(const SampleInfo& info) {
    if (!accept_ || accept_(info.participant)) return true;
    ++dropped_;
    return false;
  }
  bool TakeHeld(T* sample, SampleInfo* info) {
    while (!held_.empty()) {
      Held h = std::move(held_.front());
      held_.pop_front();
      if (!Accepted(h.info)) continue;
      *sample = std::move(h.sample);
      *info = h.info;
      return true;
    }
    return false;
  }
  std::unique_ptr<UntypedReader> impl_;
  Clock* clock_;
  Accept accept_;
  std::deque<Held> held_;
  std::uint64_t dropped_ = 0;
};

}  // namespace roadrig::runtime
