// Checkpoints: the complete state of a run (fluid particles and clock, the state each stage of
// the step carries (a solver's warm starts), the walls' sampled plane
// tiles, the rigid engine's state and the last exchange, the frame counter and the bodies.csv
// averages in progress) in one binary file, so that a resumed run
// writes the same bytes as the run it continues. The file carries a hash of the world file it
// belongs to and a checksum of its contents; a checkpoint of another world, or a damaged one, is
// refused.
//
// Layout: "HYDROLINK-CHECKPOINT" + u32 format version, u64 hash of the world file, then the
// sections, each a 4-character tag and its own u32 version followed by its data (each vector
// as u64 count + raw elements, native byte order), then u64 FNV-1a of all that. A section
// whose content changes (a particle array added) bumps its own version, so an old file is
// refused by name instead of misread.
#pragma once

#include "hydrolink/driver/build.hpp"
#include "hydrolink/rigid/link_state.hpp"

#include <filesystem>
#include <vector>

namespace hydrolink::driver {

// What the run loop itself carries across steps, besides the world.
struct RunPosition {
  int frames = 0;                      // frames written so far
  // bodies.csv: per link, wrench * dt summed since the last frame (N s, N m s)
  std::vector<rigid::Wrench> impulse_sums;
  double interval = 0.0;               // ... over this much simulated time
};

void save_checkpoint(const std::filesystem::path &file, const World &world,
                     const RunPosition &position);

// Restores `world` (built from the same world file, stepped or not) and returns the run
// position. Throws InputError naming the file when it is not a checkpoint of this world or is
// damaged.
RunPosition load_checkpoint(const std::filesystem::path &file, World &world);

// The same in memory (the Python API's save and restore); `name` stands for the file in errors.
std::string checkpoint_bytes(const World &world, const RunPosition &position);
RunPosition restore_checkpoint(std::string bytes, const std::string &name, World &world);

}  // namespace hydrolink::driver
