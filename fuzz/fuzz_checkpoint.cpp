// libFuzzer target: driver::load_checkpoint() on arbitrary checkpoint files, against two small
// worlds built once (fuzz/worlds/checkpoint_fluid.sdf: no moving model; checkpoint_link.sdf:
// one floating box, so a rigid-body state is restored). After a checkpoint is accepted, the
// target does what a resumed run does first: writes a fluid frame and takes one exchange.
//
// Input: one mode byte, then the body. Mode % 4: 0 and 1, the fluid world; 2, the link world
// (a quarter only: after a checkpoint is accepted, its world is built afresh, and the rigid
// world takes 0.3 s to build); the
// target wraps the body in what a checkpoint of that world starts and ends with (magic, version,
// the world file's hash; the trailing checksum), so that most inputs get past those checks into
// the sections. 3: the body is the whole file as is, for the world that bit 2 picks.
// InputError is the expected outcome of a bad checkpoint (and sph::DivergenceError of a step
// on a strange fluid); any other exception escapes and aborts.
//
// Seeds: HYDROLINK_FUZZ_WRITE_SEEDS=DIR fuzz_checkpoint writes, for each world, the body of a
// real checkpoint taken after a few exchanges into DIR (fluid.bin, link.bin) and exits.
// HYDROLINK_FUZZ_WRITE_CHECKPOINT=FILE fuzz_checkpoint INPUT also writes the checkpoint file the
// target made of INPUT to FILE (for tests/fuzz_regressions/checkpoint/, which `hydrolink run
// --resume` reads).
#include "fuzz_support.hpp"

#include "hydrolink/driver/build.hpp"
#include "hydrolink/driver/checkpoint.hpp"
#include "hydrolink/input_error.hpp"
#include "hydrolink/io/vtk.hpp"
#include "hydrolink/scene/load_world.hpp"
#include "hydrolink/sph/time_step.hpp"

#include <ignition/common/Console.hh>

#include <array>
#include <iterator>
#include <memory>
#include <string_view>

namespace {

namespace fs = std::filesystem;
using namespace hydrolink;

// The checkpoint format of src/hydrolink/driver/checkpoint.cpp.
constexpr std::string_view kMagic = "HYDROLINK-CHECKPOINT";
constexpr std::uint32_t kVersion = 2;
constexpr std::size_t kHeader = kMagic.size() + sizeof(std::uint32_t) + sizeof(std::uint64_t);

std::uint64_t fnv1a(const char *data, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < n; ++i)
    h = (h ^ static_cast<unsigned char>(data[i])) * 1099511628211ull;
  return h;
}

std::string read_file(const fs::path &file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

template <class T>
void put(std::string &bytes, const T &value) {
  bytes.append(reinterpret_cast<const char *>(&value), sizeof(T));
}

struct Target {
  scene::WorldConfig config;
  std::uint64_t world_hash = 0;
  std::unique_ptr<driver::World> world;  // as built: load_checkpoint() wants one not yet stepped

  explicit Target(const char *name)
      : config(scene::load_world(
            (fs::path(HYDROLINK_SOURCE_DIR) / "fuzz" / "worlds" / name).string())) {
    const std::string text = read_file(config.file);
    world_hash = fnv1a(text.data(), text.size());
    rebuild();
  }
  void rebuild() { world = driver::build_world(config); }

  std::string wrap(const std::uint8_t *body, std::size_t size) const {
    std::string bytes(kMagic);
    put(bytes, kVersion);
    put(bytes, world_hash);
    bytes.append(reinterpret_cast<const char *>(body), size);
    put(bytes, fnv1a(bytes.data(), bytes.size()));
    return bytes;
  }
};

// A real checkpoint body of each world, taken after a few exchanges.
[[noreturn]] void write_seeds(const fs::path &dir, std::array<Target, 2> &targets) {
  fs::create_directories(dir);
  const std::array<const char *, 2> names{"fluid.bin", "link.bin"};
  const hydrolink::fuzz::ScratchDir scratch;
  for (std::uint8_t k = 0; k < 2; ++k) {
    driver::World &world = *targets[k].world;
    driver::RunPosition position{0, std::vector<rigid::Wrench>(world.config.links.size()), 0.0};
    for (int step = 0; step < 3; ++step) world.step(0.001);
    position.frames = 1;
    const fs::path file = scratch.path() / "checkpoint.bin";
    driver::save_checkpoint(file, world, position);
    const std::string bytes = read_file(file);
    std::string seed(1, static_cast<char>(2 * k));  // mode: this world, wrapped
    seed += bytes.substr(kHeader, bytes.size() - kHeader - sizeof(std::uint64_t));
    hydrolink::fuzz::write_file(dir / names[k], seed.data(), seed.size());
    std::printf("%s: %zu bytes\n", (dir / names[k]).c_str(), seed.size());
  }
  std::fflush(stdout);
  std::_Exit(0);  // not exit(): libFuzzer reports that as a failure
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  static std::array<Target, 2> targets = [] {
    ignition::common::Console::SetVerbosity(0);
    return std::array<Target, 2>{Target("checkpoint_fluid.sdf"), Target("checkpoint_link.sdf")};
  }();
  static const hydrolink::fuzz::ScratchDir scratch = [] {
    if (const char *dir = std::getenv("HYDROLINK_FUZZ_WRITE_SEEDS")) write_seeds(dir, targets);
    return hydrolink::fuzz::ScratchDir();
  }();
  if (size == 0) return -1;
  const bool raw = data[0] % 4 == 3;
  Target &target = targets[raw ? (data[0] >> 2) & 1 : data[0] % 4 == 2];
  const fs::path file = scratch.path() / "checkpoint.bin";
  if (raw) {
    hydrolink::fuzz::write_file(file, data + 1, size - 1);
  } else {
    const std::string bytes = target.wrap(data + 1, size - 1);
    hydrolink::fuzz::write_file(file, bytes.data(), bytes.size());
  }
  if (const char *copy = std::getenv("HYDROLINK_FUZZ_WRITE_CHECKPOINT"))
    fs::copy_file(file, copy, fs::copy_options::overwrite_existing);
  driver::World &world = *target.world;
  try {
    (void)driver::load_checkpoint(file, world);
  } catch (const InputError &e) {
    hydrolink::fuzz::report(e.what());
    return 0;
  }
  hydrolink::fuzz::report("accepted");
  // Accepted: what a resumed run does next.
  io::write_fluid_vtk(scratch.path() / "fluid.vtk", world.fluid.particles(), world.fluid.time(),
                      world.config.particle_radius());
  try {
    world.step(0.001);
  } catch (const sph::DivergenceError &) {
  }
  target.rebuild();
  return 0;
}
