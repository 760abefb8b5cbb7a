#include "driver/node/human_sources.h"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "driver/node/human_devices.h"
#include "runtime/bus.h"
#include "runtime/log.h"

namespace roadrig::driver_node {

namespace {

// A press of the engage button: how a source that starts engaged begins.
driver::InputEvent EngagePress(const driver::HumanInputParams& params) {
  return {0, driver::kEvKey, static_cast<std::uint16_t>(params.engage_button), 1};
}

// A recording: every event whose time since the first one is <= the simulation time.
class RecordedInput final : public HumanInput {
 public:
  RecordedInput(std::vector<driver::InputEvent> events, const driver::HumanInputParams& params,
                bool engaged)
      : replay_(std::move(events)), input_(params) {
    if (engaged) input_.Apply(EngagePress(params));
  }
  bool Poll(double t_s, std::string* /*error*/) override {
    replay_.AdvanceTo(std::llround(t_s * 1e9), &input_);
    return true;
  }
  double delta_rad() const override { return input_.delta_rad(); }
  bool engaged() const override { return input_.engaged(); }

 private:
  driver::EventReplay replay_;
  driver::SteeringInput input_;
};

// A live evdev device, read without blocking once per step.
class DeviceInput final : public HumanInput {
 public:
  DeviceInput(const driver::HumanInputParams& params, bool engaged)
      : params_(params), engaged_(engaged), input_(params) {}
  /// Opens the device; the axis calibration as the device completes it (its own range).
  bool Open(const std::string& path, driver::AxisCalibration* axis, std::string* error) {
    if (!device_.Open(path, axis, error)) return false;
    // evdev reports changes only: the wheel's position now, or one resting off-centre reads 0.
    driver::InputEvent now;
    if (!device_.ReadAxisState(&now, error)) return false;
    params_.axis = *axis;
    input_ = driver::SteeringInput(params_);
    if (engaged_) input_.Apply(EngagePress(params_));
    input_.Apply(now);
    return true;
  }
  bool Poll(double /*t_s*/, std::string* error) override {
    if (!device_.Read(&events_, error)) return false;
    for (const driver::InputEvent& e : events_) input_.Apply(e);
    return true;
  }
  double delta_rad() const override { return input_.delta_rad(); }
  bool engaged() const override { return input_.engaged(); }
  const std::string& name() const { return device_.name(); }

 private:
  driver::HumanInputParams params_;
  bool engaged_;  // at the start
  EvdevDevice device_;
  driver::SteeringInput input_;
  std::vector<driver::InputEvent> events_;
};

// The terminal's keyboard: arrows (or a/d) turn, space centres, e engages, q quits.
class KeyboardInput final : public HumanInput {
 public:
  KeyboardInput(const driver::HumanInputParams& params, bool engaged) : keys_(params) {
    if (engaged) keys_.Key(driver::kKeyEngage);
  }
  bool Open(std::string* error) { return terminal_.Open(STDIN_FILENO, error); }
  bool Poll(double /*t_s*/, std::string* error) override {
    char bytes[64];
    const ssize_t n = ::read(STDIN_FILENO, bytes, sizeof bytes);  // VMIN = VTIME = 0
    if (n < 0 && errno != EAGAIN && errno != EINTR) {
      *error = std::string("cannot read the keyboard: ") + std::strerror(errno);
      return false;
    }
    if (n > 0) {
      for (const int key :
           driver::DecodeKeys(std::string_view(bytes, static_cast<std::size_t>(n)))) {
        keys_.Key(key);
      }
    }
    const auto now = std::chrono::steady_clock::now();
    if (ticked_) keys_.Tick(std::chrono::duration<double>(now - last_).count());
    ticked_ = true;
    last_ = now;
    if (keys_.quit()) {
      *error = "the person at the keyboard quit (q)";
      return false;
    }
    return true;
  }
  double delta_rad() const override { return keys_.delta_rad(); }
  bool engaged() const override { return keys_.engaged(); }

 private:
  driver::KeyboardSteering keys_;
  RawTerminal terminal_;
  bool ticked_ = false;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace

std::unique_ptr<HumanInput> OpenHumanInput(const std::string& spec,
                                           const driver::HumanInputParams& params, bool engaged) {
  if (const std::string bad = driver::CheckHumanInputParams(params); !bad.empty()) {
    throw runtime::Error("--input: " + bad);
  }
  if (spec.rfind("events:", 0) == 0) {
    // ReadEventFile throws runtime::Error naming the file.
    return std::make_unique<RecordedInput>(ReadEventFile(spec.substr(7)), params, engaged);
  }
  std::string error;
  if (spec.rfind("evdev:", 0) == 0) {
    auto device = std::make_unique<DeviceInput>(params, engaged);
    driver::AxisCalibration axis = params.axis;
    if (!device->Open(spec.substr(6), &axis, &error)) throw runtime::Error(error);
    log::Info("steering with {} ({}), axis {} {}..{} centre {}", spec.substr(6), device->name(),
              axis.code, axis.min, axis.max, axis.center);
    return device;
  }
  if (spec == "keyboard") {
    auto keyboard = std::make_unique<KeyboardInput>(params, engaged);
    if (!keyboard->Open(&error)) throw runtime::Error(error);
    return keyboard;
  }
  throw runtime::Error("--input '" + spec +
                       "': use evdev:/dev/input/eventN, events:FILE or keyboard");
}

}  // namespace roadrig::driver_node
