// driver/core human input, pure: axis calibration, the engage toggle, recordings decoded from
// bytes and replayed against simulation time, and the keyboard fallback. No device, file or
// terminal here (tests/driver/node/human_devices_test.cc has those).

#include "driver/core/human_input.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace roadrig::driver {
namespace {

// Codes the core does not name, with linux/input.h's values (any distinct codes would do here).
constexpr int kAbsY = 0x01;
constexpr int kAbsZ = 0x02;
constexpr int kAbsRz = 0x05;
constexpr int kBtnTrigger = 0x120;
constexpr int kBtnEast = 0x131;
constexpr std::uint16_t kEvMsc = 0x04;
constexpr std::uint16_t kMscScan = 0x04;

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

HumanInputParams Params() {
  HumanInputParams p;
  p.axis = {kAbsX, -1000, 1000, 0, 0, false};
  p.wheel_range_rad = 7.854;  // 450 deg
  p.steering_ratio = 15.708;
  return p;
}

InputEvent Abs(std::int64_t t_ns, int code, std::int32_t value) {
  return {t_ns, kEvAbs, static_cast<std::uint16_t>(code), value};
}
InputEvent KeyEvent(std::int64_t t_ns, int code, std::int32_t value) {
  return {t_ns, kEvKey, static_cast<std::uint16_t>(code), value};
}
InputEvent Syn(std::int64_t t_ns) { return {t_ns, kEvSyn, kSynReport, 0}; }

// ---------------------------------------------------------------------------------------------
// Parameters and calibration

TEST(CheckAxisCalibration, AcceptsUsableAndNamesWhatIsWrong) {
  EXPECT_EQ(CheckAxisCalibration({kAbsX, -32768, 32767, 0, 4000, false}), "");
  EXPECT_EQ(CheckAxisCalibration({kAbsZ, 0, 255, 0, 10, false}), "");  // a pedal: centre at min
  EXPECT_TRUE(Contains(CheckAxisCalibration({kAbsX, 100, 100, 100, 0, false}), "min"));
  EXPECT_TRUE(Contains(CheckAxisCalibration({kAbsX, 0, 100, 101, 0, false}), "axis.center"));
  EXPECT_TRUE(Contains(CheckAxisCalibration({kAbsX, 0, 100, 50, -1, false}), "axis.deadzone"));
  // The deadzone must leave travel on the shorter side (here 10 below the centre).
  EXPECT_EQ(CheckAxisCalibration({kAbsX, 0, 100, 10, 9, false}), "");
  EXPECT_TRUE(Contains(CheckAxisCalibration({kAbsX, 0, 100, 10, 10, false}), "axis.deadzone"));
  EXPECT_TRUE(Contains(CheckAxisCalibration({kAbsMax + 1, 0, 100, 50, 0, false}), "axis.code"));
}

TEST(CheckHumanInputParams, NamesTheBadField) {
  EXPECT_EQ(CheckHumanInputParams(Params()), "");
  EXPECT_NE(CheckHumanInputParams(HumanInputParams{}), "");  // range and ratio must be given
  HumanInputParams p = Params();
  p.steering_ratio = 0.0;
  EXPECT_TRUE(Contains(CheckHumanInputParams(p), "steering_ratio"));
  p = Params();
  p.wheel_range_rad = -1.0;
  EXPECT_TRUE(Contains(CheckHumanInputParams(p), "wheel_range_rad"));
  p = Params();
  p.keyboard_return_rad_per_s = std::nan("");
  EXPECT_TRUE(Contains(CheckHumanInputParams(p), "keyboard_return_rad_per_s"));
  p = Params();
  p.axis.deadzone = 1000;
  EXPECT_TRUE(Contains(CheckHumanInputParams(p), "axis.deadzone"));
}

TEST(NormalizeAxis, FullScaleOnEachSideAndClamped) {
  const AxisCalibration a;  // the evdev default: -32768..32767 about 0
  EXPECT_EQ(NormalizeAxis(a, 0), 0.0);
  EXPECT_EQ(NormalizeAxis(a, 32767), 1.0);
  EXPECT_EQ(NormalizeAxis(a, -32768), -1.0);
  EXPECT_DOUBLE_EQ(NormalizeAxis(a, 16384), 16384.0 / 32767.0);
  EXPECT_DOUBLE_EQ(NormalizeAxis(a, -16384), -0.5);
  const AxisCalibration narrow{kAbsX, -100, 100, 0, 0, false};
  EXPECT_EQ(NormalizeAxis(narrow, 500), 1.0);
  EXPECT_EQ(NormalizeAxis(narrow, -500), -1.0);
  EXPECT_EQ(NormalizeAxis(narrow, INT32_MIN), -1.0);  // no overflow in value - center
  EXPECT_EQ(NormalizeAxis(narrow, INT32_MAX), 1.0);
}

TEST(NormalizeAxis, AsymmetricCentreScalesEachSideByItsOwnTravel) {
  const AxisCalibration a{kAbsX, 0, 1000, 400, 0, false};
  EXPECT_EQ(NormalizeAxis(a, 400), 0.0);
  EXPECT_DOUBLE_EQ(NormalizeAxis(a, 700), 0.5);    // 300 of 600 above
  EXPECT_DOUBLE_EQ(NormalizeAxis(a, 100), -0.75);  // 300 of 400 below
  EXPECT_EQ(NormalizeAxis(a, 1000), 1.0);
  EXPECT_EQ(NormalizeAxis(a, 0), -1.0);
}

TEST(NormalizeAxis, DeadzoneReadsZeroAndTheOutputStaysContinuous) {
  const AxisCalibration a{kAbsX, -100, 100, 0, 10, false};
  for (int v = -10; v <= 10; ++v) EXPECT_EQ(NormalizeAxis(a, v), 0.0) << v;
  // Rescaled: the first count outside the deadzone is one step of the remaining 90, not 0.11.
  EXPECT_DOUBLE_EQ(NormalizeAxis(a, 11), 1.0 / 90.0);
  EXPECT_DOUBLE_EQ(NormalizeAxis(a, -11), -1.0 / 90.0);
  EXPECT_DOUBLE_EQ(NormalizeAxis(a, 55), 0.5);
  EXPECT_EQ(NormalizeAxis(a, 100), 1.0);
  EXPECT_EQ(NormalizeAxis(a, -100), -1.0);
  // No jump anywhere: one count never moves the output by more than one step of 1/90.
  for (int v = -100; v < 100; ++v) {
    EXPECT_LE(std::abs(NormalizeAxis(a, v + 1) - NormalizeAxis(a, v)), 1.0 / 90.0 + 1e-15) << v;
  }
}

TEST(NormalizeAxis, InvertFlipsTheSign) {
  const AxisCalibration a{kAbsX, 0, 1000, 400, 20, true};
  const AxisCalibration plain{kAbsX, 0, 1000, 400, 20, false};
  EXPECT_EQ(NormalizeAxis(a, 1000), -1.0);
  EXPECT_EQ(NormalizeAxis(a, 0), 1.0);
  EXPECT_DOUBLE_EQ(NormalizeAxis(a, 700), -NormalizeAxis(plain, 700));
  EXPECT_EQ(NormalizeAxis(a, 410), 0.0);
  EXPECT_FALSE(std::signbit(NormalizeAxis(a, 400)));  // a plain 0, not -0
}

// ---------------------------------------------------------------------------------------------
// SteeringInput

TEST(SteeringInput, TheCalibratedAxisSetsWheelAngleAndDelta) {
  SteeringInput s(Params());
  EXPECT_EQ(s.delta_rad(), 0.0);
  s.Apply(Abs(0, kAbsX, 1000));
  EXPECT_EQ(s.normalized(), 1.0);
  EXPECT_DOUBLE_EQ(s.wheel_angle_rad(), 7.854);
  EXPECT_DOUBLE_EQ(s.delta_rad(), 0.5);  // 7.854 / 15.708
  s.Apply(Abs(0, kAbsX, -250));
  EXPECT_DOUBLE_EQ(s.wheel_angle_rad(), -0.25 * 7.854);
  EXPECT_DOUBLE_EQ(s.delta_rad(), -0.125);
  // Another axis, a key with the axis's number, a sync: all ignored.
  s.Apply(Abs(0, kAbsY, 1000));
  s.Apply(KeyEvent(0, kAbsX, 1));
  s.Apply(Syn(0));
  EXPECT_DOUBLE_EQ(s.delta_rad(), -0.125);
  EXPECT_FALSE(s.engaged());
}

TEST(SteeringInput, EachPressOfTheEngageButtonToggles) {
  SteeringInput s(Params());
  EXPECT_FALSE(s.engaged());
  s.Apply(KeyEvent(0, kBtnSouth, 1));
  EXPECT_TRUE(s.engaged());
  s.Apply(KeyEvent(0, kBtnSouth, 2));  // auto-repeat
  s.Apply(KeyEvent(0, kBtnSouth, 0));  // release
  EXPECT_TRUE(s.engaged());
  s.Apply(KeyEvent(0, kBtnEast, 1));  // another button
  s.Apply(Abs(0, kBtnSouth, 1));      // an axis with the button's number
  EXPECT_TRUE(s.engaged());
  s.Apply(KeyEvent(0, kBtnSouth, 1));
  EXPECT_FALSE(s.engaged());
  HumanInputParams p = Params();
  p.engage_button = kBtnTrigger;
  SteeringInput other(p);
  other.Apply(KeyEvent(0, kBtnSouth, 1));
  EXPECT_FALSE(other.engaged());
  other.Apply(KeyEvent(0, kBtnTrigger, 1));
  EXPECT_TRUE(other.engaged());
}

// ---------------------------------------------------------------------------------------------
// Event records (a recording given as bytes)

TEST(EventRecords, RoundTrip) {
  const std::vector<InputEvent> written = {Abs(1'700'000'000'123'456'000, kAbsX, -32768),
                                           Syn(1'700'000'000'123'456'000),
                                           KeyEvent(1'700'000'001'000'000'000, kBtnSouth, 1),
                                           Abs(999'000, kAbsRz, 2'000'000'000),
                                           {-1'500'000, kEvMsc, kMscScan, -7}};
  const std::string bytes = EncodeEventRecords(written);
  EXPECT_EQ(bytes.size(), written.size() * kEventRecordBytes);
  std::vector<InputEvent> read;
  std::string error;
  ASSERT_TRUE(DecodeEventRecords(bytes, &read, &error)) << error;
  EXPECT_EQ(read, written);
  read.clear();
  ASSERT_TRUE(DecodeEventRecords(EncodeEventRecords({}), &read, &error)) << error;
  EXPECT_TRUE(read.empty());
}

TEST(EventRecords, DecodeTheKernelsLayout) {
  // What `cat /dev/input/eventN > file` stores: the raw structs, 24 bytes each on 64-bit Linux
  // (driver/node checks EventRecord against struct input_event).
  if constexpr (sizeof(long) == 8) {  // NOLINT(google-runtime-int)
    EXPECT_EQ(kEventRecordBytes, 24u);
  }
  EventRecord raw[2] = {};
  raw[0].sec = 1700000000;
  raw[0].usec = 250001;
  raw[0].type = kEvAbs;
  raw[0].code = kAbsX;
  raw[0].value = -1234;
  raw[1].sec = 1700000001;
  raw[1].usec = 0;
  raw[1].type = kEvKey;
  raw[1].code = kBtnSouth;
  raw[1].value = 1;
  std::vector<InputEvent> events;
  std::string error;
  ASSERT_TRUE(DecodeEventRecords(std::string_view(reinterpret_cast<const char*>(raw), sizeof(raw)),
                                 &events, &error))
      << error;
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0], Abs(1'700'000'000'250'001'000, kAbsX, -1234));
  EXPECT_EQ(events[1], KeyEvent(1'700'000'001'000'000'000, kBtnSouth, 1));
  // A time before the epoch keeps its microseconds in [0, 1e6).
  const EventRecord before = ToRecord({-1'500'000, kEvSyn, kSynReport, 0});
  EXPECT_EQ(before.sec, -1);
  EXPECT_EQ(before.usec, 998'500);
}

TEST(EventRecords, ACutShortLastRecordNamesItsOffset) {
  std::string bytes = EncodeEventRecords({Abs(0, kAbsX, 1), Syn(0)});
  bytes += "0123456789";
  std::vector<InputEvent> events;
  std::string error;
  EXPECT_FALSE(DecodeEventRecords(bytes, &events, &error));
  EXPECT_TRUE(Contains(error, "at byte " + std::to_string(2 * kEventRecordBytes))) << error;
  EXPECT_TRUE(Contains(error, "10 of " + std::to_string(kEventRecordBytes))) << error;
  EXPECT_TRUE(events.empty());
}

// ---------------------------------------------------------------------------------------------
// EventReplay

constexpr std::int64_t kMs = 1'000'000;

// A ramp recorded at 1 ms intervals: kAbsX = 10 i at t0 + i ms, i = 0..100, each in its frame.
std::vector<InputEvent> Ramp(std::int64_t t0_ns) {
  std::vector<InputEvent> events;
  for (int i = 0; i <= 100; ++i) {
    events.push_back(Abs(t0_ns + i * kMs, kAbsX, 10 * i));
    events.push_back(Syn(t0_ns + i * kMs));
  }
  return events;
}

// delta after the ramp sample i: 10 i / 1000 of the 7.854 rad range, over 15.708.
double RampDelta(int i) { return 10.0 * i / 1000.0 * 7.854 / 15.708; }

TEST(EventReplay, ARampAt1msGivesTheRecordedDeltaAtEachTime) {
  // Through the bytes of a recording, as a recording is replayed; the first event sets time
  // zero.
  std::vector<InputEvent> recorded;
  std::string error;
  ASSERT_TRUE(
      DecodeEventRecords(EncodeEventRecords(Ramp(1'700'000'000'000'000'000)), &recorded, &error))
      << error;
  EventReplay replay(std::move(recorded));
  SteeringInput s(Params());
  EXPECT_EQ(replay.next_due_ns(), 0);
  replay.AdvanceTo(0, &s);
  EXPECT_EQ(s.delta_rad(), 0.0);
  EXPECT_EQ(replay.next_due_ns(), kMs);
  replay.AdvanceTo(kMs - 1, &s);  // 1 ns early: not yet
  EXPECT_EQ(s.delta_rad(), RampDelta(0));
  replay.AdvanceTo(kMs, &s);  // due exactly now
  EXPECT_DOUBLE_EQ(s.delta_rad(), RampDelta(1));
  replay.AdvanceTo(37 * kMs + kMs / 2, &s);
  EXPECT_DOUBLE_EQ(s.delta_rad(), RampDelta(37));
  replay.AdvanceTo(10 * kMs, &s);  // going back applies nothing
  EXPECT_DOUBLE_EQ(s.delta_rad(), RampDelta(37));
  EXPECT_FALSE(replay.done());
  replay.AdvanceTo(100 * kMs, &s);
  EXPECT_DOUBLE_EQ(s.delta_rad(), 0.5);  // full scale
  EXPECT_TRUE(replay.done());
  EXPECT_EQ(replay.next_due_ns(), std::numeric_limits<std::int64_t>::max());
}

TEST(EventReplay, TheSameRecordingGivesTheSameBitsWhateverTheSteps) {
  // Stepped at 0.25 ms and at 1 ms from two different recording times: identical at every
  // common time.
  EventReplay fine(Ramp(5 * kMs));
  EventReplay coarse(Ramp(1'700'000'000'000'000'000));
  SteeringInput a(Params());
  SteeringInput b(Params());
  for (std::int64_t k = 0; k <= 480; ++k) {
    fine.AdvanceTo(k * kMs / 4, &a);
    if (k % 4 != 0) continue;
    coarse.AdvanceTo(k / 4 * kMs, &b);
    ASSERT_EQ(a.delta_rad(), b.delta_rad()) << k;
    ASSERT_DOUBLE_EQ(a.delta_rad(), RampDelta(static_cast<int>(std::min<std::int64_t>(k / 4, 100))))
        << k;
  }
  EventReplay empty({});
  empty.AdvanceTo(kMs, &a);
  EXPECT_TRUE(empty.done());
}

// ---------------------------------------------------------------------------------------------
// Keyboard

TEST(DecodeKeys, ArrowsLettersAndControls) {
  EXPECT_EQ(DecodeKeys("\x1b[D\x1b[C"), (std::vector<int>{kKeyLeft, kKeyRight}));
  EXPECT_EQ(DecodeKeys("\x1bOD\x1bOC"), (std::vector<int>{kKeyLeft, kKeyRight}));  // SS3 mode
  EXPECT_EQ(DecodeKeys("aDd A"),
            (std::vector<int>{kKeyLeft, kKeyRight, kKeyRight, kKeyCentre, kKeyLeft}));
  EXPECT_EQ(DecodeKeys("eEq"), (std::vector<int>{kKeyEngage, kKeyEngage, kKeyQuit}));
  // Ctrl-Left is still left; up/down, Insert (ESC [ 2 ~) and other bytes are skipped whole, so
  // their letters are not read as keys.
  EXPECT_EQ(DecodeKeys("\x1b[1;5D\x1b[A\x1b[B\x1b[2~xz\n"), (std::vector<int>{kKeyLeft}));
  EXPECT_EQ(DecodeKeys("\x1b[1;5D"), (std::vector<int>{kKeyLeft}));
  EXPECT_TRUE(DecodeKeys("\x1b").empty());
  EXPECT_TRUE(DecodeKeys("\x1b[").empty());
  EXPECT_TRUE(DecodeKeys("").empty());
}

// Times and rates in binary fractions, so the expected angles are exact.
HumanInputParams KeyboardParams() {
  HumanInputParams p = Params();
  p.keyboard_rate_rad_per_s = 3.0;
  p.keyboard_return_rad_per_s = 2.0;
  p.keyboard_hold_s = 0.125;
  return p;
}

TEST(KeyboardSteering, AKeyTurnsForTheHoldTimeThenTheWheelReturns) {
  KeyboardSteering k(KeyboardParams());
  k.Key(kKeyLeft);
  k.Tick(0.0625);
  EXPECT_EQ(k.wheel_angle_rad(), 0.1875);  // left positive, 3 rad/s
  k.Tick(0.0625);
  EXPECT_EQ(k.wheel_angle_rad(), 0.375);  // the hold has ended
  k.Tick(0.0625);
  EXPECT_EQ(k.wheel_angle_rad(), 0.25);  // returning at 2 rad/s
  k.Tick(1.0);
  EXPECT_EQ(k.wheel_angle_rad(), 0.0);  // and stops at the centre
  // A hold that ends inside a step: 0.125 s of turning, 0.125 s of return.
  k.Key(kKeyRight);
  k.Tick(0.25);
  EXPECT_EQ(k.wheel_angle_rad(), -0.375 + 0.25);
  EXPECT_DOUBLE_EQ(k.delta_rad(), -0.125 / 15.708);
}

TEST(KeyboardSteering, AutoRepeatKeepsTheKeyHeldAndTheOppositeKeyTakesOver) {
  KeyboardSteering k(KeyboardParams());
  for (int i = 0; i < 16; ++i) {  // repeats every 1/16 s for 1 s
    k.Key(kKeyLeft);
    k.Tick(0.0625);
  }
  EXPECT_EQ(k.wheel_angle_rad(), 3.0);
  k.Key(kKeyRight);
  k.Tick(0.0625);
  EXPECT_EQ(k.wheel_angle_rad(), 3.0 - 0.1875);
}

TEST(KeyboardSteering, ClampedAtTheWheelRange) {
  KeyboardSteering k(KeyboardParams());
  for (int i = 0; i < 100; ++i) {  // 6.25 s of left at 3 rad/s
    k.Key(kKeyLeft);
    k.Tick(0.0625);
  }
  EXPECT_EQ(k.wheel_angle_rad(), 7.854);
  EXPECT_DOUBLE_EQ(k.delta_rad(), 0.5);
  for (int i = 0; i < 200; ++i) {
    k.Key(kKeyRight);
    k.Tick(0.0625);
  }
  EXPECT_EQ(k.wheel_angle_rad(), -7.854);
}

TEST(KeyboardSteering, CentreEngageAndQuit) {
  KeyboardSteering k(KeyboardParams());
  k.Key(kKeyLeft);
  k.Tick(0.0625);
  k.Key(kKeyCentre);
  EXPECT_EQ(k.wheel_angle_rad(), 0.0);
  k.Tick(0.0625);  // the hold was released too
  EXPECT_EQ(k.wheel_angle_rad(), 0.0);
  EXPECT_FALSE(k.engaged());
  for (const int key : DecodeKeys("e")) k.Key(key);
  EXPECT_TRUE(k.engaged());
  k.Key(kKeyEngage);
  EXPECT_FALSE(k.engaged());
  EXPECT_FALSE(k.quit());
  k.Key(kKeyQuit);
  EXPECT_TRUE(k.quit());
}

}  // namespace
}  // namespace roadrig::driver
