// `hydrolink parameters`: the parameter tables of docs/world-format.md, printed from the
// declarations beside the code (the step, each pressure solver, each force, the fluid's
// material). A test keeps the document equal to this output.
#pragma once

#include <ostream>

namespace hydrolink::app {

void print_parameter_tables(std::ostream &out);

}  // namespace hydrolink::app
