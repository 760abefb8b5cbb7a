#pragma once
// The kinds of refused input samples, written once: their indices are the IDL's msg::kBad*
// constants (idl/roadrig.idl), their names the keys of a topic's "refused" counts in summary.json.
// The plant counts by kind (plant/node/input_gate.h), the monitor writes the names.

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "idl/roadrig.h"

namespace roadrig::node {

/// Number of kinds of refused samples: msg::kBadNan .. msg::kBadForeign.
inline constexpr std::size_t kBadKinds = msg::kBadForeign + 1;
static_assert(
    std::tuple_size_v<std::remove_cvref_t<decltype(std::declval<msg::InputAccount&>().bad())>> ==
        kBadKinds,
    "InputAccount.bad of idl/roadrig.idl has one count per msg::kBad* kind");

/// The name of refused kind `kind` (a msg::kBad* value) as summary.json writes it; "unknown"
/// for any other value. Real-time safe.
constexpr const char* BadKindName(std::uint32_t kind) {
  switch (kind) {
    case msg::kBadNan:
      return "nan";
    case msg::kBadInf:
      return "inf";
    case msg::kBadRange:
      return "range";
    case msg::kBadPast:
      return "past";
    case msg::kBadFuture:
      return "future";
    case msg::kBadRunId:
      return "run_id";
    case msg::kBadForeign:
      return "foreign";
    default:
      return "unknown";
  }
}

}  // namespace roadrig::node
