// The one place of a workaround for Fast DDS 2.9.1 (runtime/known_faults.h, docs/fast-dds.md):
// glibc's __assert_fail, defined in the executable so that it comes before libc's for every
// library (the executable exports it: runtime/CMakeLists.txt). Fast DDS 2.9.1's known race goes
// to OnKnownFastDdsRace; every other failed assertion to glibc's own, which prints it and aborts
// as always. The assertion's text and file were read in Fast DDS 2.9.1's source: built against
// another version the hook recognizes nothing and every assertion aborts.
#include <dlfcn.h>
#include <fastrtps/config.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "runtime/known_faults.h"
#include "runtime/lifecycle.h"
#include "runtime/node_common.h"

namespace roadrig::runtime {

namespace {

constexpr bool kWrittenForThisFastDds =
    FASTRTPS_VERSION_MAJOR == 2 && FASTRTPS_VERSION_MINOR == 9 && FASTRTPS_VERSION_MICRO == 1;

bool EndsWith(const char* text, const char* tail) {
  const std::size_t n = std::strlen(text);
  const std::size_t m = std::strlen(tail);
  return n >= m && std::strcmp(text + n - m, tail) == 0;
}

// With write(2): the log may be gone, or held by the thread that stopped.
void Say(const std::string& text) {
  const std::string line = "roadrig: " + text + "\n";
  [[maybe_unused]] const ssize_t n = ::write(2, line.data(), line.size());
}

}  // namespace

bool IsKnownFastDdsRace(const char* assertion, const char* file) {
  return kWrittenForThisFastDds && assertion != nullptr && file != nullptr &&
         std::strcmp(assertion, "GUID_t::unknown() != remote_participant->m_guid") == 0 &&
         EndsWith(file, "/discovery/participant/PDP.cpp");
}

void OnKnownFastDdsRace() {
  Say("warning: Fast DDS failed its assertion in PDP::check_remote_participant_liveliness "
      "(PDP.cpp): a peer's participant left as its lease was being checked, a known race of "
      "Fast DDS 2.9.1 (docs/fast-dds.md)");
  const int over = RunOverCode();
  if (over >= 0) {
    Say("warning: this process's run had ended; exiting with its exit code, " +
        std::to_string(over));
    std::_Exit(over);
  }
  Say("error: Fast DDS's discovery cannot go on in this process: it stops its run");
  node::RequestStop();
  std::thread([] {
    std::this_thread::sleep_for(std::chrono::seconds(kKnownRaceStopBoundS));
    const int code = RunOverCode();
    Say("warning: the process did not exit within " + std::to_string(kKnownRaceStopBoundS) +
        " s of Fast DDS's assertion; exiting with " + std::to_string(code >= 0 ? code : 1));
    std::_Exit(code >= 0 ? code : 1);
  }).detach();
  for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
}

}  // namespace roadrig::runtime

// NOLINTNEXTLINE(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): glibc's name
extern "C" [[noreturn]] void __assert_fail(const char* assertion, const char* file,
                                           unsigned int line, const char* function) noexcept {
  if (roadrig::runtime::IsKnownFastDdsRace(assertion, file)) roadrig::runtime::OnKnownFastDdsRace();
  using AssertFail = void (*)(const char*, const char*, unsigned int, const char*);
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): dlsym's result
  const auto glibc = reinterpret_cast<AssertFail>(dlsym(RTLD_NEXT, "__assert_fail"));
  if (glibc != nullptr) glibc(assertion, file, line, function);
  std::abort();
}
