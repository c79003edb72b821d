// The one exception type for bad input (a world file, a mesh, a checkpoint, a parameter),
// thrown from every layer; the CLI turns it into exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace hydrolink {

// what() reads "FILE:LINE: <element>: what is wrong" (LINE omitted when unknown).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hydrolink
