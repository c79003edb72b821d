// A run's output could not be written (a full disk, a file too large, no permission): thrown
// with "PATH: reason", after the file that failed has been removed or restored, so a reader
// never finds a partial one.
#pragma once

#include <stdexcept>
#include <string>

namespace hydrolink::io {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hydrolink::io
