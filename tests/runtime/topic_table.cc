// Prints the run's topic table (runtime/topics.h) as JSON, for the check of deploy/qos against
// it (topic_qos.py): the one table of names, profiles and QoS contract, as the code has it.
#include <cstdio>

#include "runtime/topics.h"

int main() {
  using roadrig::runtime::kTopics;
  std::printf("[\n");
  for (std::size_t i = 0; i < kTopics.size(); ++i) {
    const auto& t = kTopics[i];
    std::printf(
        "  {\"name\": \"%s\", \"writer_profile\": \"%s\", \"reader_profile\": \"%s\", "
        "\"keep_all\": %s, \"transient\": %s, \"liveliness\": %s, \"exclusive\": %s, "
        "\"writer_depth\": %d, \"reader_depth\": %d}%s\n",
        t.name, t.writer_profile, t.reader_profile, t.qos.keep_all ? "true" : "false",
        t.qos.transient ? "true" : "false", t.qos.liveliness ? "true" : "false",
        t.qos.exclusive ? "true" : "false", t.qos.writer_depth, t.qos.reader_depth,
        i + 1 < kTopics.size() ? "," : "");
  }
  std::printf("]\n");
  return 0;
}
