// A road process of "another author": it joins a run of SCENARIO (its parameter hash) but
// publishes another road on the road topic, the one of SCENARIO with the override ROAD. The
// plant's trace must then follow the topic, proof that the plant computes no input itself.
// With NAN_STEP, the sample of that step carries a NaN height (a peer that sends garbage).
// usage: foreign_road SCENARIO ROAD_OVERRIDE DOMAIN RUN_ID QOS [NAN_STEP]

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "road/node/road_node.h"
#include "runner/scenario.h"

int main(int argc, char** argv) {
  using namespace roadrig;
  if (argc != 6 && argc != 7) {
    std::fprintf(stderr,
                 "usage: foreign_road SCENARIO ROAD_OVERRIDE DOMAIN RUN_ID QOS [NAN_STEP]\n");
    return 2;
  }
  const runner::Scenario joined = runner::LoadScenario(argv[1]);
  const runner::Scenario other = runner::LoadScenario(argv[1], {argv[2]});
  node::NodeOptions options;
  options.domain_id = std::atoi(argv[3]);
  options.run_id = argv[4];
  options.qos_file = argv[5];
  node::ExchangeGrid grid;
  grid.steps = static_cast<std::uint64_t>(joined.exchange_steps());
  grid.integration_per_exchange =
      plant::WholeSteps(joined.exchange_step_s, joined.integration_step_s);
  grid.integration_step_s = joined.integration_step_s;
  grid.exchange_step_ns = std::llround(joined.exchange_step_s * 1e9);
  const runner::Road road = other.road;
  const double nan_t = argc == 7 ? grid.Time(std::strtoull(argv[6], nullptr, 10)) : -1.0;
  return road_node::RunRoadNode(options, grid,
                                runner::Sha256Hex(runner::CanonicalJson(joined.resolved)),
                                [&road, nan_t](double t) {
                                  road::WheelRoad w = runner::RoadAt(road, t);
                                  if (t == nan_t)
                                    w.u_m[0] = std::numeric_limits<double>::quiet_NaN();
                                  return w;
                                });
}
