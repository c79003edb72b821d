// Drives named joints through time-stamped waypoints (control/trajectory.hpp): PD tracking of
// the path's position and velocity, bounded by each joint's effort limit. The way a gantry, an
// arm or a pan-tilt head is scripted.
#pragma once

#include "hydrolink/control/controller.hpp"
#include "hydrolink/control/trajectory.hpp"
#include "hydrolink/scene/sdf_element.hpp"

#include <memory>
#include <vector>

namespace hydrolink::control {

struct TrajectoryDrive {
  std::string name;
  int joint;  // index into the model's joints
  Trajectory path;
  PdGains gains;  // <kp>, <kd>; default control/joint_plugin.hpp's
};

class JointTrajectory final : public Controller {
 public:
  explicit JointTrajectory(std::vector<TrajectoryDrive> drives);
  // Joints not driven get no effort.
  void command(double time, std::span<const JointState> joints,
               std::span<JointCommand> out) override;
  std::string describe() const override;  // each joint's gains

 private:
  std::vector<TrajectoryDrive> drives_;
};

std::unique_ptr<Controller> make_joint_trajectory(const scene::PluginElement &element,
                                                  const ModelJoints &model);

}  // namespace hydrolink::control
