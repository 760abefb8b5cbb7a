// runtime/known_faults.h and runtime/assert_hook.cc: Fast DDS 2.9.1's known race (an assertion
// on a peer that left as its lease was checked) ends a process with its run's exit code once the
// run is over, stops a run under way as a failure, and leaves every other assertion to glibc.
// The assertions come from a shared library (assert_probe.cc), as Fast DDS's do.
#include "runtime/known_faults.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <thread>

#include "runtime/lifecycle.h"
#include "runtime/node_common.h"

extern "C" void ProbeKnownRace();
extern "C" void ProbeOtherAssertion(int steps);

namespace roadrig::runtime {
namespace {

TEST(KnownFastDdsRace, IsTheLeaseCheckOfARemovedParticipantOnly) {
  const char* pdp = "./src/cpp/rtps/builtin/discovery/participant/PDP.cpp";
  EXPECT_TRUE(IsKnownFastDdsRace("GUID_t::unknown() != remote_participant->m_guid", pdp));
  EXPECT_FALSE(IsKnownFastDdsRace("GUID_t::unknown() != remote_participant->m_guid",
                                  "./src/cpp/rtps/builtin/discovery/endpoint/EDP.cpp"));
  EXPECT_FALSE(IsKnownFastDdsRace("nullptr != pdata", pdp));
  EXPECT_FALSE(IsKnownFastDdsRace(nullptr, pdp));
  EXPECT_FALSE(IsKnownFastDdsRace("GUID_t::unknown() != remote_participant->m_guid", nullptr));
}

// On a thread of its own, as on Fast DDS's event thread.
void TripTheRace() { std::thread(ProbeKnownRace).detach(); }

TEST(KnownFastDdsRaceDeathTest, AfterTheRunEndsTheProcessExitsWithTheRunsCode) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        ArmTeardownWatchdog(2);
        TripTheRace();
        std::this_thread::sleep_for(std::chrono::seconds(60));  // the teardown of a run
        std::_Exit(9);
      },
      testing::ExitedWithCode(2),
      "known race of Fast DDS 2.9.1.*run had ended; exiting with its "
      "exit code, 2");
}

TEST(KnownFastDdsRaceDeathTest, DuringTheRunTheProcessIsAskedToStopAndTheThreadHeld) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        TripTheRace();
        // The role's loop sees the stop flag, fails its run and exits (here with 7).
        for (int i = 0; i < 600 && !node::StopRequested(); ++i) {
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        std::_Exit(node::StopRequested() ? 7 : 8);
      },
      testing::ExitedWithCode(7), "discovery cannot go on in this process: it stops its run");
}

TEST(KnownFastDdsRaceDeathTest, AProcessThatDoesNotStopIsEndedWithinItsBound) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        TripTheRace();
        std::this_thread::sleep_for(std::chrono::seconds(kKnownRaceStopBoundS + 50));
        std::_Exit(9);
      },
      testing::ExitedWithCode(1),
      "did not exit within 10 s of Fast DDS's assertion; exiting with 1");
}

TEST(KnownFastDdsRaceDeathTest, AnyOtherAssertionAbortsAsGlibcDoes) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(ProbeOtherAssertion(2), testing::KilledBySignal(SIGABRT),
              "Assertion `steps == 1' failed");
}

}  // namespace
}  // namespace roadrig::runtime
