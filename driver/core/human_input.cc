#include "driver/core/human_input.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace roadrig::driver {

namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr std::int64_t kNsPerUs = 1'000;

bool PositiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

}  // namespace

InputEvent FromRecord(const EventRecord& record) {
  return {static_cast<std::int64_t>(record.sec) * kNsPerS +
              static_cast<std::int64_t>(record.usec) * kNsPerUs,
          record.type, record.code, record.value};
}

EventRecord ToRecord(const InputEvent& event) {
  // Floor division, so that a time before the epoch still has microseconds in [0, 1e6).
  std::int64_t sec = event.time_ns / kNsPerS;
  std::int64_t rest_ns = event.time_ns % kNsPerS;
  if (rest_ns < 0) {
    sec -= 1;
    rest_ns += kNsPerS;
  }
  EventRecord record{};
  record.sec = static_cast<decltype(record.sec)>(sec);
  record.usec = static_cast<decltype(record.usec)>(rest_ns / kNsPerUs);
  record.type = event.type;
  record.code = event.code;
  record.value = event.value;
  return record;
}

bool DecodeEventRecords(std::string_view bytes, std::vector<InputEvent>* events,
                        std::string* error) {
  const std::size_t whole = bytes.size() / kEventRecordBytes;
  if (bytes.size() % kEventRecordBytes != 0) {
    *error = "the last record, at byte " + std::to_string(whole * kEventRecordBytes) +
             ", is cut short (" + std::to_string(bytes.size() % kEventRecordBytes) + " of " +
             std::to_string(kEventRecordBytes) + " bytes)";
    return false;
  }
  events->reserve(events->size() + whole);
  for (std::size_t i = 0; i < whole; ++i) {
    EventRecord record{};
    std::memcpy(&record, bytes.data() + i * kEventRecordBytes, kEventRecordBytes);
    events->push_back(FromRecord(record));
  }
  return true;
}

std::string EncodeEventRecords(const std::vector<InputEvent>& events) {
  std::string bytes(events.size() * kEventRecordBytes, '\0');
  for (std::size_t i = 0; i < events.size(); ++i) {
    const EventRecord record = ToRecord(events[i]);
    std::memcpy(bytes.data() + i * kEventRecordBytes, &record, kEventRecordBytes);
  }
  return bytes;
}

std::string CheckAxisCalibration(const AxisCalibration& a) {
  if (a.code < 0 || a.code > kAbsMax) {
    return "axis.code: " + std::to_string(a.code) + " is not an absolute axis (0.." +
           std::to_string(kAbsMax) + ")";
  }
  if (a.min >= a.max) {
    return "axis: min (" + std::to_string(a.min) + ") must be below max (" + std::to_string(a.max) +
           ")";
  }
  if (a.center < a.min || a.center > a.max) {
    return "axis.center: " + std::to_string(a.center) + " is outside [min, max] = [" +
           std::to_string(a.min) + ", " + std::to_string(a.max) + "]";
  }
  if (a.deadzone < 0) return "axis.deadzone: " + std::to_string(a.deadzone) + " is negative";
  // The deadzone must leave travel on every side that has any, or that side would divide by 0.
  const std::int64_t above = std::int64_t{a.max} - a.center;
  const std::int64_t below = std::int64_t{a.center} - a.min;
  const std::int64_t shorter =
      (above == 0 || below == 0) ? std::max(above, below) : std::min(above, below);
  if (a.deadzone >= shorter) {
    return "axis.deadzone: " + std::to_string(a.deadzone) + " leaves no travel: it must be below " +
           std::to_string(shorter) + " (the shorter side of the centre)";
  }
  return "";
}

std::string CheckHumanInputParams(const HumanInputParams& p) {
  if (std::string axis = CheckAxisCalibration(p.axis); !axis.empty()) return axis;
  if (!PositiveFinite(p.wheel_range_rad)) return "wheel_range_rad must be finite and positive";
  if (!PositiveFinite(p.steering_ratio)) return "steering_ratio must be finite and positive";
  if (p.engage_button < 0 || p.engage_button > kKeyMax) {
    return "engage_button: " + std::to_string(p.engage_button) + " is not a key code (0.." +
           std::to_string(kKeyMax) + ")";
  }
  if (!PositiveFinite(p.keyboard_rate_rad_per_s)) {
    return "keyboard_rate_rad_per_s must be finite and positive";
  }
  if (!std::isfinite(p.keyboard_return_rad_per_s) || p.keyboard_return_rad_per_s < 0.0) {
    return "keyboard_return_rad_per_s must be finite and not negative";
  }
  if (!PositiveFinite(p.keyboard_hold_s)) return "keyboard_hold_s must be finite and positive";
  return "";
}

double NormalizeAxis(const AxisCalibration& a, std::int32_t value) {
  // 64-bit: value - center cannot overflow.
  const std::int64_t v = std::clamp<std::int64_t>(value, a.min, a.max);
  const std::int64_t offset = v - a.center;
  const std::int64_t magnitude = offset < 0 ? -offset : offset;
  if (magnitude <= a.deadzone) return 0.0;
  // The travel beyond the deadzone, scaled to [0, 1]: 0 at its edge, 1 at the end of the side.
  const std::int64_t side =
      offset > 0 ? std::int64_t{a.max} - a.center : std::int64_t{a.center} - a.min;
  const double n =
      static_cast<double>(magnitude - a.deadzone) / static_cast<double>(side - a.deadzone);
  return (offset < 0) != a.invert ? -n : n;
}

void SteeringInput::Apply(const InputEvent& event) {
  if (event.type == kEvAbs && event.code == params_.axis.code) {
    normalized_ = NormalizeAxis(params_.axis, event.value);
  } else if (event.type == kEvKey && event.code == params_.engage_button && event.value == 1) {
    engaged_ = !engaged_;
  }
}

void EventReplay::AdvanceTo(std::int64_t t_ns, SteeringInput* input) {
  if (events_.empty()) return;
  const std::int64_t t0 = events_.front().time_ns;
  while (next_ < events_.size() && events_[next_].time_ns - t0 <= t_ns) {
    input->Apply(events_[next_]);
    ++next_;
  }
}

std::int64_t EventReplay::next_due_ns() const {
  if (done()) return std::numeric_limits<std::int64_t>::max();
  return events_[next_].time_ns - events_.front().time_ns;
}

std::vector<int> DecodeKeys(std::string_view bytes) {
  std::vector<int> keys;
  std::size_t i = 0;
  while (i < bytes.size()) {
    const char c = bytes[i++];
    if (c == '\x1b') {
      if (i >= bytes.size()) break;  // a lone ESC
      const char kind = bytes[i];
      if (kind != '[' && kind != 'O') continue;  // ESC + a key (Alt): skip the ESC only
      ++i;
      // CSI: parameter bytes 0x30-0x3f, intermediates 0x20-0x2f, then one final byte
      // (ESC [ 1 ; 5 D is Ctrl-Left: still left). SS3 (ESC O) has the final byte only.
      if (kind == '[') {
        while (i < bytes.size() && bytes[i] >= 0x20 && bytes[i] <= 0x3f) ++i;
      }
      if (i >= bytes.size()) break;
      const char final_byte = bytes[i++];
      if (final_byte == 'D') keys.push_back(kKeyLeft);
      if (final_byte == 'C') keys.push_back(kKeyRight);
      continue;
    }
    switch (c) {
      case 'a':
      case 'A':
        keys.push_back(kKeyLeft);
        break;
      case 'd':
      case 'D':
        keys.push_back(kKeyRight);
        break;
      case ' ':
        keys.push_back(kKeyCentre);
        break;
      case 'e':
      case 'E':
        keys.push_back(kKeyEngage);
        break;
      case 'q':
      case 'Q':
        keys.push_back(kKeyQuit);
        break;
      default:
        break;
    }
  }
  return keys;
}

void KeyboardSteering::Key(int key) {
  switch (key) {
    case kKeyLeft:
    case kKeyRight:
      direction_ = key == kKeyLeft ? 1 : -1;
      hold_left_s_ = params_.keyboard_hold_s;
      break;
    case kKeyCentre:
      wheel_angle_rad_ = 0.0;
      direction_ = 0;
      hold_left_s_ = 0.0;
      break;
    case kKeyEngage:
      engaged_ = !engaged_;
      break;
    case kKeyQuit:
      quit_ = true;
      break;
    default:
      break;
  }
}

void KeyboardSteering::Tick(double dt_s) {
  if (!(dt_s > 0.0)) return;
  const double range = params_.wheel_range_rad;
  // The held part of the step turns the wheel...
  const double held = direction_ != 0 ? std::min(dt_s, hold_left_s_) : 0.0;
  if (held > 0.0) {
    wheel_angle_rad_ = std::clamp(
        wheel_angle_rad_ + direction_ * params_.keyboard_rate_rad_per_s * held, -range, range);
    hold_left_s_ -= held;
  }
  if (hold_left_s_ <= 0.0) {
    direction_ = 0;
    hold_left_s_ = 0.0;
  }
  // ...the rest lets it return to the centre, without overshoot.
  const double rest = dt_s - held;
  if (rest > 0.0) {
    const double step = params_.keyboard_return_rad_per_s * rest;
    wheel_angle_rad_ = std::abs(wheel_angle_rad_) <= step
                           ? 0.0
                           : wheel_angle_rad_ - std::copysign(step, wheel_angle_rad_);
  }
}

}  // namespace roadrig::driver
