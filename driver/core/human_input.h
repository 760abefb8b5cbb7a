#pragma once
// The input side of a human driver: a person at a game controller or steering wheel (Linux evdev)
// or, as a fallback, at a terminal keyboard. Turns input events into a steering-wheel angle and a
// road-wheel angle delta [rad], plus an "engaged" flag (the person has taken over).
//
// Pure: no I/O, no clock, no system header, and nothing throws: the same events give the same
// angles. Its per-step calls (Apply, AdvanceTo, Key, Tick) allocate nothing; DecodeKeys and
// DecodeEventRecords return vectors. The devices, event files and the raw terminal are
// driver/node/human_devices.h's.
//
// Signs: delta_rad is meant for the plant, whose road-wheel angle is left positive. The keyboard
// follows that convention (left arrow = positive). A device axis maps as its raw value does:
// normalized is +1 at the axis maximum, and evdev wheels and sticks report ABS_X growing to the
// right, so such a device needs `invert = true` for left-positive angles.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace roadrig::driver {

/// The few Linux input ABI values this code needs, as the project's own constants (a core
/// includes no system header). They equal linux/input.h's EV_SYN, EV_KEY, EV_ABS, SYN_REPORT,
/// ABS_X, ABS_MAX, KEY_MAX and BTN_SOUTH: driver/node/human_devices.cc static_asserts that.
inline constexpr std::uint16_t kEvSyn = 0x00;
inline constexpr std::uint16_t kEvKey = 0x01;
inline constexpr std::uint16_t kEvAbs = 0x03;
inline constexpr std::uint16_t kSynReport = 0;
inline constexpr int kAbsX = 0x00;
inline constexpr int kAbsMax = 0x3f;
inline constexpr int kKeyMax = 0x2ff;
inline constexpr int kBtnSouth = 0x130;

/// One input event, as linux/input.h struct input_event, with the time in integer nanoseconds
/// (the kernel's timestamp: microsecond resolution).
struct InputEvent {
  std::int64_t time_ns = 0;
  std::uint16_t type = 0;  ///< EV_ABS, EV_KEY, EV_SYN, ...
  std::uint16_t code = 0;  ///< ABS_X, BTN_SOUTH, SYN_REPORT, ...
  std::int32_t value = 0;  ///< axis position; for keys 1 press, 0 release, 2 auto-repeat
  friend bool operator==(const InputEvent&, const InputEvent&) = default;
};

/// One raw record as the kernel writes it (struct input_event in its native layout: the time as
/// seconds and microseconds in longs, then type, code, value; 24 bytes on 64-bit Linux). A
/// recording (`cat /dev/input/eventN > file`) is these records end to end.
/// driver/node/human_devices.cc static_asserts that the layout is the kernel's.
struct EventRecord {
  long sec;   // NOLINT(google-runtime-int): the kernel ABI's type
  long usec;  // NOLINT(google-runtime-int)
  std::uint16_t type;
  std::uint16_t code;
  std::int32_t value;
};
/// The size of one EventRecord in a recording [bytes].
inline constexpr std::size_t kEventRecordBytes = sizeof(EventRecord);

/// The event of a record. Real-time safe.
InputEvent FromRecord(const EventRecord& record);
/// The record of an event: the time truncated to whole microseconds (floor, so that a time
/// before the epoch still has microseconds in [0, 1e6)). Real-time safe.
EventRecord ToRecord(const InputEvent& event);

/// Decodes a recording given as bytes: appends its events to *events. False, with `error`
/// giving the byte offset, when the last record is cut short (then nothing is appended).
bool DecodeEventRecords(std::string_view bytes, std::vector<InputEvent>* events,
                        std::string* error);
/// The bytes of a recording of `events` (what DecodeEventRecords reads).
std::string EncodeEventRecords(const std::vector<InputEvent>& events);

/// How one absolute axis maps to [-1, 1], in the device's raw units.
struct AxisCalibration {
  int code = kAbsX;     ///< the evdev axis (ABS_*)
  int min = -32768;     ///< raw value at full deflection to the negative side
  int max = 32767;      ///< raw value at full deflection to the positive side
  int center = 0;       ///< raw value at rest
  int deadzone = 0;     ///< raw distance from center that still reads 0
  bool invert = false;  ///< flip the sign of the normalized position
  /// driver_node::EvdevDevice::Open replaces min and max by the device's own range (EVIOCGABS) and
  /// sets center to its midpoint; deadzone and invert are kept.
  bool range_from_device = false;
};

/// Everything a human driver's input needs. Validate with CheckHumanInputParams.
struct HumanInputParams {
  AxisCalibration axis;
  double wheel_range_rad = 0.0;   ///< steering-wheel angle at full deflection (450 deg = 7.854)
  double steering_ratio = 0.0;    ///< steering-wheel angle / road-wheel angle [-]
  int engage_button = kBtnSouth;  ///< a press toggles engaged (evdev KEY_* / BTN_* code)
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

}  // namespace roadrig::driver
