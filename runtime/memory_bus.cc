#include "runtime/memory_bus.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <set>
#include <thread>
#include <type_traits>
#include <vector>

namespace roadrig::runtime {

namespace {

using Sample = std::shared_ptr<const void>;

// How the samples of one topic are copied (the bus passes them untyped).
struct TypeOps {
  Sample (*clone)(const void* from);
  void (*assign)(void* to, const void* from);
};
template <class T>
TypeOps OpsOf() {
  return {
      [](const void* from) -> Sample { return std::make_shared<T>(*static_cast<const T*>(from)); },
      [](void* to, const void* from) { *static_cast<T*>(to) = *static_cast<const T*>(from); }};
}
TypeOps OpsFor(TopicId topic) {
  return WithTopicType(topic,
                       [](auto* type) { return OpsOf<std::remove_pointer_t<decltype(type)>>(); });
}

// The QoS contract of a topic (runtime/topics.h).
const TopicQos& QosOf(TopicId topic) { return SpecOf(topic).qos; }

}  // namespace

struct Proc {
  std::string name;
  std::string run_id;
  bool realtime = false;
  bool killed = false;
  bool closed = false;  // its bus is gone (a process that joined again has a new Proc)
  bool stop = false;
  TimePoint killed_at;
};

// A process's participant id, as SampleInfo::participant gives it.
std::uint64_t ProcId(const Proc* proc) { return reinterpret_cast<std::uintptr_t>(proc); }

struct EndpointState {
  Proc* proc = nullptr;
  TopicId topic = TopicId::kControl;
  std::uint64_t id = 0;
  bool deleted = false;
};

struct WriterState : EndpointState {
  std::uint32_t strength = 0;
  Sample last;  // transient local
};

struct ReaderState : EndpointState {
  struct Entry {
    Sample sample;
    std::uint64_t writer;
    std::uint64_t participant;  // the writer's process
  };
  std::deque<Entry> queue;
  bool woken = false;
};

class SimWorld::Impl {
 public:
  explicit Impl(SimSettings s) : settings(s), now(std::chrono::seconds(1000)) {}

  SimSettings settings;
  mutable std::mutex mu;
  std::condition_variable cv;
  TimePoint now;
  std::uint64_t epoch = 0;
  int actors = 0;
  int blocked = 0;
  int holds = 0;  // Hold(): the clock stays
  std::multiset<TimePoint> deadlines;
  std::vector<std::unique_ptr<Proc>> procs;
  std::vector<std::unique_ptr<WriterState>> writers;
  std::vector<std::unique_ptr<ReaderState>> readers;
  std::uint64_t next_id = 1;
  std::vector<std::thread> threads;
  std::map<std::string, int> codes;
  std::set<std::pair<const Proc*, const Proc*>> severed;        // Sever, both ways
  std::set<std::pair<std::string, std::string>> severed_names;  // later_joins_too

  bool Severed(const Proc* a, const Proc* b) const {
    return severed.count({a, b}) != 0 || severed_names.count({a->name, b->name}) != 0;
  }

  void Notify() {
    ++epoch;
    blocked = 0;
    deadlines.clear();
    cv.notify_all();
  }

  // Blocks (an actor) until pred() or `deadline`; throws ProcessKilled once `p` is killed.
  template <class Pred>
  bool Wait(std::unique_lock<std::mutex>& lock, const Proc* p, TimePoint deadline, Pred pred) {
    for (;;) {
      if (p != nullptr && p->killed) throw ProcessKilled{};
      if (pred()) return true;
      if (now >= deadline) return false;
      ++blocked;
      deadlines.insert(deadline);
      if (blocked >= actors && holds == 0) {
        // Every actor waits: the clock jumps to the earliest deadline.
        const TimePoint t = *deadlines.begin();
        if (t == TimePoint::max()) throw Error("simulated deadlock: every process waits forever");
        now = std::max(now, t);
        Notify();
        continue;
      }
      const std::uint64_t e = epoch;
      cv.wait(lock, [&] { return epoch != e; });
    }
  }

  void CheckAlive(const Proc* p) const {
    if (p->killed) throw ProcessKilled{};
  }

  // Whether the endpoints of `p` still count for their peers.
  bool Present(const Proc* p) const {
    return !p->killed || now < p->killed_at + settings.participant_lease;
  }
  std::chrono::nanoseconds LeaseOf(const Proc* p) const {
    return p->realtime ? settings.realtime_lease : settings.lockstep_lease;
  }
  bool Matched(const WriterState& w, const ReaderState& r) const {
    if (w.deleted || r.deleted || w.topic != r.topic || w.proc->run_id != r.proc->run_id) {
      return false;
    }
    if (!Present(w.proc) || !Present(r.proc) || Severed(w.proc, r.proc)) return false;
    // Liveliness QoS: a writer's offered lease must not exceed the reader's requested one
    // (a lockstep reader and a real-time writer match; the other way round they do not).
    if (QosOf(w.topic).liveliness && LeaseOf(w.proc) > LeaseOf(r.proc)) return false;
    return true;
  }
  bool Alive(const WriterState& w) const {
    return !w.proc->killed || now < w.proc->killed_at + LeaseOf(w.proc);
  }
  // The owner of the exclusive topic for `r`: the strongest alive matched writer, from its
  // creation (DDS: from its first sample; tests/runtime/bus_contract_test.cc names the
  // divergence).
  const WriterState* Owner(const ReaderState& r) const {
    const WriterState* owner = nullptr;
    for (const auto& w : writers) {
      if (!Matched(*w, r) || !Alive(*w)) continue;
      if (owner == nullptr || w->strength > owner->strength ||
          (w->strength == owner->strength && w->id < owner->id)) {
        owner = w.get();
      }
    }
    return owner;
  }
  int MatchedReaders(const WriterState& w) const {
    int n = 0;
    for (const auto& r : readers) n += Matched(w, *r) ? 1 : 0;
    return n;
  }
};

namespace {

class MemWriter final : public UntypedWriter {
 public:
  MemWriter(SimWorld::Impl* world, WriterState* state) : world_(world), state_(state) {}
  ~MemWriter() override {
    std::lock_guard<std::mutex> lock(world_->mu);
    // A killed process does not delete its endpoints: they leave after the participant lease.
    if (!state_->proc->killed) state_->deleted = true;
    world_->Notify();
  }
  bool Write(const void* sample) override {
    std::unique_lock<std::mutex> lock(world_->mu);
    world_->CheckAlive(state_->proc);
    const TopicQos& qos = QosOf(state_->topic);
    const bool blocking = qos.keep_all && !state_->proc->realtime;
    if (blocking) {
      // Back-pressure: wait (up to the profile's max_blocking_time) for room in every reader.
      const bool room = world_->Wait(
          lock, state_->proc, world_->now + std::chrono::milliseconds(100), [this, &qos] {
            for (const auto& r : world_->readers) {
              if (world_->Matched(*state_, *r) &&
                  r->queue.size() >= static_cast<std::size_t>(qos.reader_depth)) {
                return false;
              }
            }
            return true;
          });
      if (!room) return false;
    }
    const Sample s = OpsFor(state_->topic).clone(sample);
    if (qos.transient) state_->last = s;
    for (const auto& r : world_->readers) {
      if (!world_->Matched(*state_, *r)) continue;
      if (qos.exclusive && world_->Owner(*r) != state_) continue;  // not the owner: dropped
      r->queue.push_back({s, state_->id, ProcId(state_->proc)});
      while (r->queue.size() > static_cast<std::size_t>(qos.reader_depth))
        r->queue.pop_front();  // keep last
    }
    world_->Notify();
    return true;
  }
  int matched() const override {
    std::lock_guard<std::mutex> lock(world_->mu);
    world_->CheckAlive(state_->proc);
    return world_->MatchedReaders(*state_);
  }
  bool WaitForReaders(int count, std::chrono::nanoseconds timeout) override {
    std::unique_lock<std::mutex> lock(world_->mu);
    return world_->Wait(lock, state_->proc, world_->now + timeout,
                        [&] { return world_->MatchedReaders(*state_) >= count; });
  }
  bool WaitForReadersOf(const std::vector<std::uint64_t>& participants,
                        std::chrono::nanoseconds timeout) override {
    std::unique_lock<std::mutex> lock(world_->mu);
    return world_->Wait(lock, state_->proc, world_->now + timeout, [&] {
      for (const std::uint64_t p : participants) {
        bool found = false;
        for (const auto& r : world_->readers) {
          found = found || (ProcId(r->proc) == p && world_->Matched(*state_, *r));
        }
        if (!found) return false;
      }
      return true;
    });
  }
  bool Flush(std::chrono::nanoseconds timeout) override {
    // Delivery is immediate; a reader of a killed process never acknowledges.
    std::unique_lock<std::mutex> lock(world_->mu);
    return world_->Wait(lock, state_->proc, world_->now + timeout, [&] {
      for (const auto& r : world_->readers) {
        if (world_->Matched(*state_, *r) && r->proc->killed) return false;
      }
      return true;
    });
  }

 private:
  SimWorld::Impl* world_;
  WriterState* state_;
};

class MemReader final : public UntypedReader {
 public:
  MemReader(SimWorld::Impl* world, ReaderState* state)
      : world_(world), state_(state), ops_(OpsFor(state->topic)) {}
  ~MemReader() override {
    std::lock_guard<std::mutex> lock(world_->mu);
    if (!state_->proc->killed) state_->deleted = true;
    world_->Notify();
  }
  bool Take(void* sample, std::chrono::nanoseconds timeout, SampleInfo* info) override {
    std::unique_lock<std::mutex> lock(world_->mu);
    world_->CheckAlive(state_->proc);
    if (timeout.count() > 0) {
      world_->Wait(lock, state_->proc, world_->now + timeout,
                   [this] { return !state_->queue.empty() || state_->woken; });
      state_->woken = false;
    }
    if (state_->queue.empty()) return false;
    const ReaderState::Entry e = state_->queue.front();
    state_->queue.pop_front();
    ops_.assign(sample, e.sample.get());
    if (info != nullptr) {
      *info = SampleInfo{std::chrono::nanoseconds::zero(), e.writer, e.participant};
    }
    world_->Notify();  // room for a blocked writer
    return true;
  }
  int TakeAll(Each each, void* context, int max) override {
    std::vector<ReaderState::Entry> taken;
    {
      std::lock_guard<std::mutex> lock(world_->mu);
      world_->CheckAlive(state_->proc);
      while (!state_->queue.empty() && static_cast<int>(taken.size()) < max) {
        taken.push_back(state_->queue.front());
        state_->queue.pop_front();
      }
      if (!taken.empty()) world_->Notify();
    }
    // Outside the lock: `each` may use the bus.
    for (const auto& e : taken) {
      each(e.sample.get(), SampleInfo{{}, e.writer, e.participant}, context);
    }
    return static_cast<int>(taken.size());
  }
  void Wake() override {
    std::lock_guard<std::mutex> lock(world_->mu);
    state_->woken = true;
    world_->Notify();
  }
  int matched() const override {
    std::lock_guard<std::mutex> lock(world_->mu);
    world_->CheckAlive(state_->proc);
    int n = 0;
    for (const auto& w : world_->writers) n += world_->Matched(*w, *state_) ? 1 : 0;
    return n;
  }
  int alive_writers() const override {
    std::lock_guard<std::mutex> lock(world_->mu);
    world_->CheckAlive(state_->proc);
    int n = 0;
    for (const auto& w : world_->writers) {
      n += world_->Matched(*w, *state_) && world_->Alive(*w) ? 1 : 0;
    }
    return n;
  }

 private:
  SimWorld::Impl* world_;
  ReaderState* state_;
  TypeOps ops_;
};

class SimClock final : public Clock {
 public:
  SimClock(SimWorld::Impl* world, const Proc* proc) : world_(world), proc_(proc) {}
  TimePoint Now() const override {
    std::lock_guard<std::mutex> lock(world_->mu);
    return world_->now;
  }
  void SleepUntil(TimePoint deadline) override {
    std::unique_lock<std::mutex> lock(world_->mu);
    world_->Wait(lock, proc_, deadline, [] { return false; });
  }

 private:
  SimWorld::Impl* world_;
  const Proc* proc_;
};

class MemBus final : public Joined {
 public:
  MemBus(SimWorld::Impl* world, Proc* proc) : world_(world), proc_(proc), clock_(world, proc) {}
  ~MemBus() override {
    std::lock_guard<std::mutex> lock(world_->mu);
    proc_->closed = true;
    world_->Notify();
  }
  std::unique_ptr<UntypedWriter> CreateWriter(TopicId topic, const WriterOptions& o) override {
    std::lock_guard<std::mutex> lock(world_->mu);
    world_->CheckAlive(proc_);
    auto w = std::make_unique<WriterState>();
    w->proc = proc_;
    w->topic = topic;
    w->id = world_->next_id++;
    w->strength = o.ownership_strength;
    WriterState* state = w.get();
    world_->writers.push_back(std::move(w));
    world_->Notify();
    return std::make_unique<MemWriter>(world_, state);
  }
  std::unique_ptr<UntypedReader> CreateReader(TopicId topic) override {
    std::lock_guard<std::mutex> lock(world_->mu);
    world_->CheckAlive(proc_);
    auto r = std::make_unique<ReaderState>();
    r->proc = proc_;
    r->topic = topic;
    r->id = world_->next_id++;
    // Transient local: each matched writer's last sample, held to the reader's depth as what
    // comes later is.
    const TopicQos& qos = QosOf(topic);
    for (const auto& w : world_->writers) {
      if (w->last && world_->Matched(*w, *r)) {
        r->queue.push_back({w->last, w->id, ProcId(w->proc)});
      }
    }
    while (r->queue.size() > static_cast<std::size_t>(qos.reader_depth)) r->queue.pop_front();
    ReaderState* state = r.get();
    world_->readers.push_back(std::move(r));
    world_->Notify();
    return std::make_unique<MemReader>(world_, state);
  }
  Clock& clock() override { return clock_; }
  const std::string& run_id() const override { return proc_->run_id; }
  bool stop_requested() const override {
    std::lock_guard<std::mutex> lock(world_->mu);
    return proc_->stop;
  }
  bool secured() const override { return world_->settings.secured; }
  // Every other process of the world, of any run; a killed one left after its participant's
  // lease, one whose bus is gone at once (it said it was leaving).
  std::vector<Participant> Participants() const override {
    std::lock_guard<std::mutex> lock(world_->mu);
    std::vector<Participant> out;
    for (const auto& p : world_->procs) {
      if (p.get() == proc_) continue;
      const bool lease_ended =
          p->killed && world_->now - p->killed_at >= world_->settings.participant_lease;
      // Named as a process's participant over Fast DDS ("roadrig plant run t1"), and read the same.
      Participant seen = ParticipantNamed(ParticipantName("roadrig " + p->name, p->run_id));
      seen.left = lease_ended || (p->closed && !p->killed);
      seen.lease_ended = lease_ended;
      out.push_back(std::move(seen));
    }
    return out;
  }

 private:
  SimWorld::Impl* world_;
  Proc* proc_;
  SimClock clock_;
};

}  // namespace

SimWorld::SimWorld(SimSettings settings) : impl_(std::make_unique<Impl>(settings)) {}

SimWorld::~SimWorld() { JoinAll(); }

std::unique_ptr<Joined> SimWorld::Join(const std::string& process, const std::string& run_id,
                                       bool realtime) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  auto p = std::make_unique<Proc>();
  p->name = process;
  p->run_id = run_id;
  p->realtime = realtime;
  Proc* proc = p.get();
  impl_->procs.push_back(std::move(p));
  return std::make_unique<MemBus>(impl_.get(), proc);
}

void SimWorld::Spawn(const std::string& process, std::function<int()> body) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  ++impl_->actors;
  impl_->Notify();
  impl_->threads.emplace_back([this, process, body = std::move(body)] {
    int code = 137;
    try {
      code = body();
    } catch (const ProcessKilled&) {
      code = 137;
    }
    std::lock_guard<std::mutex> l(impl_->mu);
    impl_->codes[process] = code;
    --impl_->actors;
    impl_->Notify();
  });
}

std::map<std::string, int> SimWorld::JoinAll() {
  std::vector<std::thread> threads;
  {
    std::lock_guard<std::mutex> lock(impl_->mu);
    threads.swap(impl_->threads);
  }
  for (std::thread& t : threads) t.join();
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->codes;
}

void SimWorld::Hold() {
  std::lock_guard<std::mutex> lock(impl_->mu);
  ++impl_->holds;
}

void SimWorld::Release() {
  std::lock_guard<std::mutex> lock(impl_->mu);
  --impl_->holds;
  impl_->Notify();  // every waiter registers again; the last to block moves the clock
}

void SimWorld::Kill(const std::string& process) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  for (const auto& p : impl_->procs) {
    if (p->name == process && !p->killed && !p->closed) {
      p->killed = true;
      p->killed_at = impl_->now;
    }
  }
  impl_->Notify();
}

void SimWorld::Sever(const std::string& a, const std::string& b, bool later_joins_too) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  for (const auto& p : impl_->procs) {
    for (const auto& q : impl_->procs) {
      if (p->name == a && q->name == b && !p->closed && !q->closed) {
        impl_->severed.insert({p.get(), q.get()});
        impl_->severed.insert({q.get(), p.get()});
      }
    }
  }
  if (later_joins_too) {
    impl_->severed_names.insert({a, b});
    impl_->severed_names.insert({b, a});
  }
  impl_->Notify();
}

void SimWorld::Stop(const std::string& process) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  for (const auto& p : impl_->procs) {
    if (p->name == process) p->stop = true;
  }
  impl_->Notify();
}

TimePoint SimWorld::Now() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->now;
}

void SimWorld::SleepUntil(TimePoint t) {
  std::unique_lock<std::mutex> lock(impl_->mu);
  impl_->Wait(lock, nullptr, t, [] { return false; });
}

}  // namespace roadrig::runtime
