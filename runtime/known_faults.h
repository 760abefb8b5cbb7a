#pragma once
// Faults of the middleware we ship on (Debian 12's Fast DDS 2.9.1, built with its assertions on)
// that are known races, not a damaged process, and what a process does when one trips
// (docs/fast-dds.md, "A known race in Fast DDS 2.9.1"). Defined, with the __assert_fail that
// calls them, in runtime/fastdds_known_race.cc, the one file of the workaround: built against
// another Fast DDS than 2.9.1, IsKnownFastDdsRace is false for every assertion.

namespace roadrig::runtime {

/// Whether a failed assertion (the arguments of glibc's __assert_fail) is Fast DDS 2.9.1's known
/// race in PDP::check_remote_participant_liveliness: a remote participant's lease check ran on
/// the proxy that its removal (the peer left) had just cleared. Without assertions Fast DDS goes
/// on harmlessly (it removes "no participant"); with them the process aborts.
bool IsKnownFastDdsRace(const char* assertion, const char* file);

/// Called on that assertion, on the Fast DDS thread that failed it; never returns. It says so on
/// stderr, then:
/// - the run over (RunOverCode, lifecycle.h): exits with the run's exit code (its files are
///   complete; only the teardown was left);
/// - else: sets the stop flag (node::RequestStop), so that the run fails as stopped, its files
///   closed and valid, and holds the thread for good (it holds Fast DDS's discovery mutex and
///   cannot go back). A process that has not exited kKnownRaceStopBoundS seconds later exits then,
///   with the run's exit code if it is over, else 1.
[[noreturn]] void OnKnownFastDdsRace();

/// See OnKnownFastDdsRace.
inline constexpr int kKnownRaceStopBoundS = 10;

}  // namespace roadrig::runtime
