#include "runtime/bus.h"

namespace roadrig::runtime {

const char* TopicName(TopicId topic) {
  switch (topic) {
    case TopicId::kRoad:
      return "road";
    case TopicId::kDriver:
      return "driver";
    case TopicId::kState:
      return "state";
    case TopicId::kProgress:
      return "progress";
    case TopicId::kControl:
      return "control";
    case TopicId::kMetrics:
      return "metrics";
    case TopicId::kPlantReport:
      return "plant_report";
    case TopicId::kStatus:
      return "status";
  }
  return "unknown";
}

}  // namespace roadrig::runtime
