// Files are written under a temporary name and renamed into place, so that a reader (or a
// killed run) never sees a half-written file.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

namespace hydrolink::io {

// Calls write(stream) on a temporary file next to `path`, then renames it to `path`.
// Throws std::runtime_error naming the file when it cannot be written.
void write_atomically(const std::filesystem::path &path,
                      const std::function<void(std::ostream &)> &write);

}  // namespace hydrolink::io
