// The plant's input gate (plant/node/input_gate.h): samples by step, refused ones counted by
// kind, the hold policy for a step without its sample, and what a late or re-sent sample is.

#include "plant/node/input_gate.h"

#include <gtest/gtest.h>

#include <string>

#include "plant/node/realtime.h"

namespace roadrig::plant_node {
namespace {

struct Sample {
  double value = 0.0;
  friend bool operator==(const Sample&, const Sample&) = default;
};

constexpr int kNan = msg::kBadNan, kRange = msg::kBadRange, kPast = msg::kBadPast,
              kFuture = msg::kBadFuture, kRunId = msg::kBadRunId;

TEST(InputGate, ItsOwnSampleAtEveryStep) {
  InputGate<Sample> gate("road", 16, {});
  std::string error;
  for (std::uint64_t k = 0; k < 40; ++k) {
    EXPECT_EQ(gate.Offer(k, {static_cast<double>(k)}, -1), Offered::Stored());
    EXPECT_TRUE(gate.Decided(k));
    Sample s;
    ASSERT_TRUE(gate.Resolve(k, true, &s, &error)) << error;
    EXPECT_EQ(s.value, static_cast<double>(k));
  }
  EXPECT_EQ(gate.counts().held, 0u);
  EXPECT_EQ(gate.counts().late, 0u);
  EXPECT_EQ(gate.counts().BadTotal(), 0u);
}

TEST(InputGate, TwoDifferentSamplesOfAStepAreAConflictNotADuplicate) {
  // The road (no ownership): a second, different sample of a step that is not integrated yet
  // means two writers (or one that changed its mind); neither is integrated, the policy holds
  // the last good sample, and the conflict is counted. An equal copy stays a duplicate.
  InputGate<Sample> gate("road", 16, {true, 2}, true);
  std::string error;
  Sample s;
  EXPECT_EQ(gate.Offer(0, {1.0}, -1), Offered::Stored());
  EXPECT_EQ(gate.Offer(0, {1.0}, -1), Offered::Stored());  // a re-send
  EXPECT_EQ(gate.counts().duplicates, 1u);
  ASSERT_TRUE(gate.Resolve(0, false, &s, &error));
  EXPECT_EQ(gate.Offer(1, {2.0}, -1), Offered::Stored());
  EXPECT_EQ(gate.Offer(1, {7.0}, -1), Offered::Conflict());
  EXPECT_EQ(gate.Offer(1, {2.0}, -1), Offered::Conflict());  // later copies neither
  EXPECT_TRUE(gate.Decided(1));
  ASSERT_TRUE(gate.Resolve(1, false, &s, &error)) << error;
  EXPECT_EQ(s.value, 1.0);  // held
  EXPECT_EQ(gate.counts().conflicts, 1u);
  EXPECT_EQ(gate.counts().held, 1u);
  EXPECT_EQ(gate.counts().duplicates, 1u);
  // Under ownership (the driver) the owner's is taken: no conflicts there.
  InputGate<Sample> owned("driver", 16, {true, 2});
  EXPECT_EQ(owned.Offer(0, {2.0}, -1), Offered::Stored());
  EXPECT_EQ(owned.Offer(0, {7.0}, -1), Offered::Stored());
  EXPECT_EQ(owned.counts().conflicts, 0u);
}

TEST(InputGate, AMissingStepHoldsTheLastGoodSampleAndCountsItLate) {
  InputGate<Sample> gate("road", 16, {true, 2});
  std::string error;
  Sample s;
  gate.Offer(0, {1.5}, -1);
  ASSERT_TRUE(gate.Resolve(0, true, &s, &error));
  EXPECT_FALSE(gate.Decided(1));
  ASSERT_TRUE(gate.Resolve(1, true, &s, &error));  // nothing by the deadline: held
  EXPECT_EQ(s.value, 1.5);
  ASSERT_TRUE(gate.Resolve(2, true, &s, &error));
  EXPECT_EQ(gate.hold_run(), 2u);
  EXPECT_EQ(gate.counts().late, 2u);
  EXPECT_EQ(gate.counts().held, 2u);
  EXPECT_EQ(gate.counts().first_held, 2u);  // step 1, + 1
  // The sample of step 1 arrives after its step was held: a late arrival, not a refused one.
  EXPECT_EQ(gate.Offer(1, {9.0}, -1), Offered::LateArrival());
  EXPECT_EQ(gate.counts().late_arrivals, 1u);
  EXPECT_EQ(gate.counts().bad[kPast], 0u);
  // A third held step in a row is more than max_held_steps 2: the run ends, named.
  EXPECT_FALSE(gate.Resolve(3, true, &s, &error));
  EXPECT_NE(error.find("road: 3 steps held in a row (to step 3), more than max_held_steps 2"),
            std::string::npos)
      << error;
  EXPECT_EQ(gate.counts().max_hold, 3u);
}

TEST(InputGate, BackToItsOwnSamplesAfterAHold) {
  InputGate<Sample> gate("driver", 16, {true, 5});
  std::string error;
  Sample s;
  gate.Offer(0, {1.0}, -1);
  gate.Resolve(0, true, &s, &error);
  gate.Resolve(1, true, &s, &error);
  gate.Offer(2, {2.0}, -1);
  ASSERT_TRUE(gate.Resolve(2, true, &s, &error));
  EXPECT_EQ(s.value, 2.0);
  EXPECT_EQ(gate.hold_run(), 0u);
  EXPECT_EQ(gate.counts().max_hold, 1u);
}

TEST(InputGate, StopPolicyEndsTheRunAtTheFirstMissingStep) {
  InputGate<Sample> gate("road", 16, {false, 250});
  std::string error;
  Sample s;
  gate.Offer(0, {1.0}, -1);
  ASSERT_TRUE(gate.Resolve(0, true, &s, &error));
  EXPECT_FALSE(gate.Resolve(1, true, &s, &error));
  EXPECT_EQ(error,
            "road: step 1: no sample by its deadline; the input policy (on_missing: stop) "
            "ends the run");
}

TEST(InputGate, ARefusedSampleDecidesItsStepWhichIsHeldNotLate) {
  InputGate<Sample> gate("road", 16, {true, 250});
  std::string error;
  Sample s;
  gate.Offer(0, {1.0}, -1);
  gate.Resolve(0, false, &s, &error);
  EXPECT_EQ(gate.Offer(1, {-1.0}, kNan), Offered::Refused(kNan));
  EXPECT_TRUE(gate.Decided(1));  // lockstep need not wait for it
  EXPECT_FALSE(gate.Has(1));
  ASSERT_TRUE(gate.Resolve(1, false, &s, &error));
  EXPECT_EQ(s.value, 1.0);
  EXPECT_EQ(gate.counts().bad[kNan], 1u);
  EXPECT_EQ(gate.counts().held, 1u);
  EXPECT_EQ(gate.counts().late, 0u);
  // Refused by range in lockstep: the same.
  gate.Offer(2, {5.0}, kRange);
  ASSERT_TRUE(gate.Resolve(2, false, &s, &error));
  EXPECT_EQ(gate.counts().bad[kRange], 1u);
}

TEST(InputGate, PastFutureForeignAndResentSamples) {
  InputGate<Sample> gate("road", 16, {});
  std::string error;
  Sample s;
  for (std::uint64_t k = 0; k < 20; ++k) {
    gate.Offer(k, {static_cast<double>(k)}, -1);
    gate.Resolve(k, false, &s, &error);
  }
  // A copy of a step just consumed: a re-send, counted as a duplicate.
  EXPECT_EQ(gate.Offer(19, {19.0}, -1), Offered::Stored());
  EXPECT_EQ(gate.counts().duplicates, 1u);
  // Another value for it, or a step long consumed: from the past.
  EXPECT_EQ(gate.Offer(19, {7.0}, -1), Offered::Refused(kPast));
  EXPECT_EQ(gate.Offer(0, {0.0}, -1), Offered::Refused(kPast));
  EXPECT_EQ(gate.counts().bad[kPast], 2u);
  // Beyond the window of 16 steps: the far future.
  EXPECT_EQ(gate.Offer(20 + 16, {1.0}, -1), Offered::Refused(kFuture));
  EXPECT_EQ(gate.counts().bad[kFuture], 1u);
  gate.OfferForeign();
  EXPECT_EQ(gate.counts().bad[kRunId], 1u);
  EXPECT_EQ(gate.counts().BadTotal(), 4u);
  // A second sample of a held step: the first stays.
  gate.Offer(20, {20.0}, -1);
  gate.Offer(20, {21.0}, -1);
  ASSERT_TRUE(gate.Resolve(20, false, &s, &error));
  EXPECT_EQ(s.value, 20.0);
  EXPECT_EQ(gate.counts().duplicates, 2u);
}

TEST(InputGate, TellsWhoSentTheSampleItGaveAndAHeldStepKeepsIt) {
  InputGate<Sample> gate("driver", 16, {true, 5});
  std::string error;
  Sample s;
  EXPECT_EQ(gate.last_origin(), 0u);  // nothing integrated yet
  EXPECT_EQ(gate.Offer(0, {1.0}, -1, 7), Offered::Stored());
  EXPECT_EQ(gate.Offer(1, {2.0}, -1, 9), Offered::Stored());
  ASSERT_TRUE(gate.Resolve(0, false, &s, &error));
  EXPECT_EQ(gate.last_origin(), 7u);
  ASSERT_TRUE(gate.Resolve(1, false, &s, &error));
  EXPECT_EQ(gate.last_origin(), 9u);
  ASSERT_TRUE(gate.Resolve(2, true, &s, &error));  // held: the sample of step 1, by 9
  EXPECT_EQ(s.value, 2.0);
  EXPECT_EQ(gate.last_origin(), 9u);
}

TEST(InputGate, ASwitchsSamplesForIntegratedStepsAreLateArrivalsNotFromThePast) {
  // Under ownership a new owner's first samples may be for steps integrated from the one before:
  // late arrivals of the switch. The same sender's, or a switch's far behind, are from the past.
  InputGate<Sample> gate("driver", 16, {true, 5});
  std::string error;
  Sample s;
  for (std::uint64_t k = 0; k < 40; ++k) {
    ASSERT_EQ(gate.Offer(k, {1.0}, -1, 7), Offered::Stored());
    ASSERT_TRUE(gate.Resolve(k, false, &s, &error));
  }
  EXPECT_EQ(gate.Offer(38, {2.0}, -1, 9, true), Offered::LateArrival());
  EXPECT_EQ(gate.counts().late_arrivals, 1u);
  EXPECT_EQ(gate.Offer(37, {2.0}, -1, 7, false),
            Offered::Refused(kPast));                                      // its own: from the past
  EXPECT_EQ(gate.Offer(10, {2.0}, -1, 9, true), Offered::Refused(kPast));  // beyond a window behind
  EXPECT_EQ(gate.counts().bad[kPast], 2u);
  EXPECT_EQ(gate.Offer(40, {2.0}, -1, 9, true),
            Offered::Stored());  // its first step in time: stored
  ASSERT_TRUE(gate.Resolve(40, false, &s, &error));
  EXPECT_EQ(gate.last_origin(), 9u);
  EXPECT_EQ(s.value, 2.0);
}

TEST(DeadlineClock, DeadlinesAreAbsolute) {
  const auto start = std::chrono::steady_clock::now();
  const DeadlineClock clock(start, 1000000);
  EXPECT_EQ(clock.Deadline(0), start);
  EXPECT_EQ(clock.Deadline(2500) - start, std::chrono::microseconds(2500000));
}

TEST(RealtimeSettings, WhatCannotBeAppliedIsAWarningNamingTheKey) {
  config::RealtimeSettings s;
  s.cpus = {1000};  // no such CPU here
  // --normal-scheduler: nothing but the CPUs asked for.
  const std::vector<std::string> warnings = runtime::ApplyScheduling(PlantScheduling(s, true));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("realtime.cpus: sched_setaffinity failed", 0), 0u) << warnings[0];
}

}  // namespace
}  // namespace roadrig::plant_node
