// driver/node human devices: recorded event files on disk, a live evdev device (a virtual
// joystick through uinput, skipped where /dev/uinput is absent) and the raw terminal (a
// pseudo-terminal, skipped where none can be made).

#include "driver/node/human_devices.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/uinput.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "runtime/bus.h"

namespace roadrig::driver_node {
namespace {

using driver::AxisCalibration;
using driver::HumanInputParams;
using driver::InputEvent;
using driver::SteeringInput;

std::string TempPath(const char* name) {
  return ::testing::TempDir() + "/" + std::to_string(::getpid()) + "_" + name;
}

// The message ReadEventFile throws for `path`, or "" when it does not throw.
std::string ReadError(const std::string& path) {
  try {
    ReadEventFile(path);
  } catch (const runtime::Error& e) {
    return e.what();
  }
  return "";
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

HumanInputParams Params() {
  HumanInputParams p;
  p.axis = {ABS_X, -1000, 1000, 0, 0, false};
  p.wheel_range_rad = 7.854;  // 450 deg
  p.steering_ratio = 15.708;
  return p;
}

InputEvent Abs(std::int64_t t_ns, int code, std::int32_t value) {
  return {t_ns, EV_ABS, static_cast<std::uint16_t>(code), value};
}
InputEvent KeyEvent(std::int64_t t_ns, int code, std::int32_t value) {
  return {t_ns, EV_KEY, static_cast<std::uint16_t>(code), value};
}
InputEvent Syn(std::int64_t t_ns) { return {t_ns, EV_SYN, SYN_REPORT, 0}; }

// ---------------------------------------------------------------------------------------------
// Event files

TEST(EventFile, RoundTrips) {
  const std::string path = TempPath("roundtrip.events");
  const std::vector<InputEvent> written = {Abs(1'700'000'000'123'456'000, ABS_X, -32768),
                                           Syn(1'700'000'000'123'456'000),
                                           KeyEvent(1'700'000'001'000'000'000, BTN_SOUTH, 1),
                                           Abs(999'000, ABS_RZ, 2'000'000'000),
                                           {-1'500'000, EV_MSC, MSC_SCAN, -7}};
  WriteEventFile(path, written);
  EXPECT_EQ(std::filesystem::file_size(path), written.size() * sizeof(struct input_event));
  EXPECT_EQ(ReadEventFile(path), written);
  WriteEventFile(path, {});  // replaces
  EXPECT_TRUE(ReadEventFile(path).empty());
  std::filesystem::remove(path);
}

TEST(EventFile, ARecordingReplaysFromTheFile) {
  // A ramp at 1 ms through a file, replayed against simulation time (the core's EventReplay).
  const std::string path = TempPath("ramp.events");
  std::vector<InputEvent> ramp;
  for (int i = 0; i <= 100; ++i) {
    ramp.push_back(Abs(1'700'000'000'000'000'000 + i * 1'000'000, ABS_X, 10 * i));
    ramp.push_back(Syn(1'700'000'000'000'000'000 + i * 1'000'000));
  }
  WriteEventFile(path, ramp);
  driver::EventReplay replay(ReadEventFile(path));
  std::filesystem::remove(path);
  SteeringInput s(Params());
  replay.AdvanceTo(37'500'000, &s);
  EXPECT_DOUBLE_EQ(s.delta_rad(), 370.0 / 1000.0 * 7.854 / 15.708);
  replay.AdvanceTo(100'000'000, &s);
  EXPECT_DOUBLE_EQ(s.delta_rad(), 0.5);
  EXPECT_TRUE(replay.done());
}

TEST(EventFile, ReadsTheKernelsOwnLayout) {
  // What `cat /dev/input/eventN > file` stores: the raw structs, 24 bytes each on 64-bit Linux.
  if constexpr (sizeof(long) == 8) {
    EXPECT_EQ(sizeof(struct input_event), 24u);
  }
  const std::string path = TempPath("kernel.events");
  struct input_event raw[2] = {};
  raw[0].input_event_sec = 1700000000;
  raw[0].input_event_usec = 250001;
  raw[0].type = EV_ABS;
  raw[0].code = ABS_X;
  raw[0].value = -1234;
  raw[1].input_event_sec = 1700000001;
  raw[1].input_event_usec = 0;
  raw[1].type = EV_KEY;
  raw[1].code = BTN_SOUTH;
  raw[1].value = 1;
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(raw), sizeof(raw));
  }
  const std::vector<InputEvent> events = ReadEventFile(path);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0], Abs(1'700'000'000'250'001'000, ABS_X, -1234));
  EXPECT_EQ(events[1], KeyEvent(1'700'000'001'000'000'000, BTN_SOUTH, 1));
  std::filesystem::remove(path);
}

TEST(EventFile, ACutShortLastRecordIsAnErrorNamingFileAndOffset) {
  const std::string path = TempPath("truncated.events");
  WriteEventFile(path, {Abs(0, ABS_X, 1), Syn(0)});
  {
    std::ofstream out(path, std::ios::binary | std::ios::app);
    out.write("0123456789", 10);
  }
  const std::string error = ReadError(path);
  EXPECT_TRUE(Contains(error, path)) << error;
  EXPECT_TRUE(Contains(error, "at byte " + std::to_string(2 * sizeof(struct input_event))))
      << error;
  std::filesystem::remove(path);
}

TEST(EventFile, AnUnreadableFileIsAnErrorNamingIt) {
  const std::string missing = TempPath("no_such.events");
  const std::string error = ReadError(missing);
  EXPECT_TRUE(Contains(error, missing)) << error;
  const std::string dir = ::testing::TempDir();  // opens, but read() fails: EISDIR
  const std::string dir_error = ReadError(dir);
  EXPECT_TRUE(Contains(dir_error, dir) && Contains(dir_error, "byte 0")) << dir_error;
  EXPECT_THROW(WriteEventFile(TempPath("no_dir/x.events"), {}), runtime::Error);
}

// ---------------------------------------------------------------------------------------------
// Linux edges

TEST(EvdevDevice, OpenOfAMissingPathNamesIt) {
  EvdevDevice device;
  AxisCalibration axis;
  std::string error;
  const std::string path = TempPath("no_such_event0");
  EXPECT_FALSE(device.Open(path, &axis, &error));
  EXPECT_TRUE(Contains(error, path)) << error;
  EXPECT_EQ(device.fd(), -1);
  std::vector<InputEvent> events;
  EXPECT_FALSE(device.Read(&events, &error));
}

TEST(EvdevDevice, OpenOfAFileThatIsNoDeviceSaysSo) {
  const std::string path = TempPath("not_a_device");
  WriteEventFile(path, {Abs(0, ABS_X, 1)});
  EvdevDevice device;
  AxisCalibration axis;
  std::string error;
  EXPECT_FALSE(device.Open(path, &axis, &error));
  EXPECT_TRUE(Contains(error, path) && Contains(error, "not an evdev device")) << error;
  EXPECT_EQ(device.fd(), -1);
  std::filesystem::remove(path);
}

// A virtual joystick made through /dev/uinput: ABS_X on [-512, 511] and BTN_SOUTH.
class VirtualJoystick {
 public:
  ~VirtualJoystick() {
    if (fd_ >= 0) {
      ::ioctl(fd_, UI_DEV_DESTROY);
      ::close(fd_);
    }
  }

  // Creates the device; "" on success, else why not.
  std::string Create() {
    fd_ = ::open("/dev/uinput", O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) return std::string("open /dev/uinput: ") + std::strerror(errno);
    uinput_abs_setup abs{};
    abs.code = ABS_X;
    abs.absinfo.minimum = -512;
    abs.absinfo.maximum = 511;
    uinput_setup setup{};
    setup.id.bustype = BUS_VIRTUAL;
    setup.id.vendor = 0x1234;
    setup.id.product = 0x5678;
    std::strncpy(setup.name, "roadrig test joystick", UINPUT_MAX_NAME_SIZE - 1);
    if (::ioctl(fd_, UI_SET_EVBIT, EV_KEY) < 0 || ::ioctl(fd_, UI_SET_KEYBIT, BTN_SOUTH) < 0 ||
        ::ioctl(fd_, UI_SET_EVBIT, EV_ABS) < 0 || ::ioctl(fd_, UI_SET_ABSBIT, ABS_X) < 0 ||
        ::ioctl(fd_, UI_ABS_SETUP, &abs) < 0 || ::ioctl(fd_, UI_DEV_SETUP, &setup) < 0 ||
        ::ioctl(fd_, UI_DEV_CREATE) < 0) {
      return std::string("uinput setup: ") + std::strerror(errno);
    }
    return "";
  }

  // /dev/input/eventN of the device, waiting (bounded) for udev to make the node.
  std::string EventNode() const {
    char sysname[64] = {};
    if (::ioctl(fd_, UI_GET_SYSNAME(sizeof(sysname)), sysname) < 0) return "";
    const std::filesystem::path dir = std::filesystem::path("/sys/devices/virtual/input") / sysname;
    for (int attempt = 0; attempt < 200; ++attempt) {
      std::error_code ec;
      for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        std::string node = "/dev/input/" + name;
        if (name.rfind("event", 0) == 0 && ::access(node.c_str(), F_OK) == 0) return node;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return "";
  }

  void Emit(int type, int code, int value) const {
    struct input_event raw {};
    raw.type = static_cast<std::uint16_t>(type);
    raw.code = static_cast<std::uint16_t>(code);
    raw.value = value;
    ASSERT_EQ(::write(fd_, &raw, sizeof(raw)), static_cast<ssize_t>(sizeof(raw)));
  }

 private:
  int fd_ = -1;
};

TEST(EvdevDevice, ReadsAVirtualJoystickThroughUinput) {
  if (::access("/dev/uinput", W_OK) != 0) {
    GTEST_SKIP() << "/dev/uinput is missing or not writable (" << std::strerror(errno)
                 << "): this test needs the uinput module and write access to it";
  }
  VirtualJoystick joystick;
  const std::string created = joystick.Create();
  if (!created.empty()) GTEST_SKIP() << "cannot create a uinput device: " << created;
  const std::string node = joystick.EventNode();
  ASSERT_NE(node, "") << "no /dev/input/eventN appeared for the uinput device";
  if (::access(node.c_str(), R_OK) != 0) GTEST_SKIP() << node << " is not readable";

  EvdevDevice device;
  HumanInputParams params = Params();
  params.axis.range_from_device = true;
  std::string error;
  ASSERT_TRUE(device.Open(node, &params.axis, &error)) << error;
  EXPECT_EQ(device.name(), "roadrig test joystick");
  EXPECT_EQ(params.axis.min, -512);
  EXPECT_EQ(params.axis.max, 511);
  EXPECT_EQ(params.axis.center, -1);
  ASSERT_EQ(driver::CheckHumanInputParams(params), "");
  InputEvent state;
  ASSERT_TRUE(device.ReadAxisState(&state, &error)) << error;
  EXPECT_EQ(state.value, 0);

  // Nothing to read yet: Read returns at once with nothing.
  std::vector<InputEvent> events;
  ASSERT_TRUE(device.Read(&events, &error)) << error;
  EXPECT_TRUE(events.empty());

  joystick.Emit(EV_ABS, ABS_X, 300);
  joystick.Emit(EV_SYN, SYN_REPORT, 0);
  joystick.Emit(EV_KEY, BTN_SOUTH, 1);
  joystick.Emit(EV_SYN, SYN_REPORT, 0);
  SteeringInput steering(params);
  std::vector<InputEvent> all;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (all.size() < 4 && std::chrono::steady_clock::now() < deadline) {
    pollfd pfd{device.fd(), POLLIN, 0};
    ASSERT_GE(::poll(&pfd, 1, 100), 0);
    ASSERT_TRUE(device.Read(&events, &error)) << error;
    all.insert(all.end(), events.begin(), events.end());
  }
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].type, EV_ABS);
  EXPECT_EQ(all[0].code, ABS_X);
  EXPECT_EQ(all[0].value, 300);
  EXPECT_GT(all[0].time_ns, 0);
  for (const InputEvent& e : all) steering.Apply(e);
  EXPECT_DOUBLE_EQ(steering.normalized(), 301.0 / 512.0);
  EXPECT_TRUE(steering.engaged());
  ASSERT_TRUE(device.ReadAxisState(&state, &error)) << error;
  EXPECT_EQ(state.value, 300);

  // Overrun the kernel's buffer for this reader (64 events for a device this small): the
  // SYN_DROPPED gap is replaced by the axis's state, and the position still ends right.
  for (int v = 1; v <= 400; ++v) {
    joystick.Emit(EV_ABS, ABS_X, v);
    joystick.Emit(EV_SYN, SYN_REPORT, 0);
  }
  bool at_end = false;
  for (int attempt = 0; attempt < 20 && !at_end; ++attempt) {
    pollfd pfd{device.fd(), POLLIN, 0};
    ASSERT_GE(::poll(&pfd, 1, 100), 0);
    ASSERT_TRUE(device.Read(&events, &error)) << error;
    for (const InputEvent& e : events) {
      EXPECT_FALSE(e.type == EV_SYN && e.code == SYN_DROPPED) << "a SYN_DROPPED got through";
      steering.Apply(e);
      if (e.type == EV_ABS && e.code == ABS_X && e.value == 400) at_end = true;
    }
  }
  EXPECT_TRUE(at_end);
  EXPECT_DOUBLE_EQ(steering.normalized(), 401.0 / 512.0);
}

TEST(RawTerminal, RefusesWhatIsNotATerminal) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  RawTerminal terminal;
  std::string error;
  EXPECT_FALSE(terminal.Open(fds[0], &error));
  EXPECT_TRUE(Contains(error, "fd " + std::to_string(fds[0])) && Contains(error, "not a terminal"))
      << error;
  ::close(fds[0]);
  ::close(fds[1]);
}

TEST(RawTerminal, SwitchesAPseudoTerminalAndRestoresIt) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0) GTEST_SKIP() << "no pseudo-terminals here: " << std::strerror(errno);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const int slave = ::open(::ptsname(master), O_RDWR | O_NOCTTY);
  ASSERT_GE(slave, 0);
  termios before{};
  ASSERT_EQ(::tcgetattr(slave, &before), 0);
  ASSERT_NE(before.c_lflag & ICANON, 0u);  // a fresh pty is canonical and echoes
  ASSERT_NE(before.c_lflag & ECHO, 0u);
  {
    RawTerminal terminal;
    std::string error;
    ASSERT_TRUE(terminal.Open(slave, &error)) << error;
    termios raw{};
    ASSERT_EQ(::tcgetattr(slave, &raw), 0);
    EXPECT_EQ(raw.c_lflag & (ICANON | ECHO), 0u);
    EXPECT_NE(raw.c_lflag & ISIG, 0u);  // Ctrl-C still stops the process
    EXPECT_EQ(raw.c_cc[VMIN], 0);
    EXPECT_EQ(raw.c_cc[VTIME], 0);
    // Bytes arrive unbuffered, without a newline, and the escape sequence decodes.
    ASSERT_EQ(::write(master, "\x1b[Dq", 4), 4);
    char bytes[16];
    ssize_t n = 0;
    for (int attempt = 0; attempt < 100 && n <= 0; ++attempt) {
      n = ::read(slave, bytes, sizeof(bytes));
      if (n <= 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_EQ(n, 4);
    EXPECT_EQ(driver::DecodeKeys(std::string_view(bytes, 4)),
              (std::vector<int>{driver::kKeyLeft, driver::kKeyQuit}));
  }
  termios after{};
  ASSERT_EQ(::tcgetattr(slave, &after), 0);
  EXPECT_EQ(after.c_lflag, before.c_lflag);
  EXPECT_EQ(after.c_cc[VMIN], before.c_cc[VMIN]);
  ::close(slave);
  ::close(master);
}

}  // namespace
}  // namespace roadrig::driver_node
