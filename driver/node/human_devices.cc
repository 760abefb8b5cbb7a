#include "driver/node/human_devices.h"

#include <fcntl.h>
#include <linux/input.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstddef>
#include <cstring>
#include <ctime>
#include <string_view>
#include <utility>

#include "runtime/bus.h"

namespace roadrig::driver_node {

// driver/core keeps its own copies of the Linux input ABI values it needs (a core includes no
// system header): they must be the kernel's.
static_assert(driver::kEvSyn == EV_SYN);
static_assert(driver::kEvKey == EV_KEY);
static_assert(driver::kEvAbs == EV_ABS);
static_assert(driver::kSynReport == SYN_REPORT);
static_assert(driver::kAbsX == ABS_X);
static_assert(driver::kAbsMax == ABS_MAX);
static_assert(driver::kKeyMax == KEY_MAX);
static_assert(driver::kBtnSouth == BTN_SOUTH);
// And driver::EventRecord is struct input_event, byte for byte.
static_assert(sizeof(driver::EventRecord) == sizeof(struct input_event));
static_assert(offsetof(driver::EventRecord, sec) == offsetof(struct input_event, input_event_sec));
static_assert(offsetof(driver::EventRecord, usec) ==
              offsetof(struct input_event, input_event_usec));
static_assert(offsetof(driver::EventRecord, type) == offsetof(struct input_event, type));
static_assert(offsetof(driver::EventRecord, code) == offsetof(struct input_event, code));
static_assert(offsetof(driver::EventRecord, value) == offsetof(struct input_event, value));
static_assert(sizeof(driver::EventRecord{}.sec) == sizeof(input_event{}.input_event_sec));
static_assert(sizeof(driver::EventRecord{}.usec) == sizeof(input_event{}.input_event_usec));

namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;

std::string ErrnoText(int err) { return std::strerror(err); }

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

std::vector<driver::InputEvent> ReadEventFile(const std::string& path) {
  FdGuard file(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (file.fd() < 0) {
    throw runtime::Error("event file " + path + ": cannot open: " + ErrnoText(errno));
  }
  std::string bytes;
  char chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::read(file.fd(), chunk, sizeof(chunk));
    if (n < 0) {
      if (errno == EINTR) continue;
      throw runtime::Error("event file " + path + ": read error at byte " +
                           std::to_string(bytes.size()) + ": " + ErrnoText(errno));
    }
    if (n == 0) break;
    bytes.append(chunk, static_cast<std::size_t>(n));
  }
  std::vector<driver::InputEvent> events;
  std::string error;
  if (!driver::DecodeEventRecords(bytes, &events, &error)) {
    throw runtime::Error("event file " + path + ": " + error);
  }
  return events;
}

void WriteEventFile(const std::string& path, const std::vector<driver::InputEvent>& events) {
  const std::string bytes = driver::EncodeEventRecords(events);
  FdGuard file(::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
  if (file.fd() < 0) {
    throw runtime::Error("event file " + path + ": cannot create: " + ErrnoText(errno));
  }
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(file.fd(), bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw runtime::Error("event file " + path + ": write error at byte " + std::to_string(done) +
                           ": " + ErrnoText(errno));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(file.Release()) != 0) {
    throw runtime::Error("event file " + path + ": close failed: " + ErrnoText(errno));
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

bool EvdevDevice::Open(const std::string& path, driver::AxisCalibration* axis, std::string* error) {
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
    if (std::string bad = driver::CheckAxisCalibration(*axis); !bad.empty()) {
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

bool EvdevDevice::ReadAxisState(driver::InputEvent* event, std::string* error) const {
  input_absinfo info{};
  if (fd_ < 0 || ::ioctl(fd_, EVIOCGABS(axis_code_), &info) < 0) {
    *error = "input device " + path_ + ": EVIOCGABS(" + std::to_string(axis_code_) +
             "): " + (fd_ < 0 ? std::string("not open") : ErrnoText(errno));
    return false;
  }
  *event = {MonotonicNowNs(), EV_ABS, static_cast<std::uint16_t>(axis_code_), info.value};
  return true;
}

bool EvdevDevice::Read(std::vector<driver::InputEvent>* out, std::string* error) {
  out->clear();
  if (fd_ < 0) {
    *error = "input device: not open";
    return false;
  }
  driver::EventRecord raw[64];  // struct input_event, as the static_asserts above check
  for (;;) {
    const ssize_t n = ::read(fd_, raw, sizeof(raw));
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) return true;  // all read
      *error = "input device " + path_ + " (" + name_ + "): read: " + ErrnoText(errno);
      return false;
    }
    if (n == 0 || static_cast<std::size_t>(n) % driver::kEventRecordBytes != 0) {
      *error = "input device " + path_ + ": read returned " + std::to_string(n) +
               " bytes, not whole events";
      return false;
    }
    for (std::size_t i = 0; i < static_cast<std::size_t>(n) / driver::kEventRecordBytes; ++i) {
      const driver::InputEvent event = driver::FromRecord(raw[i]);
      if (event.type == EV_SYN && event.code == SYN_DROPPED) {
        dropping_ = true;
        continue;
      }
      if (dropping_) {
        // The kernel lost events: skip to the end of the frame, then ask for the state.
        if (event.type != EV_SYN || event.code != SYN_REPORT) continue;
        dropping_ = false;
        driver::InputEvent state;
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

}  // namespace roadrig::driver_node
