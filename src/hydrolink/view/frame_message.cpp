#include "hydrolink/view/frame_message.hpp"

#include <bit>
#include <cstdint>
#include <cstring>

namespace hydrolink::view {
namespace {

static_assert(std::endian::native == std::endian::little, "the message is little-endian");

template <class T>
void put(std::string &out, const T &value) {
  out.append(reinterpret_cast<const char *>(&value), sizeof(T));
}

}  // namespace

std::string encode_frame(double time, double particle_radius, const io::FluidFrame &fluid,
                         const io::SurfaceFrame &bodies, const io::SolidParticles &solids,
                         const RunStatus &status) {
  const auto n = std::uint32_t(fluid.x.size());
  const auto nv = std::uint32_t(bodies.vertices.size()),
             nt = std::uint32_t(bodies.triangles.size()), ns = std::uint32_t(solids.size());
  std::string out;
  out.reserve(40 + 28 * std::size_t(n) + 12 * std::size_t(nv) + 16 * std::size_t(nt) +
              20 * std::size_t(ns));
  out.append("HLF3", 4);
  put(out, n);
  put(out, time);
  put(out, float(particle_radius));
  put(out, nv);
  put(out, nt);
  put(out, std::uint32_t(status.live) | std::uint32_t(status.paused) << 1);
  put(out, float(status.real_time_factor));
  put(out, ns);
  for (const Vec3f &x : fluid.x) put(out, x);
  for (const Vec3f &v : fluid.v) put(out, v.norm());
  for (const float p : fluid.pressure) put(out, p);
  for (const float rho : fluid.density) put(out, rho);
  for (const std::int32_t phase : fluid.phase) put(out, std::uint32_t(phase));
  for (const Vec3f &x : bodies.vertices) put(out, x);
  for (const auto &t : bodies.triangles) put(out, t);
  for (const std::int32_t body : bodies.body) put(out, body);
  for (const Vec3f &x : solids.x) put(out, x);
  for (const float s : solids.von_mises) put(out, s);
  for (const std::uint32_t k : solids.solid) put(out, k);
  return out;
}

}  // namespace hydrolink::view
