#include "plant/node/plant_node.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "idl/header.h"
#include "idl/producer.h"
#include "idl/status.h"
#include "plant/node/adapters.h"
#include "plant/node/step_buffer.h"

namespace roadrig::plant_node {

namespace {

using namespace std::chrono_literals;

// The exchange source of the distributed plant: publishes the state it has reached, then blocks
// for the road and driver samples of the step it is asked for.
class TopicSource final : public plant::ExchangeSource {
 public:
  TopicSource(const plant::Model& model, const node::NodeOptions& options,
              std::int64_t exchange_step_ns, transport::Writer<msg::VehicleState>* state,
              transport::Reader<msg::RoadSample>* road,
              transport::Reader<msg::DriverCommand>* driver,
              transport::Writer<msg::Progress>* progress, node::StatusReporter* status)
      : model_(model),
        options_(options),
        step_ns_(exchange_step_ns),
        state_(state),
        road_(road),
        driver_(driver),
        progress_(progress),
        status_(status),
        roads_(4096),
        drivers_(4096) {}

  plant::InputSample Sample(long long k, double /*t_k*/,
                            const plant::StateVector& latest) override {
    if (!error_.empty()) return last_;
    if (node::StopRequested()) {  // checked every step, not only while waiting
      error_ = "stopped";
      return last_;
    }
    const auto step = static_cast<std::uint64_t>(k);
    // The integration since the last sample is this process's compute time of a step.
    if (k >= 1) status_->EndStep(step);
    // Communicate first: the state of step k - 1 (the closed-loop driver answers it with k).
    if (k >= 1) PublishState(step - 1, latest);
    if (!Await(step)) return last_;
    last_ = ToInputSample(*roads_.Get(step), *drivers_.Get(step));
    roads_.ReleaseBefore(step);
    drivers_.ReleaseBefore(step);
    status_->BeginStep();
    return last_;
  }

  bool ok() const override { return error_.empty(); }

  /// The state of the last step, after the loop, and the progress to it.
  void PublishFinal(std::uint64_t step, const plant::StateVector& x) {
    PublishState(step, x);
    if (error_.empty() && step % node::kProgressEvery != 0) PublishProgress(step);
  }

  const std::string& error() const { return error_; }

 private:
  void PublishState(std::uint64_t step, const plant::StateVector& x) {
    plant::Inputs in{last_.delta_rad, last_.u_m, last_.ud_m_per_s};
    plant::Outputs y;
    plant::CalcOutputs(model_, x, in, &y);
    const plant::StepSample s{static_cast<std::int64_t>(step), 0.0, x, in, y};
    const msg::VehicleState v =
        ToVehicleState(s, msg::MakeHeader(options_.run_id, step, step_ns_, msg::kRolePlant));
    // Back-pressure from a slow monitor blocks here; a write that times out is tried again while
    // the readers are there.
    while (!state_->Write(v)) {
      // A reader that died holds the history until its participant's lease ends; a vanished
      // input peer is found sooner by its liveliness.
      if (PeerVanished(step)) return;
      if (node::StopRequested() || state_->matched() == 0) {
        error_ = "cannot publish the state of step " + std::to_string(step) +
                 (state_->matched() == 0 ? ": its readers are gone" : "");
        return;
      }
    }
    if (step % node::kProgressEvery == 0) PublishProgress(step);
  }

  // Keep last 1: never blocks on a reader.
  void PublishProgress(std::uint64_t step) {
    msg::Progress p;
    p.header(msg::MakeHeader(options_.run_id, step, step_ns_, msg::kRolePlant));
    progress_->Write(p);
  }

  template <class Sample>
  void Admit(const Sample& s, StepBuffer<Sample>* buffer, const char* topic) {
    if (msg::RunId(s.header()) != options_.run_id) {
      error_ = std::string(topic) + ": a sample of run '" + msg::RunId(s.header()) + "'";
      return;
    }
    // Lockstep never advances on bad data: a sample that is not a number ends the run, named.
    if (const std::string bad = NonFiniteField(s); !bad.empty()) {
      error_ = std::string(topic) + ": step " + std::to_string(s.header().step()) + ": " + bad +
               " is not a finite number; not integrated";
      return;
    }
    const Admission a = buffer->Put(s.header().step(), s);
    if (a == Admission::kStale || a == Admission::kDuplicate) {
      std::fprintf(stderr, "roadrig plant: %s: step %llu %s, not integrated\n", topic,
                   static_cast<unsigned long long>(s.header().step()),
                   a == Admission::kStale ? "from the past" : "twice");
    } else if (a == Admission::kTooFar) {
      error_ = std::string(topic) + ": step " + std::to_string(s.header().step()) +
               " is beyond the window";
    }
  }

  // Blocks until road and driver samples of `step` are held, a peer vanished, or the timeout.
  bool Await(std::uint64_t step) {
    auto last_progress = std::chrono::steady_clock::now();
    const auto timeout = std::chrono::duration<double>(options_.peer_timeout_s);
    for (;;) {
      // Take only what the step needs: samples beyond it stay in the DDS history, whose bounded
      // size is what holds the producers back (back-pressure).
      if (!error_.empty()) return false;
      const bool have_road = roads_.Get(step) != nullptr;
      const bool have_driver = drivers_.Get(step) != nullptr;
      if (have_road && have_driver) return true;
      if (node::StopRequested()) {
        error_ = "stopped";
        return false;
      }
      // A vanished peer ends the run, named: its writer's liveliness (200 ms lease, DDS_NOTES.md)
      // is lost, or its participant is gone.
      if (PeerVanished(step)) return false;
      if (std::chrono::steady_clock::now() - last_progress > timeout) {
        error_ = std::string("no ") + (have_road ? "driver" : "road") + " sample for step " +
                 std::to_string(step) + " within " + std::to_string(options_.peer_timeout_s) + " s";
        return false;
      }
      // Block on whichever is missing (a WaitSet inside Take), 100 ms at a time; the samples of a
      // writer arrive in order, so what is taken is never beyond the step.
      if (!have_road) {
        msg::RoadSample s;
        if (road_->Take(&s, 100ms)) {
          Admit(s, &roads_, "road");
          last_progress = std::chrono::steady_clock::now();
        }
      } else {
        msg::DriverCommand s;
        if (driver_->Take(&s, 100ms)) {
          Admit(s, &drivers_, "driver");
          last_progress = std::chrono::steady_clock::now();
        }
      }
    }
  }

  // A road or driver whose writer lost liveliness (200 ms lease) after it was alive, for longer
  // than the grace of node::VanishWatch.
  bool PeerVanished(std::uint64_t step) {
    const bool road_gone = road_watch_.Vanished(road_->alive_writers());
    const bool driver_gone = driver_watch_.Vanished(driver_->alive_writers());
    const char* gone = road_gone ? "road" : driver_gone ? "driver" : nullptr;
    if (gone == nullptr) return false;
    error_ = std::string("the ") + gone +
             " process vanished (its writer lost liveliness) at step " + std::to_string(step);
    return true;
  }

  const plant::Model& model_;
  const node::NodeOptions& options_;
  std::int64_t step_ns_;
  transport::Writer<msg::VehicleState>* state_;
  transport::Reader<msg::RoadSample>* road_;
  transport::Reader<msg::DriverCommand>* driver_;
  transport::Writer<msg::Progress>* progress_;
  node::StatusReporter* status_;
  StepBuffer<msg::RoadSample> roads_;
  StepBuffer<msg::DriverCommand> drivers_;
  plant::InputSample last_;
  std::string error_;
  node::VanishWatch road_watch_;
  node::VanishWatch driver_watch_;
};

int Fail(const std::string& what) {
  std::fprintf(stderr, "roadrig plant: failed: %s\n", what.c_str());
  return 1;
}

}  // namespace

int RunPlantNode(const node::NodeOptions& options, const PlantRun& run) {
  node::InstallStopHandlers();
  const long long steps = plant::WholeSteps(run.duration_s, run.exchange_step_s);
  const auto step_ns = static_cast<std::int64_t>(std::llround(run.exchange_step_s * 1e9));
  std::string error;
  auto bus = node::JoinBus(options, "roadrig plant", &error);
  if (!bus) return Fail(error);
  auto control = node::Control::Create(bus.get(), msg::kRolePlant, run.parameter_hash,
                                       static_cast<std::uint64_t>(steps), step_ns,
                                       msg::kReadsRoad | msg::kReadsDriver, &error);
  auto state = transport::Writer<msg::VehicleState>::Create(bus.get(), &error);
  auto metrics = transport::Writer<msg::RunMetrics>::Create(bus.get(), &error);
  auto road = transport::Reader<msg::RoadSample>::Create(bus.get(), &error);
  auto driver = transport::Reader<msg::DriverCommand>::Create(bus.get(), &error);
  auto progress = transport::Writer<msg::Progress>::Create(bus.get(), &error);
  auto status = node::StatusReporter::Create(bus.get(), msg::kRolePlant, step_ns, &error);
  if (!control || !state || !metrics || !road || !driver || !progress || !status) {
    return Fail(error);
  }

  // Start-up barrier: every peer ready with our parameter hash, in any start order.
  control->Announce(node::kReady);
  status->Set(node::kStatusReady);
  const auto barrier = std::chrono::milliseconds(std::llround(options.barrier_timeout_s * 1000));
  const bool ok =
      run.wait_for_monitor
          ? control->WaitFor({msg::kRoleRoad, msg::kRoleDriver, msg::kRoleMonitor}, node::kReady,
                             barrier, &error)
          : control->WaitFor({msg::kRoleRoad, msg::kRoleDriver}, node::kReady, barrier, &error);
  // The error first (the moment it is known), then the abort, whose flush takes a moment.
  const auto abort = [&control, &status](const std::string& what) {
    const int code = Fail(what);
    status->Set(node::kStatusFailed);
    control->Announce(node::kAbort);
    return code;
  };
  if (!ok) return abort("start-up barrier: " + error);
  // Every process that reads the state topic must be matched before the first state goes out.
  const int state_readers = control->Readers(msg::kReadsState);
  if (!state->WaitForReaders(state_readers, barrier)) {
    return abort("start-up barrier: " + std::to_string(state->matched()) + " of " +
                 std::to_string(state_readers) + " readers of the state topic matched");
  }
  const int progress_readers = control->Readers(msg::kReadsProgress);
  if (!progress->WaitForReaders(progress_readers, barrier)) {
    return abort("start-up barrier: " + std::to_string(progress->matched()) + " of " +
                 std::to_string(progress_readers) + " readers of the progress topic matched");
  }
  control->Announce(node::kStart);
  status->Set(node::kStatusRunning);

  const auto loop_start = std::chrono::steady_clock::now();
  TopicSource source(*run.model, options, step_ns, state.get(), road.get(), driver.get(),
                     progress.get(), status.get());
  const plant::SimulationResult result = plant::SimulateSampled(
      *run.model, source, run.duration_s, run.exchange_step_s, run.integration);
  if (!source.error().empty() || !result.ok) {
    return abort(!source.error().empty() ? source.error() : result.error);
  }
  status->EndStep(static_cast<std::uint64_t>(steps));  // the last step's integration
  source.PublishFinal(static_cast<std::uint64_t>(steps), result.final_state);
  metrics->Write(ToRunMetrics(
      result.metrics, msg::MakeHeader(options.run_id, static_cast<std::uint64_t>(steps), step_ns,
                                      msg::kRolePlant)));
  state->Flush(5s);
  progress->Flush(5s);
  metrics->Flush(5s);
  // Done (every state of 0..N published) before the end, so the monitor hears it first.
  status->Set(node::kStatusDone, static_cast<std::uint64_t>(steps) + 1);
  status->Flush();
  control->Announce(node::kEnd);
  // Let the peers hear the end before the participant goes.
  control->Pump(200ms, &error);
  const double loop_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
  std::printf(
      "roadrig plant: run %s done, %lld exchange steps, lockstep loop %.3f s (%.0f steps/s)\n",
      options.run_id.c_str(), steps, loop_s, static_cast<double>(steps) / loop_s);
  return 0;
}

}  // namespace roadrig::plant_node
