// A plain Fast DDS round trip between two processes, through the project's transport and QoS
// (the lockstep profile): the limit of one round trip per step that a closed loop cannot beat.
// usage: pingpong ping|pong DOMAIN RUN_ID QOS [ROUNDS]. `ping` prints the round-trip times.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "runtime/header.h"
#include "runtime/log.h"
#include "runtime/transport.h"

int main(int argc, char** argv) {
  using namespace roadrig;
  using namespace std::chrono_literals;
  log::Init("pingpong", log::Level::kInfo);
  if (argc < 5) {
    log::Error("usage: pingpong ping|pong DOMAIN RUN_ID QOS [ROUNDS]");
    return 2;
  }
  log::SetRunId(argv[3]);
  const std::string mode = argv[1];
  const int rounds = argc > 5 ? std::atoi(argv[5]) : 5000;
  std::unique_ptr<transport::DdsParticipant> bus;
  // ping writes "road" samples and reads "driver" samples; pong the other way round.
  std::unique_ptr<runtime::Writer<msg::RoadSample>> out_road;
  std::unique_ptr<runtime::Reader<msg::RoadSample>> in_road;
  std::unique_ptr<runtime::Writer<msg::DriverCommand>> out_cmd;
  std::unique_ptr<runtime::Reader<msg::DriverCommand>> in_cmd;
  try {
    bus =
        transport::DdsParticipant::Create({std::atoi(argv[2]), argv[3], "pingpong", argv[4], mode});
    if (mode == "ping") {
      out_road = std::make_unique<runtime::Writer<msg::RoadSample>>(
          transport::DdsWriter<msg::RoadSample>::Create(bus.get()));
      in_cmd = std::make_unique<runtime::Reader<msg::DriverCommand>>(
          transport::DdsReader<msg::DriverCommand>::Create(bus.get()));
    } else if (mode == "pong") {
      in_road = std::make_unique<runtime::Reader<msg::RoadSample>>(
          transport::DdsReader<msg::RoadSample>::Create(bus.get()));
      out_cmd = std::make_unique<runtime::Writer<msg::DriverCommand>>(
          transport::DdsWriter<msg::DriverCommand>::Create(bus.get()));
    }
  } catch (const runtime::Error& e) {
    log::Error("{}", e.what());
    return 1;
  }
  if (mode == "pong") {
    if (!out_cmd->WaitForReaders(1, 30s)) return 1;
    msg::RoadSample s;
    for (int i = 0; i < rounds; ++i) {
      if (!in_road->Take(&s, 30s)) return 1;
      msg::DriverCommand c;
      c.header(s.header());
      out_cmd->Write(c);
    }
    out_cmd->Flush(2s);
    return 0;
  }
  if (!out_road->WaitForReaders(1, 30s)) return 1;
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(rounds));
  msg::RoadSample s;
  msg::DriverCommand c;
  for (int i = 0; i < rounds; ++i) {
    s.header(msg::MakeHeader(argv[3], static_cast<std::uint64_t>(i), 1000000, msg::kRoleRoad));
    const auto start = std::chrono::steady_clock::now();
    out_road->Write(s);
    if (!in_cmd->Take(&c, 30s)) return 1;
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  std::sort(us.begin(), us.end());
  double sum = 0.0;
  for (const double u : us) sum += u;
  std::printf("round trips %d: mean %.1f us, p50 %.1f us, p99 %.1f us, max %.1f us\n", rounds,
              sum / rounds, us[us.size() / 2], us[us.size() * 99 / 100], us.back());
  std::printf("round trips per second (1 / mean): %.0f\n", 1e6 / (sum / rounds));
  return 0;
}
