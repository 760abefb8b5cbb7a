#include "plant/node/plant_loop.h"

#include <utility>

#include "runtime/log.h"

namespace roadrig::plant_node {

namespace {

void WriteLoopLine(const LoopLine& l, std::uint64_t dropped, const std::string& run_id) {
  if (dropped > 0) log::Warn("({} lines of the plant's loop lost: its log was full)", dropped);
  if (l.suppressed > 0) log::Warn("({} more like the next not shown)", l.suppressed);
  switch (l.kind) {
    case LoopLine::kMissed:
      log::Warn("deadline of step {} missed by {} us", l.step, l.number);
      break;
    case LoopLine::kHeld:
      log::Warn("event at step {}: {} held (its sample was missing or refused)", l.step, l.topic);
      break;
    case LoopLine::kForeignRun:
      log::Warn("{}: a sample of run '{}' refused (this is run '{}')", l.topic, l.run_id.data(),
                run_id);
      break;
    case LoopLine::kLateArrival:
      log::Warn("{}: step {} arrived after its deadline (the step was held)", l.topic, l.step);
      break;
    case LoopLine::kSwitchArrival:
      log::Info(
          "{}: step {} of the new owner came after the step was integrated from the one before "
          "(the switch of drivers; a late arrival, not refused)",
          l.topic, l.step);
      break;
    case LoopLine::kConflict:
      log::Warn(
          "{}: step {}: two different samples (two writers, or one that changed its mind); "
          "neither integrated, the input policy covers the step, counted as a conflict",
          l.topic, l.step);
      break;
    case LoopLine::kUnadmitted:
      log::Warn(
          "{}: step {} from a writer this run did not admit (participant {:016x}: not the {} "
          "that joined at the start, another run's or a stray publisher); refused, counted as "
          "foreign, never integrated",
          l.topic, l.step, static_cast<std::uint64_t>(l.number), l.topic);
      break;
    case LoopLine::kRefused:
      log::Warn("{}: step {}: {}; refused, not integrated", l.topic, l.step,
                RefusalText(l.refusal));
      break;
    case LoopLine::kFromThePast:
      log::Warn("{}: step {}: from the past (step {} is due); refused, not integrated", l.topic,
                l.step, l.due);
      break;
    case LoopLine::kBeyondWindow:
      log::Warn("{}: step {}: beyond the window of 4096 steps; refused, not integrated", l.topic,
                l.step);
      break;
    case LoopLine::kPeer:
      log::Warn("event at step {}: {} (wall {} ns)", l.step, l.topic, l.number);
      break;
  }
}

}  // namespace

LoopLog::LoopLog(std::string run_id)
    : run_id_(std::move(run_id)), log_([this](const LoopLine& l, std::uint64_t dropped) {
        WriteLoopLine(l, dropped, run_id_);
      }) {}

}  // namespace roadrig::plant_node
