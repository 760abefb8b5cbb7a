// A fixture for purity.check_refuses_a_device_header: a "core" file that reads a device.
#include <linux/input.h>

#include <cmath>

int DeviceCode() { return static_cast<int>(std::abs(ABS_X)); }
