// `hydrolink info WORLD`: what a world holds and every parameter in force.
#pragma once

#include "hydrolink/driver/build.hpp"

#include <ostream>

namespace hydrolink::app {

void print_info(std::ostream &out, const driver::World &world);

}  // namespace hydrolink::app
