// Uses the installed roadrig package: a DriverCommand through its CDR type support and back, the
// plant core refusing parameters that cannot make a model, and the IDL and QoS files it exports.
#include <fastcdr/Cdr.h>
#include <fastrtps/rtps/common/SerializedPayload.h>
#include <roadrig/idl/roadrig.h>
#include <roadrig/idl/roadrigPubSubTypes.h>
#include <roadrig/plant/core/model.h>

#include <cstdio>
#include <filesystem>

int main() {
  roadrig::msg::DriverCommand sent;
  sent.header().step(42);
  sent.delta_rad(0.0123456789);
  sent.ownership_strength(7);
  roadrig::msg::DriverCommandPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sent)());
  roadrig::msg::DriverCommand back;
  if (!type.serialize(&sent, &payload) || !type.deserialize(&payload, &back)) {
    std::puts("consumer: the DriverCommand did not go through CDR");
    return 1;
  }
  if (back.header().step() != 42 || back.delta_rad() != 0.0123456789 ||
      back.ownership_strength() != 7) {
    std::puts("consumer: the DriverCommand came back changed");
    return 1;
  }
  roadrig::plant::ModelError error;
  if (roadrig::plant::Model::Create(roadrig::plant::VehicleParams{}, 10.0, &error)) {
    std::puts("consumer: a model of zero masses was made");
    return 1;
  }
  if (!std::filesystem::exists(IDL_FILE) ||
      !std::filesystem::exists(std::filesystem::path(QOS_DIR) / "local.xml")) {
    std::puts("consumer: the IDL or the QoS files are not where the package says");
    return 1;
  }
  std::printf("consumer: %s type %s, model refused as expected\n", IDL_FILE, type.getName());
  return 0;
}
