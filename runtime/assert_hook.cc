// glibc's __assert_fail, defined in the executable so that it comes before libc's for every
// library (the executable exports it: runtime/CMakeLists.txt). Fast DDS 2.9.1's known race
// (runtime/known_faults.h) goes to runtime::OnKnownFastDdsRace; every other failed assertion to
// glibc's own, which prints it and aborts as always.
#include <dlfcn.h>

#include <cstdlib>

#include "runtime/known_faults.h"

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
