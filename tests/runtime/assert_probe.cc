// A shared library that fails assertions as Fast DDS 2.9.1's does (built with them on): the
// test binary's __assert_fail (runtime/assert_hook.cc) must be the one it reaches.
#undef NDEBUG
#include <cassert>

namespace {
// The names of Fast DDS's, so that the assertion's text is the one it prints.
struct GUID_t {
  int value = 0;
  static GUID_t unknown() { return {}; }
  bool operator!=(const GUID_t& other) const { return value != other.value; }
};
struct ParticipantProxyData {
  GUID_t m_guid;  // cleared, as remove_remote_participant leaves it
};
}  // namespace

extern "C" __attribute__((visibility("default"))) void ProbeKnownRace() {
  ParticipantProxyData cleared;
  const ParticipantProxyData* remote_participant = &cleared;
#line 1140 "./src/cpp/rtps/builtin/discovery/participant/PDP.cpp"
  assert(GUID_t::unknown() != remote_participant->m_guid);
}

extern "C" __attribute__((visibility("default"))) void ProbeOtherAssertion(int steps) {
  assert(steps == 1);
}
