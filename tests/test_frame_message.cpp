// The viewer's frame message, field by field at the offsets frame_message.hpp documents (the
// page reads it by those offsets).
#include "hydrolink/view/frame_message.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <iostream>

namespace hydrolink {
namespace {

template <class T>
T at(const std::string &message, std::size_t offset) {
  T value;
  std::memcpy(&value, message.data() + offset, sizeof(T));
  return value;
}

TEST(FrameMessage, FieldsSitAtTheDocumentedOffsets) {
  io::FluidFrame fluid;
  fluid.x = {Vec3f(1, 2, 3), Vec3f(-1, 0.5f, 0)};
  fluid.v = {Vec3f(3, 4, 0), Vec3f(0, 0, -2)};
  fluid.pressure = {100.0f, 250.0f};
  fluid.density = {998.0f, 1003.0f};
  fluid.phase = {0, 2};
  io::SurfaceFrame bodies;
  bodies.vertices = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 1, 0)};
  bodies.triangles = {{0, 1, 2}};
  bodies.body = {3};
  io::SolidParticles solids;
  solids.x = {Vec3f(0, 0, 1), Vec3f(0, 0, 2), Vec3f(0.5f, 0, 3)};
  solids.von_mises = {10.0f, 20.0f, 30.0f};
  solids.solid = {0, 0, 1};
  const std::string m = view::encode_frame(1.25, 0.004, fluid, bodies, solids, {true, true, 0.5});

  const std::size_t n = 2, nv = 3, nt = 1, ns = 3;
  ASSERT_EQ(m.size(), 40 + 4 * (3 * n + 4 * n) + 4 * (3 * nv + 3 * nt + nt) + 4 * 5 * ns);
  EXPECT_EQ(m.substr(0, 4), "HLF3");
  EXPECT_EQ(at<std::uint32_t>(m, 4), n);
  EXPECT_EQ(at<double>(m, 8), 1.25);
  EXPECT_EQ(at<float>(m, 16), 0.004f);
  EXPECT_EQ(at<std::uint32_t>(m, 20), nv);
  EXPECT_EQ(at<std::uint32_t>(m, 24), nt);
  EXPECT_EQ(at<std::uint32_t>(m, 28), 3u);  // live and paused
  EXPECT_EQ(at<float>(m, 32), 0.5f);
  EXPECT_EQ(at<std::uint32_t>(m, 36), ns);
  std::size_t o = 40;
  EXPECT_EQ(at<float>(m, o + 4 * 4), 0.5f);  // the second particle's y
  o += 4 * 3 * n;
  EXPECT_EQ(at<float>(m, o), 5.0f);  // speed
  o += 4 * n;
  EXPECT_EQ(at<float>(m, o + 4), 250.0f);  // pressure
  o += 4 * n;
  EXPECT_EQ(at<float>(m, o), 998.0f);  // density
  o += 4 * n;
  EXPECT_EQ(at<std::uint32_t>(m, o + 4), 2u);  // phase
  o += 4 * n;
  EXPECT_EQ(at<float>(m, o + 4 * 7), 1.0f);  // the third vertex's y
  o += 4 * 3 * nv;
  EXPECT_EQ(at<std::uint32_t>(m, o + 8), 2u);  // the triangle's last vertex
  o += 4 * 3 * nt;
  EXPECT_EQ(at<std::int32_t>(m, o), 3);  // its body
  o += 4 * nt;
  EXPECT_EQ(at<float>(m, o + 4 * 6), 0.5f);  // the third solid particle's x
  o += 4 * 3 * ns;
  EXPECT_EQ(at<float>(m, o + 4), 20.0f);  // von Mises stress
  o += 4 * ns;
  EXPECT_EQ(at<std::uint32_t>(m, o + 8), 1u);  // solid
  o += 4 * ns;
  EXPECT_EQ(o, m.size());
  std::cout << m.size() << " bytes for " << n << " particles, " << nt << " triangle and " << ns
            << " solid particles\n";

  // A replay frame says neither live nor paused.
  EXPECT_EQ(at<std::uint32_t>(view::encode_frame(0.0, 0.004, fluid, bodies, {}), 28), 0u);
}

}  // namespace
}  // namespace hydrolink
