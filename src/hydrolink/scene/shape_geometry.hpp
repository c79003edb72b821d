// Facts about a collision or fluid shape that do not depend on where it is read from: whether
// its dimensions make a shape, and the box around it.
#pragma once

#include "hydrolink/scene/world_config.hpp"

#include <Eigen/Geometry>

#include <optional>
#include <string>

namespace hydrolink::scene {

// What is wrong with the shape's dimensions ("radius must be positive"), if anything.
std::optional<std::string> dimension_error(const Shape &shape);

// The world-aligned box around a finite shape placed at `pose`.
Eigen::AlignedBox3d world_bounds(const Shape &shape, const Pose &pose);

}  // namespace hydrolink::scene
