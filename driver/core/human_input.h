#pragma once
// The input side of a human driver: a person at a game controller or steering wheel (Linux evdev)
// or, as a fallback, at a terminal keyboard. Turns raw input events into a steering-wheel angle
// and a road-wheel angle delta [rad], plus an "engaged" flag (the person has taken over).
//
// Two halves. The pure half (AxisCalibration to KeyboardSteering) does no I/O, takes no clock and
// throws nothing: the same events give the same angles. Its per-step calls (Apply, AdvanceTo,
// Key, Tick) allocate nothing; DecodeKeys returns a vector. The edge half (event files,
// EvdevDevice, RawTerminal) wraps the Linux calls.
//
// Signs: delta_rad is meant for the plant, whose road-wheel angle is left positive. The keyboard
// follows that convention (left arrow = positive). A device axis maps as its raw value does:
// normalized is +1 at the axis maximum, and evdev wheels and sticks report ABS_X growing to the
// right, so such a device needs `invert = true` for left-positive angles.

#include <linux/input.h>
#include <termios.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace roadrig::driver {

// ---------------------------------------------------------------------------------------------
// Pure half

/// One input event, as linux/input.h struct input_event, with the time in integer nanoseconds
/// (the kernel's timestamp: microsecond resolution).
struct InputEvent {
  std::int64_t time_ns = 0;
  std::uint16_t type = 0;  ///< EV_ABS, EV_KEY, EV_SYN, ...
  std::uint16_t code = 0;  ///< ABS_X, BTN_SOUTH, SYN_REPORT, ...
  std::int32_t value = 0;  ///< axis position; for keys 1 press, 0 release, 2 auto-repeat
  friend bool operator==(const InputEvent&, const InputEvent&) = default;
};

/// How one absolute axis maps to [-1, 1], in the device's raw units.
struct AxisCalibration {
  int code = ABS_X;     ///< the evdev axis (ABS_*)
  int min = -32768;     ///< raw value at full deflection to the negative side
  int max = 32767;      ///< raw value at full deflection to the positive side
  int center = 0;       ///< raw value at rest
  int deadzone = 0;     ///< raw distance from center that still reads 0
  bool invert = false;  ///< flip the sign of the normalized position
  /// EvdevDevice::Open replaces min and max by the device's own range (EVIOCGABS) and sets center
  /// to its midpoint; deadzone and invert are kept.
  bool range_from_device = false;
};

/// Everything a human driver's input needs. Validate with CheckHumanInputParams.
struct HumanInputParams {
  AxisCalibration axis;
  double wheel_range_rad = 0.0;   ///< steering-wheel angle at full deflection (450 deg = 7.854)
  double steering_ratio = 0.0;    ///< steering-wheel angle / road-wheel angle [-]
  int engage_button = BTN_SOUTH;  ///< a press toggles engaged (evdev KEY_* / BTN_* code)
  double keyboard_rate_rad_per_s = 3.0;    ///< wheel angle speed while an arrow key is held
  double keyboard_return_rad_per_s = 2.0;  ///< speed back to centre when no key is held
  /// How long a key press counts as held [s]: terminals send auto-repeated presses, never a
  /// release, so a key is held until this long after its last press.
  double keyboard_hold_s = 0.15;
};

/// Checks the calibration: min < max, min <= center <= max, 0 <= deadzone < the shorter
/// non-empty side (center - min or max - center). Empty when usable, else the reason.
std::string CheckAxisCalibration(const AxisCalibration& axis);

/// Checks the calibration and the rest: finite positive range, ratio, keyboard rate and hold,
/// finite non-negative return rate, codes within linux/input.h. Empty when usable, else the
/// reason, naming the field.
std::string CheckHumanInputParams(const HumanInputParams& p);

/// The normalized position [-1, 1] of raw axis value `value`: (value - center) / (max - center)
/// above the centre, (value - center) / (center - min) below, clamped. Inside the deadzone it is
/// 0; outside, the remaining travel is rescaled to [0, 1] so the output is continuous at the edge
/// of the deadzone. Negated when asked. `axis` must pass CheckAxisCalibration. Real-time safe.
double NormalizeAxis(const AxisCalibration& axis, std::int32_t value);

/// A device's steering state, driven by its input events. Real-time safe: no allocation, no
/// clock, no I/O.
class SteeringInput {
 public:
  /// `params` must pass CheckHumanInputParams. Starts centred and not engaged.
  explicit SteeringInput(const HumanInputParams& params) : params_(params) {}

  /// An EV_ABS event of the calibrated axis sets the position; an EV_KEY press (value 1) of the
  /// engage button toggles engaged. Everything else (releases, auto-repeat, other axes, EV_SYN)
  /// is ignored.
  void Apply(const InputEvent& event);

  /// The axis position [-1, 1] (NormalizeAxis of the last axis value).
  double normalized() const { return normalized_; }
  /// Steering-wheel angle [rad]: normalized * wheel_range_rad.
  double wheel_angle_rad() const { return normalized_ * params_.wheel_range_rad; }
  /// Road-wheel angle [rad]: wheel angle / steering_ratio.
  double delta_rad() const { return wheel_angle_rad() / params_.steering_ratio; }
  /// Whether the person has taken over (toggled by the engage button).
  bool engaged() const { return engaged_; }

 private:
  HumanInputParams params_;
  double normalized_ = 0.0;
  bool engaged_ = false;
};

/// Replays recorded events against simulation time: event i is due at its time minus the time of
/// the first event. Events are applied in their recorded order and each exactly once.
class EventReplay {
 public:
  explicit EventReplay(std::vector<InputEvent> events) : events_(std::move(events)) {}

  /// Applies every not yet applied event due at or before t_ns [ns since the first event], in
  /// order, stopping at the first that is not due. Going back in time applies nothing.
  /// Real-time safe.
  void AdvanceTo(std::int64_t t_ns, SteeringInput* input);

  /// The time [ns since the first event] at which the next event is due, or INT64_MAX when all
  /// have been applied (the next input change, for a stepper that must not step past one).
  std::int64_t next_due_ns() const;
  /// True when every event has been applied.
  bool done() const { return next_ == events_.size(); }

 private:
  std::vector<InputEvent> events_;
  std::size_t next_ = 0;
};

/// Terminal keys understood by KeyboardSteering; DecodeKeys produces them.
enum KeyboardKey : int {
  kKeyLeft = 1,  ///< ESC [ D, ESC O D, 'a'
  kKeyRight,     ///< ESC [ C, ESC O C, 'd'
  kKeyCentre,    ///< ' '
  kKeyEngage,    ///< 'e': toggle engaged
  kKeyQuit,      ///< 'q'
};

/// The keys in bytes read from a terminal in non-canonical mode, in order; letters in either
/// case. Other bytes and escape sequences are skipped. Stateless: an escape sequence split
/// between two reads is lost (a terminal writes each sequence at once).
std::vector<int> DecodeKeys(std::string_view bytes);

/// Steering by keyboard: an arrow key turns the wheel at keyboard_rate_rad_per_s for
/// keyboard_hold_s after its last press, then the wheel returns to the centre at
/// keyboard_return_rad_per_s. Left positive; clamped to +-wheel_range_rad. Real-time safe.
class KeyboardSteering {
 public:
  /// `params` must pass CheckHumanInputParams. Starts centred, not engaged.
  explicit KeyboardSteering(const HumanInputParams& params) : params_(params) {}

  /// One key press (a KeyboardKey). The opposite arrow takes over at once; centre puts the wheel
  /// straight and releases the hold. Unknown keys are ignored.
  void Key(int key);
  /// Moves the wheel on by dt_s [s] (>= 0). A hold that ends within the step turns for the held
  /// part and returns for the rest.
  void Tick(double dt_s);

  double wheel_angle_rad() const { return wheel_angle_rad_; }
  /// Road-wheel angle [rad]: wheel angle / steering_ratio.
  double delta_rad() const { return wheel_angle_rad_ / params_.steering_ratio; }
  bool engaged() const { return engaged_; }
  /// True once 'q' was pressed.
  bool quit() const { return quit_; }

 private:
  HumanInputParams params_;
  double wheel_angle_rad_ = 0.0;
  int direction_ = 0;         // +1 left, -1 right, 0 none
  double hold_left_s_ = 0.0;  // how much longer the current direction counts as held
  bool engaged_ = false;
  bool quit_ = false;
};

// ---------------------------------------------------------------------------------------------
// Edge half: files and devices

/// Reads a recording of raw struct input_event records, as `cat /dev/input/eventN > file` writes
/// them (native layout: sizeof(struct input_event), 24 bytes on 64-bit Linux). Throws
/// std::runtime_error naming the file, and the byte offset, when it cannot be read or its last
/// record is cut short.
std::vector<InputEvent> ReadEventFile(const std::string& path);

/// Writes events in the layout ReadEventFile reads (times truncated to whole microseconds).
/// Replaces the file. Throws std::runtime_error naming the file on failure.
void WriteEventFile(const std::string& path, const std::vector<InputEvent>& events);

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
  /// axis->range_from_device, fills axis->min, max and center from the device and checks the
  /// result. False with the reason, naming the path, in *error on failure.
  bool Open(const std::string& path, AxisCalibration* axis, std::string* error);

  /// The open file descriptor, or -1.
  int fd() const { return fd_; }
  /// The device's name (EVIOCGNAME), e.g. "Logitech G29 Driving Force Racing Wheel".
  const std::string& name() const { return name_; }

  /// The axis's current position as a synthetic EV_ABS event (evdev only reports changes, so
  /// call this once after Open). Time from CLOCK_MONOTONIC. False with the reason on failure.
  bool ReadAxisState(InputEvent* event, std::string* error) const;

  /// Replaces *out by every event available now, without blocking (none when there are none).
  /// After a kernel buffer overrun (SYN_DROPPED) the events up to the next SYN_REPORT are
  /// dropped and replaced by the axis's current state. False with the reason when the device
  /// fails (e.g. unplugged: ENODEV).
  bool Read(std::vector<InputEvent>* out, std::string* error);

 private:
  void Close();

  int fd_ = -1;
  int axis_code_ = ABS_X;
  bool dropping_ = false;  // inside a SYN_DROPPED gap
  std::string path_;
  std::string name_;
};

/// Puts a terminal into non-canonical, no-echo mode with non-blocking reads (VMIN = VTIME = 0)
/// for KeyboardSteering; signals (Ctrl-C) still work. Restores the saved mode when destroyed.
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

}  // namespace roadrig::driver
