#include "driver/core/human_input.h"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstring>
#include <ctime>
#include <limits>
#include <stdexcept>

namespace roadrig::driver {

namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr std::int64_t kNsPerUs = 1'000;
constexpr std::size_t kRecordBytes = sizeof(struct input_event);

std::string ErrnoText(int err) { return std::strerror(err); }

bool PositiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

InputEvent FromRaw(const struct input_event& raw) {
  return {static_cast<std::int64_t>(raw.input_event_sec) * kNsPerS +
              static_cast<std::int64_t>(raw.input_event_usec) * kNsPerUs,
          raw.type, raw.code, raw.value};
}

struct input_event ToRaw(const InputEvent& event) {
  // Floor division, so that a time before the epoch still has microseconds in [0, 1e6).
  std::int64_t sec = event.time_ns / kNsPerS;
  std::int64_t rest_ns = event.time_ns % kNsPerS;
  if (rest_ns < 0) {
    sec -= 1;
    rest_ns += kNsPerS;
  }
  struct input_event raw {};
  raw.input_event_sec = static_cast<decltype(raw.input_event_sec)>(sec);
  raw.input_event_usec = static_cast<decltype(raw.input_event_usec)>(rest_ns / kNsPerUs);
  raw.type = event.type;
  raw.code = event.code;
  raw.value = event.value;
  return raw;
}

std::int64_t MonotonicNowNs() {
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * kNsPerS + now.tv_nsec;
}

// Closes a descriptor on every path out of a function, unless released.
class FdGuard {
 public:
  explicit FdGuard(int fd) : fd_(fd) {}
  ~FdGuard() {
    if (fd_ >= 0) ::close(fd_);
  }
  FdGuard(const FdGuard&) = delete;
  FdGuard& operator=(const FdGuard&) = delete;
  int fd() const { return fd_; }
  int Release() { return std::exchange(fd_, -1); }

 private:
  int fd_;
};

}  // namespace

std::string CheckAxisCalibration(const AxisCalibration& a) {
  if (a.code < 0 || a.code > ABS_MAX) {
    return "axis.code: " + std::to_string(a.code) + " is not an absolute axis (0.." +
           std::to_string(ABS_MAX) + ")";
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
  if (p.engage_button < 0 || p.engage_button > KEY_MAX) {
    return "engage_button: " + std::to_string(p.engage_button) + " is not a key code (0.." +
           std::to_string(KEY_MAX) + ")";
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
  if (event.type == EV_ABS && event.code == params_.axis.code) {
    normalized_ = NormalizeAxis(params_.axis, event.value);
  } else if (event.type == EV_KEY && event.code == params_.engage_button && event.value == 1) {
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

std::vector<InputEvent> ReadEventFile(const std::string& path) {
  FdGuard file(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (file.fd() < 0) {
    throw std::runtime_error("event file " + path + ": cannot open: " + ErrnoText(errno));
  }
  std::vector<char> bytes;
  char chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::read(file.fd(), chunk, sizeof(chunk));
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("event file " + path + ": read error at byte " +
                               std::to_string(bytes.size()) + ": " + ErrnoText(errno));
    }
    if (n == 0) break;
    bytes.insert(bytes.end(), chunk, chunk + n);
  }
  const std::size_t whole = bytes.size() / kRecordBytes;
  if (bytes.size() % kRecordBytes != 0) {
    throw std::runtime_error("event file " + path + ": the last record, at byte " +
                             std::to_string(whole * kRecordBytes) + ", is cut short (" +
                             std::to_string(bytes.size() % kRecordBytes) + " of " +
                             std::to_string(kRecordBytes) + " bytes)");
  }
  std::vector<InputEvent> events;
  events.reserve(whole);
  for (std::size_t i = 0; i < whole; ++i) {
    struct input_event raw {};
    std::memcpy(&raw, bytes.data() + i * kRecordBytes, kRecordBytes);
    events.push_back(FromRaw(raw));
  }
  return events;
}

void WriteEventFile(const std::string& path, const std::vector<InputEvent>& events) {
  std::vector<char> bytes(events.size() * kRecordBytes);
  for (std::size_t i = 0; i < events.size(); ++i) {
    const struct input_event raw = ToRaw(events[i]);
    std::memcpy(bytes.data() + i * kRecordBytes, &raw, kRecordBytes);
  }
  FdGuard file(::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
  if (file.fd() < 0) {
    throw std::runtime_error("event file " + path + ": cannot create: " + ErrnoText(errno));
  }
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(file.fd(), bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("event file " + path + ": write error at byte " +
                               std::to_string(done) + ": " + ErrnoText(errno));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(file.Release()) != 0) {
    throw std::runtime_error("event file " + path + ": close failed: " + ErrnoText(errno));
  }
}

EvdevDevice::~EvdevDevice() { Close(); }

void EvdevDevice::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  dropping_ = false;
  name_.clear();
  path_.clear();
}

bool EvdevDevice::Open(const std::string& path, AxisCalibration* axis, std::string* error) {
  Close();
  const std::string what = "input device " + path;
  if (axis->code < 0 || axis->code > ABS_MAX) {
    *error = what + ": axis code " + std::to_string(axis->code) + " is not an absolute axis";
    return false;
  }
  FdGuard file(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (file.fd() < 0) {
    *error = what + ": cannot open: " + ErrnoText(errno);
    return false;
  }
  char name[256] = {};
  if (::ioctl(file.fd(), EVIOCGNAME(sizeof(name) - 1), name) < 0) {
    *error = what + ": not an evdev device (EVIOCGNAME: " + ErrnoText(errno) + ")";
    return false;
  }
  // Does the device have the axis at all? (EVIOCGABS answers for any axis of a device with one.)
  constexpr std::size_t kBitsPerWord = sizeof(unsigned long) * CHAR_BIT;
  unsigned long abs_bits[(ABS_MAX + kBitsPerWord) / kBitsPerWord] = {};
  if (::ioctl(file.fd(), EVIOCGBIT(EV_ABS, sizeof(abs_bits)), abs_bits) < 0) {
    *error = what + ": EVIOCGBIT(EV_ABS): " + ErrnoText(errno);
    return false;
  }
  const auto code = static_cast<std::size_t>(axis->code);
  if (((abs_bits[code / kBitsPerWord] >> (code % kBitsPerWord)) & 1UL) == 0) {
    *error = what + " (" + name + ") has no absolute axis " + std::to_string(axis->code);
    return false;
  }
  // Monotonic timestamps: a recording is not bent by a wall-clock step.
  int clock = CLOCK_MONOTONIC;
  if (::ioctl(file.fd(), EVIOCSCLOCKID, &clock) < 0) {
    *error = what + ": EVIOCSCLOCKID: " + ErrnoText(errno);
    return false;
  }
  if (axis->range_from_device) {
    input_absinfo info{};
    if (::ioctl(file.fd(), EVIOCGABS(axis->code), &info) < 0) {
      *error = what + ": EVIOCGABS(" + std::to_string(axis->code) + "): " + ErrnoText(errno);
      return false;
    }
    axis->min = info.minimum;
    axis->max = info.maximum;
    axis->center = static_cast<int>(info.minimum + (std::int64_t{info.maximum} - info.minimum) / 2);
    if (std::string bad = CheckAxisCalibration(*axis); !bad.empty()) {
      *error = what + " (" + name + "): the device's range does not fit: " + bad;
      return false;
    }
  }
  fd_ = file.Release();
  axis_code_ = axis->code;
  path_ = path;
  name_ = name;
  return true;
}

bool EvdevDevice::ReadAxisState(InputEvent* event, std::string* error) const {
  input_absinfo info{};
  if (fd_ < 0 || ::ioctl(fd_, EVIOCGABS(axis_code_), &info) < 0) {
    *error = "input device " + path_ + ": EVIOCGABS(" + std::to_string(axis_code_) +
             "): " + (fd_ < 0 ? std::string("not open") : ErrnoText(errno));
    return false;
  }
  *event = {MonotonicNowNs(), EV_ABS, static_cast<std::uint16_t>(axis_code_), info.value};
  return true;
}

bool EvdevDevice::Read(std::vector<InputEvent>* out, std::string* error) {
  out->clear();
  if (fd_ < 0) {
    *error = "input device: not open";
    return false;
  }
  struct input_event raw[64];
  for (;;) {
    const ssize_t n = ::read(fd_, raw, sizeof(raw));
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) return true;  // all read
      *error = "input device " + path_ + " (" + name_ + "): read: " + ErrnoText(errno);
      return false;
    }
    if (n == 0 || static_cast<std::size_t>(n) % kRecordBytes != 0) {
      *error = "input device " + path_ + ": read returned " + std::to_string(n) +
               " bytes, not whole events";
      return false;
    }
    for (std::size_t i = 0; i < static_cast<std::size_t>(n) / kRecordBytes; ++i) {
      const InputEvent event = FromRaw(raw[i]);
      if (event.type == EV_SYN && event.code == SYN_DROPPED) {
        dropping_ = true;
        continue;
      }
      if (dropping_) {
        // The kernel lost events: skip to the end of the frame, then ask for the state.
        if (event.type != EV_SYN || event.code != SYN_REPORT) continue;
        dropping_ = false;
        InputEvent state;
        if (!ReadAxisState(&state, error)) return false;
        state.time_ns = event.time_ns;
        out->push_back(state);
        continue;
      }
      out->push_back(event);
    }
  }
}

RawTerminal::~RawTerminal() { Restore(); }

void RawTerminal::Restore() {
  if (fd_ >= 0) ::tcsetattr(fd_, TCSANOW, &saved_);
  fd_ = -1;
}

bool RawTerminal::Open(int fd, std::string* error) {
  Restore();
  const std::string what = "fd " + std::to_string(fd);
  if (::isatty(fd) == 0) {
    *error = what + " is not a terminal: " + ErrnoText(errno);
    return false;
  }
  termios mode{};
  if (::tcgetattr(fd, &mode) != 0) {
    *error = what + ": tcgetattr: " + ErrnoText(errno);
    return false;
  }
  const termios saved = mode;
  // Bytes as they are typed, not echoed, and read() returns at once with what there is.
  mode.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
  mode.c_cc[VMIN] = 0;
  mode.c_cc[VTIME] = 0;
  if (::tcsetattr(fd, TCSANOW, &mode) != 0) {
    *error = what + ": tcsetattr: " + ErrnoText(errno);
    return false;
  }
  fd_ = fd;
  saved_ = saved;
  return true;
}

}  // namespace roadrig::driver
