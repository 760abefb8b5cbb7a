// The topic types and the nodes' adapters: the common header, and every value through CDR and
// back bit for bit, so that a distributed run can equal an in-process one byte for byte.

#include "driver/node/adapters.h"

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <map>

#include "idl/roadrigPubSubTypes.h"
#include "monitor/node/adapters.h"
#include "plant/node/adapters.h"
#include "road/node/adapters.h"
#include "runtime/header.h"
#include "scenario/scenario.h"
#include "sim/run.h"
#include "tests/support/test_support.h"

namespace roadrig {
namespace {

// Serializes with the generated PubSubType and reads it back: what crosses the wire.
template <class Type, class Data>
Data ThroughCdr(const Data& in) {
  Type type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  Data copy = in;
  EXPECT_TRUE(type.serialize(&copy, &payload));
  Data out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

TEST(CommonHeader, StepTimeRunIdAndRole) {
  const msg::CommonHeader h = msg::MakeHeader("run-42", 1234, 1000000, msg::kRolePlant);
  EXPECT_EQ(msg::RunId(h), "run-42");
  EXPECT_EQ(h.step(), 1234u);
  EXPECT_EQ(h.sim_time_ns(), 1234000000);
  EXPECT_EQ(h.source_id(), msg::kRolePlant);
  const msg::CommonHeader back = ThroughCdr<msg::CommonHeaderPubSubType>(h);
  EXPECT_EQ(msg::RunId(back), "run-42");
  EXPECT_EQ(back.sim_time_ns(), 1234000000);
  // A run id too long for the field is cut, never overflows it.
  const std::string long_id(40, 'x');
  EXPECT_EQ(msg::RunId(msg::MakeHeader(long_id, 0, 1, msg::kRoleNone)), std::string(31, 'x'));
}

TEST(Adapters, StateTopicGivesTheTraceRowOfRoadrigRunBitForBit) {
  // Every output row of the pit run (wheel loads, slip angles and all) through the state topic.
  const scenario::Scenario s =
      scenario::LoadScenario(testing::SourcePath("scenarios/paper/pit.yaml"));
  const plant::Model model = scenario::MakeModel(s);
  int rows = 0;
  sim::RunScenario(s, model, [&](const plant::StepSample& sample) {
    const msg::CommonHeader h =
        msg::MakeHeader("t", static_cast<std::uint64_t>(rows), 10000000, msg::kRolePlant);
    const msg::VehicleState wire =
        ThroughCdr<msg::VehicleStatePubSubType>(plant_node::ToVehicleState(sample, h));
    const monitor::TraceValues direct = sim::TraceRowValues(sample);
    const monitor::TraceValues via_topic = monitor_node::ToTraceValues(wire, sample.t_s);
    ASSERT_EQ(std::memcmp(direct.data(), via_topic.data(), sizeof direct), 0) << "row " << rows;
    ++rows;
  });
  EXPECT_EQ(rows, 501);
}

TEST(Adapters, RoadAndDriverTopicsGiveTheExchangeSampleBitForBit) {
  const road::WheelRoad road{{0.1, -0.2, 1e-300, -0.0}, {3.0, 1.0 / 3.0, -7e-9, 0.5}};
  const msg::CommonHeader h = msg::MakeHeader("t", 7, 1000000, msg::kRoleRoad);
  const msg::RoadSample r = ThroughCdr<msg::RoadSamplePubSubType>(road_node::ToRoadSample(road, h));
  const double delta = 0.017453292519943295;
  const msg::DriverCommand d =
      ThroughCdr<msg::DriverCommandPubSubType>(driver_node::ToDriverCommand(delta, 16.0, h));
  const plant::InputSample sample = plant_node::ToInputSample(r, d);
  EXPECT_EQ(std::memcmp(&sample.delta_rad, &delta, sizeof delta), 0);
  EXPECT_EQ(std::memcmp(sample.u_m.data(), road.u_m.data(), sizeof road.u_m), 0);
  EXPECT_EQ(std::memcmp(sample.ud_m_per_s.data(), road.ud_m_per_s.data(), sizeof road.u_m), 0);
  EXPECT_EQ(d.steering_wheel_angle_rad(), 16.0 * delta);
  EXPECT_EQ(r.header().step(), 7u);
}

TEST(Adapters, RefusedSamplesAreNamedByKind) {
  const config::InputPolicy limits{.max_abs_delta_rad = 0.5, .max_abs_road_m = 0.2};
  msg::RoadSample road;
  msg::DriverCommand driver;
  EXPECT_EQ(plant_node::CheckValues(road, limits).kind, -1);
  EXPECT_EQ(plant_node::CheckValues(driver, limits).kind, -1);
  road.u_m()[2] = std::numeric_limits<double>::quiet_NaN();
  plant_node::Refusal r = plant_node::CheckValues(road, limits);
  EXPECT_EQ(r.kind, static_cast<int>(msg::kBadNan));
  EXPECT_EQ(plant_node::RefusalText(r), "u_m[2] = nan is not a finite number");
  road.u_m()[2] = 0.0;
  road.ud_m_per_s()[3] = -std::numeric_limits<double>::infinity();
  r = plant_node::CheckValues(road, limits);
  EXPECT_EQ(r.kind, static_cast<int>(msg::kBadInf));
  EXPECT_EQ(plant_node::RefusalText(r), "ud_m_per_s[3] = -inf is not a finite number");
  road.ud_m_per_s()[3] = 0.0;
  road.u_m()[1] = -0.25;  // beyond 0.2 m
  r = plant_node::CheckValues(road, limits);
  EXPECT_EQ(r.kind, static_cast<int>(msg::kBadRange));
  EXPECT_EQ(plant_node::RefusalText(r), "u_m[1] = -0.25 beyond the limit 0.2");
  road.u_m()[1] = 0.2;  // the limit itself is in range
  EXPECT_EQ(plant_node::CheckValues(road, limits).kind, -1);
  driver.delta_rad(std::numeric_limits<double>::infinity());
  EXPECT_EQ(plant_node::CheckValues(driver, limits).kind, static_cast<int>(msg::kBadInf));
  driver.delta_rad(-0.6);
  r = plant_node::CheckValues(driver, limits);
  EXPECT_EQ(r.kind, static_cast<int>(msg::kBadRange));
  EXPECT_EQ(plant_node::RefusalText(r), "delta_rad = -0.6 beyond the limit 0.5");
}

TEST(Adapters, MetricsTopicRoundTripsEveryMetricBitForBit) {
  // The metrics of a real run (every field distinct and non-trivial) through CDR and back: the
  // monitor's summary.json must equal the one of `roadrig run`.
  const scenario::Scenario s =
      scenario::LoadScenario(testing::SourcePath("scenarios/paper/pit.yaml"));
  const plant::Model model = scenario::MakeModel(s);
  const plant::Metrics m = sim::RunScenario(s, model, nullptr).metrics;
  const plant::Metrics back = plant_node::FromRunMetrics(ThroughCdr<msg::RunMetricsPubSubType>(
      plant_node::ToRunMetrics(m, msg::MakeHeader("t", 5000, 1000000, msg::kRolePlant))));
  EXPECT_EQ(sim::SummaryJson(s, back, ""), sim::SummaryJson(s, m, ""));
  EXPECT_EQ(back.samples, m.samples);
}

}  // namespace
}  // namespace roadrig
