// A participant of Fast DDS that is not of the run, for the security tests: on DOMAIN in the
// partition of RUN_ID, with the project's QoS file, with or without credentials.
//   intruder read-state DOMAIN RUN_ID QOS SECONDS [DIR IDENTITY]
//       reads the state topic for SECONDS and prints "states N" (the samples it got)
//   intruder write-driver DOMAIN RUN_ID QOS SECONDS
//       writes DriverCommand samples of the run's steps (a hard left lock, strength 1000, the
//       strongest there is) for SECONDS; prints "commands N"
//   intruder write-state DOMAIN RUN_ID QOS DIR IDENTITY
//       tries to create a writer of the state topic; prints the error and exits 3 when refused
//   intruder mute-plant DOMAIN RUN_ID QOS SECONDS DIR IDENTITY
//       a participant named as the run's plant, authenticated, that says nothing for SECONDS
//       (a plant whose handshake with its peers stalled looks so to them)
// Exit 0, 1 on a failure to join, 2 on bad usage, 3 on write-state refused.

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "runtime/dds_bus.h"
#include "runtime/header.h"
#include "runtime/security.h"

namespace {

using namespace roadrig;
using namespace std::chrono_literals;

transport::BusOptions Options(char** argv, int argc, int dir_at) {
  transport::BusOptions o;
  o.domain_id = std::stoi(argv[2]);
  o.run_id = argv[3];
  o.qos_file = argv[4];
  o.participant_name = "intruder";
  if (argc > dir_at + 1) {
    const std::string why = security::Check(argv[dir_at], argv[dir_at + 1],
                                            std::string(argv[dir_at + 1]) == "plant"     ? "plant"
                                            : std::string(argv[dir_at + 1]) == "road"    ? "road"
                                            : std::string(argv[dir_at + 1]) == "monitor" ? "monitor"
                                                                                         : "driver",
                                            &o.security);
    if (!why.empty()) throw runtime::Error(why);
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr,
                 "usage: intruder read-state|write-driver|write-state DOMAIN RUN_ID QOS ...\n");
    return 2;
  }
  const std::string mode = argv[1];
  try {
    if (mode == "read-state") {
      runtime::DdsBus bus(Options(argv, argc, 6));
      runtime::Reader<msg::VehicleState> reader(&bus);
      const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(std::stoi(argv[5]));
      long n = 0;
      msg::VehicleState s;
      while (std::chrono::steady_clock::now() < end) n += reader.Take(&s, 100ms) ? 1 : 0;
      std::printf("states %ld\n", n);
      return 0;
    }
    if (mode == "write-driver") {
      runtime::DdsBus bus(Options(argv, argc, 6));
      runtime::Writer<msg::DriverCommand> writer(&bus, 1000);
      const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(std::stoi(argv[5]));
      long n = 0;
      for (std::uint64_t k = 0; std::chrono::steady_clock::now() < end; k = (k + 1) % 20000) {
        msg::DriverCommand c;
        c.header(msg::MakeHeader(argv[3], k, 1000000, msg::kRoleDriver));
        c.delta_rad(0.5);
        n += writer.Write(c) ? 1 : 0;
        if (k % 100 == 0) std::this_thread::sleep_for(1ms);
      }
      std::printf("commands %ld\n", n);
      return 0;
    }
    if (mode == "mute-plant" && argc >= 8) {
      transport::BusOptions o = Options(argv, argc, 6);
      o.participant_name = "roadrig plant";  // the bus adds " run RUN_ID"
      runtime::DdsBus bus(o);
      std::this_thread::sleep_for(std::chrono::seconds(std::stoi(argv[5])));
      return 0;
    }
    if (mode == "write-state" && argc >= 7) {
      runtime::DdsBus bus(Options(argv, argc, 5));
      try {
        runtime::Writer<msg::VehicleState> writer(&bus);
      } catch (const runtime::Error& e) {
        std::printf("refused: %s\n", e.what());
        return 3;
      }
      std::printf("a writer of the state topic was created\n");
      return 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "intruder: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "intruder: bad usage\n");
  return 2;
}
