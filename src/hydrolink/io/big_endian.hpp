// Legacy VTK binary data is big-endian: 4-byte values (float, int32) are appended to an
// in-memory file in that byte order, whatever the machine's.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

namespace hydrolink::io {

template <class T>
void put_big_endian(std::vector<char> &buf, T value) {
  static_assert(sizeof(T) == 4);
  std::uint32_t u;
  std::memcpy(&u, &value, 4);
  if constexpr (std::endian::native == std::endian::little) u = __builtin_bswap32(u);
  const char *c = reinterpret_cast<const char *>(&u);
  buf.insert(buf.end(), c, c + 4);
}

}  // namespace hydrolink::io
