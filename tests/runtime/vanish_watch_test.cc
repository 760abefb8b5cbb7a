// node::VanishWatch, the rule by which a peer counts as vanished, on a clock the test moves, and
// what the diagnosis reads of a participant's name (runtime::ParticipantNamed).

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

TEST(VanishWatch, RealTimeAPeerNotAliveForTheGraceHasVanished) {
  TestClock clock;
  VanishWatch watch = VanishWatch::For(&clock, true);  // 50 ms
  EXPECT_FALSE(watch.Vanished(0, 0));  // never seen alive: not a vanish (not started yet)
  EXPECT_FALSE(watch.Vanished(1, 1));
  EXPECT_FALSE(watch.Vanished(0, 1));  // the lapse begins
  clock.now += 49ms;
  EXPECT_FALSE(watch.Vanished(0, 1));
  clock.now += 1ms;
  EXPECT_TRUE(watch.Vanished(0, 1));
}

TEST(VanishWatch, RealTimeWritersThatLeftCountAfterTheGraceToo) {
  TestClock clock;
  VanishWatch watch = VanishWatch::For(&clock, true);
  EXPECT_FALSE(watch.Vanished(1, 1));
  EXPECT_FALSE(watch.Vanished(0, 0));
  clock.now += 50ms;
  EXPECT_TRUE(watch.Vanished(0, 0));
}

TEST(VanishWatch, LockstepWritersThatLeftHaveVanishedAtOnce) {
  // The participant's lease ended (or the peer quit): that is the confirmation.
  TestClock clock;
  VanishWatch watch = VanishWatch::For(&clock, false);
  EXPECT_FALSE(watch.Vanished(0, 0));  // not matched yet: not started
  EXPECT_FALSE(watch.Vanished(1, 1));
  EXPECT_TRUE(watch.Vanished(0, 0));
  EXPECT_STREQ(watch.why(), "its writer left: its participant's lease ended or it quit");
}

TEST(VanishWatch, LockstepALapseAloneIsConfirmedOnlyAfterTwoSecondsWithNoSample) {
  // A process starved of CPU can miss its 200 ms lease while alive: in lockstep (no deadline)
  // that alone must not end a run; its participant's lease or 2 s without a sample does.
  TestClock clock;
  VanishWatch watch = VanishWatch::For(&clock, false);
  EXPECT_FALSE(watch.Vanished(1, 1));
  EXPECT_FALSE(watch.Vanished(0, 1));
  clock.now += 1999ms;
  EXPECT_FALSE(watch.Vanished(0, 1));
  clock.now += 1ms;
  EXPECT_TRUE(watch.Vanished(0, 1));
  EXPECT_STREQ(watch.why(), "its writer lost liveliness, and no sample of it came");
}

TEST(VanishWatch, ASampleDuringALapseProvesThePeerAlive) {
  // A busy reader's liveliness can lag its data; a sample restarts the lapse.
  TestClock clock;
  VanishWatch watch(&clock, 300ms, false);
  EXPECT_FALSE(watch.Vanished(1, 1));
  EXPECT_FALSE(watch.Vanished(0, 1));
  clock.now += 250ms;
  watch.Heard();
  clock.now += 250ms;  // 500 ms into the lapse, 250 ms after the sample
  EXPECT_FALSE(watch.Vanished(0, 1));
  clock.now += 50ms;  // 300 ms after the last sample
  EXPECT_TRUE(watch.Vanished(0, 1));
}

TEST(VanishWatch, AlivenessAgainEndsTheLapse) {
  TestClock clock;
  VanishWatch watch(&clock, 300ms, false);
  EXPECT_FALSE(watch.Vanished(1, 1));
  EXPECT_FALSE(watch.Vanished(0, 1));
  clock.now += 200ms;
  EXPECT_FALSE(watch.Vanished(1, 1));
  EXPECT_FALSE(watch.Vanished(0, 1));  // a new lapse, from here
  clock.now += 200ms;
  EXPECT_FALSE(watch.Vanished(0, 1));
}

TEST(ParticipantName, RoundTripsRoleAndRunAndRefusesOtherPrograms) {
  const runtime::Participant plant =
      runtime::ParticipantNamed(runtime::ParticipantName("roadrig plant", "lab1"));
  EXPECT_TRUE(plant.roadrig);
  EXPECT_EQ(plant.process, "plant");
  EXPECT_EQ(plant.role, msg::kRolePlant);
  EXPECT_EQ(plant.run_id, "lab1");
  EXPECT_EQ(plant.name, "roadrig plant run lab1");
  // A process of the project that takes no role in a run.
  const runtime::Participant doctor =
      runtime::ParticipantNamed(runtime::ParticipantName("roadrig doctor", "*"));
  EXPECT_TRUE(doctor.roadrig);
  EXPECT_EQ(doctor.process, "doctor");
  EXPECT_EQ(doctor.role, msg::kRoleNone);
  EXPECT_EQ(doctor.run_id, "*");
  for (const char* other : {"RTI Admin Console", "roadrig", "roadrig run x"}) {
    const runtime::Participant p = runtime::ParticipantNamed(other);
    EXPECT_FALSE(p.roadrig) << other;
    EXPECT_EQ(p.role, msg::kRoleNone) << other;
    EXPECT_EQ(p.run_id, "") << other;
    EXPECT_EQ(p.name, other);
  }
}

}  // namespace
}  // namespace roadrig::node
