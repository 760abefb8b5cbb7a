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
