// The driver's side of output: copies the world's state at this instant into an io::Snapshot.
#pragma once

#include "hydrolink/driver/build.hpp"
#include "hydrolink/io/snapshot.hpp"

namespace hydrolink::driver {

// Reads the rigid world's link and joint states now; the wrenches are the last exchange's.
io::Snapshot take_snapshot(const World &world);

}  // namespace hydrolink::driver
