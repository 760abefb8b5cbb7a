// A road process of "another author": it joins a run of SCENARIO (its parameter hash) but
// publishes another road on the road topic, the one of SCENARIO with the override ROAD. The
// plant's trace must then follow the topic, proof that the plant computes no input itself.
// BAD makes it a peer that sends garbage: a step number K puts a NaN height into the sample of
// step K; "mix" sends one bad sample of every kind the plant refuses: a NaN height (step 2500),
// a height beyond the limit (3000), an infinite rate (3500), and from a second writer once the
// plant passed step 1000, a sample of step 0 (the past), of step 1000000 (the far future) and
// one of another run.
// usage: foreign_road SCENARIO ROAD_OVERRIDE DOMAIN RUN_ID QOS [BAD] [--set KEY=VALUE ...]
//        [--clock realtime]

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "road/node/road_process.h"
#include "runtime/header.h"
#include "runtime/log.h"
#include "runtime/process.h"
#include "runtime/producer.h"
#include "scenario/scenario.h"

namespace {

using namespace roadrig;

// The second writer of "mix": the samples whose step or run id is wrong.
int Rogue(const node::NodeOptions& options, const node::ExchangeGrid& grid) {
  std::string error;
  std::unique_ptr<runtime::Joined> bus;
  std::unique_ptr<runtime::Writer<msg::RoadSample>> writer;
  std::unique_ptr<node::Pacer> pacer;
  try {
    bus = runtime::JoinBus(options, "roadrig rogue road");
    writer = std::make_unique<runtime::Writer<msg::RoadSample>>(bus.get());
    pacer = node::Pacer::Create(bus.get(), bus.get(), 0, false);
  } catch (const runtime::Error& e) {
    log::Error("rogue: {}", e.what());
    return 1;
  }
  writer->WaitForReaders(1, std::chrono::seconds(30));  // the plant
  std::uint64_t progress = 0;
  while (progress < 1000) {
    if (!pacer->Latest(&progress, 30.0, &error)) {
      log::Error("rogue: {}", error);
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  msg::RoadSample s;
  s.header(msg::MakeHeader(options.run_id, 0, grid.exchange_step_ns, msg::kRoleRoad));
  writer->Write(s);  // step 0, long consumed
  s.header(msg::MakeHeader(options.run_id, 1000000, grid.exchange_step_ns, msg::kRoleRoad));
  writer->Write(s);  // far beyond the window
  s.header(msg::MakeHeader("another-run", progress + 500, grid.exchange_step_ns, msg::kRoleRoad));
  writer->Write(s);
  writer->Flush(std::chrono::seconds(5));
  std::printf("rogue: sent past, future and foreign-run samples at progress %llu\n",
              static_cast<unsigned long long>(progress));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  log::Init("foreign_road", log::Level::kInfo);
  if (argc < 6) {
    log::Error(
        "usage: foreign_road SCENARIO ROAD_OVERRIDE DOMAIN RUN_ID QOS [BAD] "
        "[--set KEY=VALUE ...]");
    return 2;
  }
  log::SetRunId(argv[4]);
  int next = 6;
  const std::string bad = argc > 6 && std::strcmp(argv[6], "--set") != 0 ? argv[next++] : "";
  std::vector<std::string> overrides;
  bool realtime = false;
  for (; next + 1 < argc; next += 2) {
    if (std::strcmp(argv[next], "--clock") == 0) {
      realtime = std::strcmp(argv[next + 1], "realtime") == 0;
    } else {
      overrides.push_back(argv[next + 1]);
    }
  }
  const scenario::Scenario joined = scenario::LoadScenario(argv[1], overrides);
  overrides.push_back(argv[2]);
  const scenario::Scenario other = scenario::LoadScenario(argv[1], overrides);
  node::NodeOptions options;
  options.domain_id = std::atoi(argv[3]);
  options.run_id = argv[4];
  options.qos_file = argv[5];
  options.realtime = realtime;
  node::ExchangeGrid grid;
  grid.steps = static_cast<std::uint64_t>(joined.exchange_steps());
  grid.integration_per_exchange =
      plant::WholeSteps(joined.exchange_step_s, joined.integration_step_s);
  grid.integration_step_s = joined.integration_step_s;
  grid.exchange_step_ns = std::llround(joined.exchange_step_s * 1e9);
  const bool mix = bad == "mix";
  const double nan_t = mix ? grid.Time(2500) : bad.empty() ? -1.0 : grid.Time(std::stoull(bad));
  const double range_t = mix ? grid.Time(3000) : -1.0;
  const double inf_t = mix ? grid.Time(3500) : -1.0;
  int rogue_code = 0;
  std::thread rogue;
  if (mix) rogue = std::thread([&] { rogue_code = Rogue(options, grid); });
  const scenario::Road road = other.road;
  const int code = road_node::RunRoadNode(
      options, grid, scenario::Sha256Hex(scenario::CanonicalJson(joined.resolved)),
      [&](double t) {
        road::WheelRoad w = scenario::RoadAt(road, t);
        if (t == nan_t) w.u_m[0] = std::numeric_limits<double>::quiet_NaN();
        if (t == range_t) w.u_m[1] = 5.0;
        if (t == inf_t) w.ud_m_per_s[2] = std::numeric_limits<double>::infinity();
        return w;
      },
      road_node::RoadIdentity{"foreign_road", false});  // another road than the scenario's
  if (rogue.joinable()) rogue.join();
  return code != 0 ? code : rogue_code;
}
