// libFuzzer target: scene::read_mesh_file() on arbitrary mesh files. The first input byte picks
// the extension (value % 3: .stl, .obj, .dae) and the scale ((value / 3) % 2: 1 1 1, or
// -1 2 0.5, which also turns the surface inside out); the rest is the file. InputError is
// the expected outcome of bad input; any other exception escapes and aborts.
//
// ign-common's COLLADA loader still crashes on some well-formed but odd .dae files (see
// docs/reliability.md#fuzzing); HYDROLINK_FUZZ_MESH_NO_DAE=1 skips .dae inputs (.ci/run).
#include "fuzz_support.hpp"

#include "hydrolink/input_error.hpp"
#include "hydrolink/scene/mesh_file.hpp"

#include <ignition/common/Console.hh>
#include <ignition/common/MeshManager.hh>

#include <array>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  static const hydrolink::fuzz::ScratchDir scratch = [] {
    ignition::common::Console::SetVerbosity(0);
    return hydrolink::fuzz::ScratchDir();
  }();
  static const bool no_dae = std::getenv("HYDROLINK_FUZZ_MESH_NO_DAE") != nullptr;
  if (size == 0 || (no_dae && data[0] % 3 == 2)) return -1;  // not kept in the corpus
  static const std::array<const char *, 3> extensions{".stl", ".obj", ".dae"};
  const std::filesystem::path file =
      scratch.path() / (std::string("mesh") + extensions[data[0] % 3]);
  const hydrolink::Vec3 scale =
      (data[0] / 3) % 2 == 0 ? hydrolink::Vec3(1, 1, 1) : hydrolink::Vec3(-1, 2, 0.5);
  hydrolink::fuzz::write_file(file, data + 1, size - 1);
  try {
    (void)hydrolink::scene::read_mesh_file(file.string(), scale);
    hydrolink::fuzz::report("accepted");
  } catch (const hydrolink::InputError &e) {
    hydrolink::fuzz::report(e.what());
  }
  // ign-common caches every mesh by path for the life of the process: drop it, so that the next
  // input is read afresh.
  ignition::common::MeshManager::Instance()->RemoveMesh(file.string());
  return 0;
}
