// FNV-1a, 64 bit: a fast checksum for telling files apart (checkpoints, world files), not a
// cryptographic hash.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace hydrolink {

inline std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

}  // namespace hydrolink
