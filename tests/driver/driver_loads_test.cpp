// Joint loads and support forces of the driver.
#include <gtest/gtest.h>

#include "driver_stand.h"

namespace ridersim::driver {
namespace {
}  // namespace
}  // namespace ridersim::driver
