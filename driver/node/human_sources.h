#pragma once
// The person at the wheel of `roadrig driver --input`: a Linux evdev device (game controller,
// steering wheel), a recording of one (a file of input events, replayed against simulation time,
// so deterministic), or the keyboard of the terminal the driver runs in.

#include <memory>
#include <string>

#include "driver/core/human_input.h"
#include "driver/node/driver_node.h"

namespace roadrig::driver_node {

/// What `--input` names: "evdev:PATH", "events:FILE" or "keyboard"; never null. Throws
/// runtime::Error saying why for a bad spec, a device that cannot be opened or a file that cannot
/// be read. `engaged` is how the person starts (a press of the engage button, or 'e' on the
/// keyboard, toggles it).
std::unique_ptr<HumanInput> OpenHumanInput(const std::string& spec,
                                           const driver::HumanInputParams& params, bool engaged);

}  // namespace roadrig::driver_node
