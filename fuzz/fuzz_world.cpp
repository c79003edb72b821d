// libFuzzer target: scene::load_world() on arbitrary world file text (SDF with the
// hydrolink::Fluid plugin element). InputError is the expected outcome of bad input; any
// other exception escapes and aborts, as a crash would.
//
// The input is written to SCRATCH/world/world.sdf, where SCRATCH also links models/ (so the
// amphibot worlds' ../models/... includes resolve) and meshes/ and world/meshes/ (tests/meshes,
// for mesh collisions by relative path).
#include "fuzz_support.hpp"

#include "hydrolink/input_error.hpp"
#include "hydrolink/scene/load_world.hpp"

#include <ignition/common/Console.hh>

namespace {

namespace fs = std::filesystem;

struct Sandbox {
  hydrolink::fuzz::ScratchDir scratch;
  fs::path file;

  Sandbox() {
    const fs::path source = HYDROLINK_SOURCE_DIR;
    const fs::path &root = scratch.path();
    fs::create_directory(root / "world");
    fs::create_directory_symlink(source / "models", root / "models");
    fs::create_directory_symlink(source / "tests" / "meshes", root / "meshes");
    fs::create_directory_symlink(source / "tests" / "meshes", root / "world" / "meshes");
    file = root / "world" / "world.sdf";
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  static const Sandbox sandbox = [] {
    ignition::common::Console::SetVerbosity(0);  // mesh loader errors become InputErrors anyway
    return Sandbox();
  }();
  hydrolink::fuzz::write_file(sandbox.file, data, size);
  try {
    (void)hydrolink::scene::load_world(sandbox.file.string());
  } catch (const hydrolink::InputError &e) {
    hydrolink::fuzz::report(e.what());
    return 0;
  }
  hydrolink::fuzz::report("accepted");
  return 0;
}
