// node::VanishWatch, the rule by which a peer counts as vanished, on a clock the test moves, and
// the participant names the diagnosis reads (runtime::ParseParticipantName).

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "runtime/bus.h"
#include "runtime/node_common.h"

namespace roadrig::node {
namespace {

using namespace std::chrono_literals;

class TestClock final : public runtime::Clock {
 public:
  runtime::TimePoint Now() const override { return now; }
  void SleepUntil(runtime::TimePoint deadline) override { now = deadline; }
  runtime::TimePoint now{std::chrono::seconds(100)};
};

TEST(VanishWatch, APeerNotAliveForTheGraceHasVanished) {
  TestClock clock;
  VanishWatch watch(&clock, 300ms);
  EXPECT_FALSE(watch.Vanished(0));  // never seen alive: not a vanish (not started yet)
  EXPECT_FALSE(watch.Vanished(1));
  EXPECT_FALSE(watch.Vanished(0));  // the lapse begins
  clock.now += 299ms;
  EXPECT_FALSE(watch.Vanished(0));
  clock.now += 1ms;
  EXPECT_TRUE(watch.Vanished(0));
}

TEST(VanishWatch, ASampleDuringALapseProvesThePeerAlive) {
  // Lockstep's confirmation: no liveliness and no data for the grace. A busy reader's
  // liveliness can lag its data; a sample restarts the lapse.
  TestClock clock;
  VanishWatch watch(&clock, 300ms);
  EXPECT_FALSE(watch.Vanished(1));
  EXPECT_FALSE(watch.Vanished(0));
  clock.now += 250ms;
  watch.Heard();
  clock.now += 250ms;  // 500 ms into the lapse, 250 ms after the sample
  EXPECT_FALSE(watch.Vanished(0));
  clock.now += 50ms;  // 300 ms after the last sample
  EXPECT_TRUE(watch.Vanished(0));
}

TEST(VanishWatch, AlivenessAgainEndsTheLapse) {
  TestClock clock;
  VanishWatch watch(&clock, 300ms);
  EXPECT_FALSE(watch.Vanished(1));
  EXPECT_FALSE(watch.Vanished(0));
  clock.now += 200ms;
  EXPECT_FALSE(watch.Vanished(1));
  EXPECT_FALSE(watch.Vanished(0));  // a new lapse, from here
  clock.now += 200ms;
  EXPECT_FALSE(watch.Vanished(0));
}

TEST(ParticipantName, RoundTripsRoleAndRunAndRefusesOtherPrograms) {
  std::string role, run;
  ASSERT_TRUE(runtime::ParseParticipantName(runtime::ParticipantName("roadrig plant", "lab1"),
                                            &role, &run));
  EXPECT_EQ(role, "plant");
  EXPECT_EQ(run, "lab1");
  EXPECT_FALSE(runtime::ParseParticipantName("RTI Admin Console", &role, &run));
  EXPECT_FALSE(runtime::ParseParticipantName("roadrig", &role, &run));
}

}  // namespace
}  // namespace roadrig::node
