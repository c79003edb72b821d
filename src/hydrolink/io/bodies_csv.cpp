#include "hydrolink/io/bodies_csv.hpp"

#include <fmt/format.h>

#include <iterator>
#include <string>

namespace hydrolink::io {

BodyTable::BodyTable(const std::filesystem::path &path)
    : out_(path, "time,model,link,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz") {}

void BodyTable::add(double time, std::span<const scene::Link> links,
                    std::span<const rigid::LinkState> states,
                    std::span<const rigid::Wrench> mean_wrenches) {
  std::string rows;
  for (std::size_t k = 0; k < links.size(); ++k) {
    const rigid::LinkState &s = states[k];
    const Eigen::Quaterniond q(s.pose.linear());
    const Vec3 &c = s.center_of_mass, &v = s.linear_velocity, &w = s.angular_velocity;
    const Vec3 &f = mean_wrenches[k].force, &t = mean_wrenches[k].torque;
    fmt::format_to(
        std::back_inserter(rows),
        "{:.9g},{},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},"
        "{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n",
        time, links[k].model, links[k].name, c.x(), c.y(), c.z(), q.w(), q.x(), q.y(), q.z(), v.x(),
        v.y(), v.z(), w.x(), w.y(), w.z(), f.x(), f.y(), f.z(), t.x(), t.y(), t.z());
  }
  out_.append(rows);
}

}  // namespace hydrolink::io
