#include "runtime/known_faults.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "runtime/lifecycle.h"
#include "runtime/node_common.h"

namespace roadrig::runtime {

namespace {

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
  return assertion != nullptr && file != nullptr &&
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
