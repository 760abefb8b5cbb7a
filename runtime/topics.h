#pragma once
// The topics of a run, written once: each topic's message type (TopicTypes, whose order is
// TopicId's), its name under the prefix, the QoS profiles of deploy/qos its endpoints load on
// Fast DDS, and the QoS contract both buses keep (kTopics). runtime/bus.h derives TopicOf and
// WithTopicType from it, the in-memory bus its behaviour, the Fast DDS bus its names and
// profiles; a test checks the contract against deploy/qos/*.xml (tests/runtime/topic_qos.py).

#include <array>
#include <cstddef>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "idl/roadrig.h"

namespace roadrig::runtime {

/// What a topic's endpoints keep, on both buses (the Fast DDS profiles say the same).
struct TopicQos {
  /// Reliable KEEP_ALL: a full reader holds up the writer (back-pressure, lockstep); in real time
  /// the writer never blocks. Otherwise reliable KEEP_LAST.
  bool keep_all = false;
  /// Transient local: a reader that matches late gets each writer's last sample.
  bool transient = false;
  /// Writer liveliness MANUAL_BY_TOPIC with a lease (a lapse tells a vanished writer).
  bool liveliness = false;
  /// Exclusive ownership: a reader takes the strongest alive writer's samples only.
  bool exclusive = false;
  /// The writer's and the reader's history depth (KEEP_LAST), or their max_samples (KEEP_ALL).
  int writer_depth = 1;
  int reader_depth = 32;
};

/// One topic of a run.
struct TopicSpec {
  const char* name;            ///< under the prefix: "road" is PREFIX/road
  const char* writer_profile;  ///< data_writer profile of deploy/qos
  const char* reader_profile;  ///< data_reader profile of deploy/qos
  TopicQos qos;
};

/// The message type of each topic, in TopicId order.
using TopicTypes =
    std::tuple<msg::RoadSample, msg::DriverCommand, msg::VehicleState, msg::Progress,
               msg::RunControl, msg::RunMetrics, msg::PlantReport, msg::ProcessStatus>;

/// The topics of a run, by index into TopicTypes and kTopics.
enum class TopicId : int {
  kRoad,
  kDriver,
  kState,
  kProgress,
  kControl,
  kMetrics,
  kPlantReport,
  kStatus,
};
inline constexpr int kTopicCount = static_cast<int>(std::tuple_size_v<TopicTypes>);

inline constexpr TopicQos kLockstepQos{true, false, true, false, 1024, 1024};
inline constexpr TopicQos kDriverQos{true, false, true, true, 1024, 1024};
inline constexpr TopicQos kProgressQos{false, true, true, false, 1, 1};
inline constexpr TopicQos kControlQos{false, true, false, false, 1, 32};

/// Every topic of a run, in TopicId order.
inline constexpr std::array<TopicSpec, kTopicCount> kTopics{{
    {"road", "roadrig_lockstep_writer", "roadrig_lockstep_reader", kLockstepQos},
    {"driver", "roadrig_driver_writer", "roadrig_driver_reader", kDriverQos},
    {"state", "roadrig_lockstep_writer", "roadrig_lockstep_reader", kLockstepQos},
    {"progress", "roadrig_progress_writer", "roadrig_progress_reader", kProgressQos},
    {"control", "roadrig_control_writer", "roadrig_control_reader", kControlQos},
    {"metrics", "roadrig_control_writer", "roadrig_control_reader", kControlQos},
    {"plant_report", "roadrig_control_writer", "roadrig_control_reader", kControlQos},
    {"status", "roadrig_control_writer", "roadrig_control_reader", kControlQos},
}};

/// The spec of `topic`.
constexpr const TopicSpec& SpecOf(TopicId topic) {
  return kTopics[static_cast<std::size_t>(topic)];
}

// The enumerators name the rows they index.
static_assert(std::string_view(SpecOf(TopicId::kRoad).name) == "road");
static_assert(std::string_view(SpecOf(TopicId::kDriver).name) == "driver");
static_assert(std::string_view(SpecOf(TopicId::kState).name) == "state");
static_assert(std::string_view(SpecOf(TopicId::kProgress).name) == "progress");
static_assert(std::string_view(SpecOf(TopicId::kControl).name) == "control");
static_assert(std::string_view(SpecOf(TopicId::kMetrics).name) == "metrics");
static_assert(std::string_view(SpecOf(TopicId::kPlantReport).name) == "plant_report");
static_assert(std::string_view(SpecOf(TopicId::kStatus).name) == "status");
static_assert(static_cast<int>(TopicId::kStatus) + 1 == kTopicCount);

namespace detail {
template <class T, class... Ts>
constexpr int IndexIn(const std::tuple<Ts...>* /*types*/) {
  int index = -1;
  int i = 0;
  ((std::is_same_v<T, Ts> && index < 0 ? (index = i, ++i) : ++i), ...);
  return index;
}
}  // namespace detail

/// The topic of a message type.
template <class T>
struct TopicOf {
  static constexpr int kIndex = detail::IndexIn<T>(static_cast<const TopicTypes*>(nullptr));
  static_assert(kIndex >= 0, "not the message type of a topic of the run");
  static constexpr TopicId kId = static_cast<TopicId>(kIndex);
};

/// Calls `f(static_cast<T*>(nullptr))` with T the message type of `topic`: for the bus
/// implementations, which create typed endpoints from a TopicId.
template <std::size_t I = 0, class F>
decltype(auto) WithTopicType(TopicId topic, F&& f) {
  using T = std::tuple_element_t<I, TopicTypes>;
  if constexpr (I + 1 == std::tuple_size_v<TopicTypes>) {
    return f(static_cast<T*>(nullptr));
  } else {
    if (static_cast<std::size_t>(topic) == I) return f(static_cast<T*>(nullptr));
    return WithTopicType<I + 1>(topic, std::forward<F>(f));
  }
}

/// The name of a topic under the prefix: "road", "driver", "state", ...
constexpr const char* TopicName(TopicId topic) { return SpecOf(topic).name; }

}  // namespace roadrig::runtime
