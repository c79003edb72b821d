// Files are written under a temporary name and renamed into place, so that a reader (or a
// killed run) never sees a half-written file.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace hydrolink::io {

// Calls write(stream) on a temporary file next to `path`, then renames it to `path`. Throws
// OutputError ("PATH: reason") when it cannot be written, with the temporary file removed.
void write_atomically(const std::filesystem::path &path,
                      const std::function<void(std::ostream &)> &write);

// create_directories for output: throws OutputError ("PATH: reason").
void create_output_directories(const std::filesystem::path &path);

// The reason for the last failed write, from errno ("No space left on device").
std::string last_write_error();

}  // namespace hydrolink::io
