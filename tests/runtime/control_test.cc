// The run-control channel's two sides alone, on the in-memory bus (runtime/control.h): the
// plant's admission takes one road, every driver and none of another launch into its run, and
// the binding of a joiner it did not take refuses the run once the plant starts.

#include "runtime/control.h"

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <memory>
#include <string>

#include "runtime/memory_bus.h"

namespace roadrig::node {
namespace {

using namespace std::chrono_literals;

RunMember Member(msg::Role role) { return {role, "h", 10, 1000000, 0, false}; }

// A process of launch `session` on the run: its bus and control.
struct Process {
  Process(runtime::SimWorld* world, const std::string& name, msg::Role role, std::uint64_t session)
      : bus(world->Join(name, "run")),
        control(Control::Create(bus.get(), bus.get(), Member(role))) {
    NodeOptions options;
    options.session = session;
    control->Apply(options);
  }
  std::unique_ptr<runtime::Joined> bus;
  std::unique_ptr<Control> control;
};

TEST(ControlSides, ThePlantAdmitsOneRoadEveryDriverAndNoneOfAnotherLaunchWhoRefuseThemselves) {
  runtime::SimWorld world;
  Process plant(&world, "plant", msg::kRolePlant, 7);
  Process road(&world, "road", msg::kRoleRoad, 7);
  Process second_road(&world, "second_road", msg::kRoleRoad, 7);
  Process driver(&world, "driver", msg::kRoleDriver, 7);
  Process stranger(&world, "stranger", msg::kRoleDriver, 8);  // another launch's
  std::size_t admitted = 0;
  std::map<std::string, WaitOutcome> outcome;
  std::map<std::string, std::string> errors;
  world.Hold();
  world.Spawn("plant", [&] {
    std::string error;
    EXPECT_EQ(
        plant.control->WaitFor({msg::kRoleRoad, msg::kRoleDriver}, msg::kCommandReady, 5s, &error),
        WaitOutcome::kDone)
        << error;
    // Everyone heard (the second road announces 50 ms after the first).
    world.SleepUntil(world.Now() + 200ms);
    EXPECT_TRUE(plant.control->Pump(0ms, &error)) << error;
    admitted = plant.control->admission().Admit();
    plant.control->Announce(msg::kCommandStart);
    return 0;
  });
  // The first road, the driver and the stranger ready before any actor runs (the order the
  // plant hears is what it admits by); the second road 50 ms later.
  road.control->Announce(msg::kCommandReady);
  driver.control->Announce(msg::kCommandReady);
  stranger.control->Announce(msg::kCommandReady);
  const auto joiner = [&](Process* p, const std::string& name, bool late) {
    world.Spawn(name, [&, p, name, late] {
      if (late) {
        world.SleepUntil(world.Now() + 50ms);
        p->control->Announce(msg::kCommandReady);
      }
      outcome[name] = p->control->WaitFor({msg::kRolePlant}, msg::kCommandStart, 5s, &errors[name]);
      return 0;
    });
  };
  joiner(&road, "road", false);
  joiner(&second_road, "second_road", true);
  joiner(&driver, "driver", false);
  joiner(&stranger, "stranger", false);
  world.Release();
  world.JoinAll();
  EXPECT_EQ(admitted, 2u);  // the first road and the driver of its launch
  EXPECT_EQ(outcome["road"], WaitOutcome::kDone) << errors["road"];
  EXPECT_EQ(outcome["driver"], WaitOutcome::kDone) << errors["driver"];
  EXPECT_EQ(outcome["second_road"], WaitOutcome::kEnded);
  EXPECT_TRUE(second_road.control->refused());
  EXPECT_NE(errors["second_road"].find("it started the run without this process"),
            std::string::npos)
      << errors["second_road"];
  // Another launch's plant holds the run id once it started: the stranger is refused too.
  EXPECT_EQ(outcome["stranger"], WaitOutcome::kEnded);
  EXPECT_TRUE(stranger.control->refused());
  EXPECT_NE(errors["stranger"].find("run id run is in use"), std::string::npos)
      << errors["stranger"];
}

}  // namespace
}  // namespace roadrig::node
