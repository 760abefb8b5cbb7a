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

// The enums of the IDL keep the numbers of the unsigned long constants they replaced (protocol
// 3): their first enumerator is the 0 of a field left out.
static_assert(msg::kRoleNone == 0 && msg::kRolePlant == 1 && msg::kRoleRoad == 2 &&
              msg::kRoleDriver == 3 && msg::kRoleMonitor == 4);
static_assert(msg::kCommandNone == 0 && msg::kCommandReady == 1 && msg::kCommandStart == 2 &&
              msg::kCommandEnd == 3 && msg::kCommandAbort == 4);
static_assert(msg::kClockUnset == 0 && msg::kClockLockstep == 1 && msg::kClockRealtime == 2);
static_assert(msg::kOnMissingUnset == 0 && msg::kOnMissingHold == 1 && msg::kOnMissingStop == 2);
static_assert(msg::kSourceUnsaid == 0 && msg::kSourceScenario == 1 && msg::kSourceExternal == 2);
static_assert(msg::kEventNone == 0 && msg::kEventPeerVanished == 1 &&
              msg::kEventPeerRejoined == 2 && msg::kEventPolicyStop == 3 &&
              msg::kEventHoldBegan == 4);

TEST(TopicTypes, AnEnumIsFourBytesOfItsNumberWhereTheUnsignedLongWas) {
  msg::RunControl m;
  m.header(msg::MakeHeader("r", 0, 1, msg::kRoleMonitor));
  m.command(msg::kCommandAbort);
  m.clock(msg::kClockRealtime);
  msg::RunControlPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  ASSERT_TRUE(type.serialize(&m, &payload));
  // Little-endian XCDR1 after the 4 bytes of encapsulation: CommonHeader.source_id at 48 (run id
  // 32, step and time 8 each), RunControl.command at 52, clock at 148 (the hash's 65 bytes, the
  // steps aligned to 8 at 128 and the step's length, reads at 144).
  const auto at = [&](std::size_t offset) {
    std::uint32_t v = 0;
    std::memcpy(&v, payload.data + 4 + offset, sizeof v);
    return v;
  };
  EXPECT_EQ(at(48), 4u);
  EXPECT_EQ(at(52), 4u);
  EXPECT_EQ(at(148), 2u);
  // A number beyond the enum crosses as it is: its reader must check it (node::InvalidControl).
  m.command(static_cast<msg::Command>(9));
  const msg::RunControl back = ThroughCdr<msg::RunControlPubSubType>(m);
  EXPECT_EQ(static_cast<std::uint32_t>(back.command()), 9u);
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
