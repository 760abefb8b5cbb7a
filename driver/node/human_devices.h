#pragma once
// The Linux edge of a human driver's input: recordings of evdev events on disk, a live evdev
// device (/dev/input/eventN) and the raw terminal of the keyboard fallback. The logic these feed
// (calibration, decoding, replay, keyboard steering) is driver/core/human_input.h, pure; this is
// only the system calls around it.

#include <termios.h>

#include <string>
#include <vector>

#include "driver/core/human_input.h"

namespace roadrig::driver_node {

/// Reads a recording of raw struct input_event records, as `cat /dev/input/eventN > file` writes
/// them (native layout: driver::EventRecord, 24 bytes on 64-bit Linux). Throws
/// runtime::Error naming the file, and the byte offset, when it cannot be read or its last
/// record is cut short.
std::vector<driver::InputEvent> ReadEventFile(const std::string& path);

/// Writes events in the layout ReadEventFile reads (times truncated to whole microseconds).
/// Replaces the file. Throws runtime::Error naming the file on failure.
void WriteEventFile(const std::string& path, const std::vector<driver::InputEvent>& events);

/// A live evdev device (/dev/input/eventN), opened non-blocking. The caller poll()s fd() and
/// calls Read when it is readable; nothing here blocks or spins.
class EvdevDevice {
 public:
  EvdevDevice() = default;
  ~EvdevDevice();
  EvdevDevice(const EvdevDevice&) = delete;
  EvdevDevice& operator=(const EvdevDevice&) = delete;

  /// Opens `path` (closing any device open before) and checks that it is an evdev device with
  /// the absolute axis axis->code. Event times are switched to CLOCK_MONOTONIC. When
  /// axis->range_from_device, fills axis->min, max and center from the device (EVIOCGABS) and
  /// checks the result. False with the reason, naming the path, in *error on failure.
  bool Open(const std::string& path, driver::AxisCalibration* axis, std::string* error);

  /// The open file descriptor, or -1.
  int fd() const { return fd_; }
  /// The device's name (EVIOCGNAME), e.g. "Logitech G29 Driving Force Racing Wheel".
  const std::string& name() const { return name_; }

  /// The axis's current position as a synthetic EV_ABS event (evdev only reports changes, so
  /// call this once after Open). Time from CLOCK_MONOTONIC. False with the reason on failure.
  bool ReadAxisState(driver::InputEvent* event, std::string* error) const;

  /// Replaces *out by every event available now, without blocking (none when there are none).
  /// After a kernel buffer overrun (SYN_DROPPED) the events up to the next SYN_REPORT are
  /// dropped and replaced by the axis's current state. False with the reason when the device
  /// fails (e.g. unplugged: ENODEV).
  bool Read(std::vector<driver::InputEvent>* out, std::string* error);

 private:
  void Close();

  int fd_ = -1;
  int axis_code_ = driver::kAbsX;
  bool dropping_ = false;  // inside a SYN_DROPPED gap
  std::string path_;
  std::string name_;
};

/// Puts a terminal into non-canonical, no-echo mode with non-blocking reads (VMIN = VTIME = 0)
/// for driver::KeyboardSteering; signals (Ctrl-C) still work. Restores the saved mode when
/// destroyed.
class RawTerminal {
 public:
  RawTerminal() = default;
  ~RawTerminal();
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;

  /// Switches `fd` (e.g. STDIN_FILENO). False with the reason when fd is not a terminal or its
  /// mode cannot be changed. The fd stays the caller's: it is not closed.
  bool Open(int fd, std::string* error);

 private:
  void Restore();

  int fd_ = -1;
  termios saved_{};  // the mode at Open
};

}  // namespace roadrig::driver_node
