// `roadrig describe SCENARIO [--set KEY=VALUE ...] [--json]`: what a process of another author
// needs to take part in a run of SCENARIO (docs/protocol.md): the parameter hash and how it is
// made, N and h_x, the real-time start delay, every topic with its type, QoS profiles, writers
// and readers, the protocol version, and the resolved scenario itself.

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "cli/commands.h"
#include "cli/roles.h"
#include "runtime/node_common.h"
#include "runtime/security.h"
#include "runtime/transport.h"
#include "scenario/scenario.h"

namespace roadrig::cli {

namespace {

struct DescribeArgs {
  std::string scenario;
  std::vector<std::string> overrides;
  bool json = false;
  std::string prefix = "roadrig";
  std::string run_id = "RUN_ID";
};

struct TopicRow {
  std::string name;  // after the prefix
  std::string type;
  std::string writer_profile;
  std::string reader_profile;
};

template <class T>
TopicRow Row() {
  typename transport::TopicTraits<T>::PubSubType type;
  return {transport::TopicTraits<T>::kName, type.getName(),
          transport::TopicTraits<T>::kWriterProfile, transport::TopicTraits<T>::kReaderProfile};
}

// The roles (of security::GrantOf, the one table of who writes and reads what) that write
// (`publish`) or read a topic.
std::vector<std::string> RolesOf(const std::string& topic, bool publish) {
  std::vector<std::string> roles;
  for (const char* role : security::kRoles) {
    const security::Grant g = security::GrantOf(role);
    for (const std::string& t : publish ? g.publish : g.subscribe) {
      if (t == topic) roles.emplace_back(role);
    }
  }
  return roles;
}

std::string Join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

int Describe(DescribeArgs* a) {
  node::NodeOptions options;
  const RoleScenario l = LoadRoleScenario(a->scenario, a->overrides, &options);
  const scenario::Scenario& s = l.scenario;
  const std::string canonical = scenario::CanonicalJson(s.resolved);
  // Every topic of a run, in the order of their table (runtime/topics.h).
  const std::vector<TopicRow> topics =
      std::apply([](auto... types) { return std::vector<TopicRow>{Row<decltype(types)>()...}; },
                 runtime::TopicTypes{});
  nlohmann::ordered_json out;
  out["protocol_version"] = node::kProtocolVersion;
  out["name"] = s.name;
  out["parameter_hash_sha256"] = l.hash;
  out["parameter_hash_of"] =
      "SHA-256 of the canonical JSON of the resolved scenario (docs/protocol.md, \"The "
      "parameter hash\")";
  out["exchange_steps"] = l.grid.steps;
  out["exchange_step_ns"] = l.grid.exchange_step_ns;
  out["integration_steps_per_exchange_step"] = l.grid.integration_per_exchange;
  out["monitor"] = s.monitor_required ? "required" : "optional";
  out["realtime_start_delay_s"] = s.realtime.start_delay_s;
  out["partition"] = transport::RunPartition(a->run_id);
  nlohmann::ordered_json& t = out["topics"];
  for (const TopicRow& r : topics) {
    nlohmann::ordered_json row;
    row["name"] = a->prefix + "/" + r.name;
    row["type"] = r.type;
    row["writer_qos_profile"] = r.writer_profile;
    row["reader_qos_profile"] = r.reader_profile;
    row["writers"] = RolesOf(r.name, true);
    row["readers"] = RolesOf(r.name, false);
    t.push_back(row);
  }
  out["scenario"] = nlohmann::ordered_json::parse(canonical);
  if (a->json) {
    std::printf("%s\n", out.dump(2).c_str());
    return kExitDone;
  }
  std::printf("scenario %s (%s)\n", s.name.c_str(), a->scenario.c_str());
  std::printf("  protocol version %d\n", node::kProtocolVersion);
  std::printf("  parameter hash %s\n", l.hash.c_str());
  std::printf("    (SHA-256 of the canonical JSON of the resolved scenario, below)\n");
  std::printf(
      "  exchange steps N = %llu, h_x = %lld ns, %lld integration steps per exchange step\n",
      static_cast<unsigned long long>(l.grid.steps),
      static_cast<long long>(l.grid.exchange_step_ns),
      static_cast<long long>(l.grid.integration_per_exchange));
  std::printf(
      "  monitor %s; real-time start delay %.17g s (--clock realtime: step 0's deadline "
      "is this long after the plant's start message)\n",
      s.monitor_required ? "required" : "optional", s.realtime.start_delay_s);
  std::printf("  topics, in partition %s:\n", transport::RunPartition(a->run_id).c_str());
  for (const TopicRow& r : topics) {
    std::printf("    %-22s %-28s writers %-22s readers %s\n", (a->prefix + "/" + r.name).c_str(),
                r.type.c_str(), Join(RolesOf(r.name, true)).c_str(),
                Join(RolesOf(r.name, false)).c_str());
    std::printf("    %-22s QoS profiles: writer %s, reader %s\n", "", r.writer_profile.c_str(),
                r.reader_profile.c_str());
  }
  std::printf("  resolved scenario (canonical JSON):\n%s\n", canonical.c_str());
  return kExitDone;
}

}  // namespace

void RegisterDescribeCommand(CLI::App& app, CommandRegistry* registry) {
  auto a = std::make_shared<DescribeArgs>();
  CLI::App* sub = app.add_subcommand(
      "describe",
      "What a process of another author needs to join a run of SCENARIO: parameter hash, N, "
      "h_x, the real-time start delay, topics with types, QoS profiles, writers and readers");
  sub->add_option("scenario", a->scenario, "scenario file (YAML)")->required();
  sub->add_option("--set", a->overrides, "override a key of the scenario: KEY=VALUE")->take_all();
  sub->add_option("--prefix", a->prefix, "topic name prefix")->capture_default_str();
  sub->add_option("--run-id", a->run_id, "run id, for the partition shown")
      ->check(RunIdCheck())
      ->capture_default_str();
  sub->add_flag("--json", a->json, "the same as one JSON object");
  registry->Add(sub, [a] { return Describe(a.get()); });
}

}  // namespace roadrig::cli
