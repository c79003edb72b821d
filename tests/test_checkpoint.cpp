// Checkpoint and resume: a run continued from a checkpoint writes the same bytes as the run it
// continues (fluid and body frames, bodies.csv and joints.csv rows), for a floating body and
// for a jointed chain driven by a controller; a checkpoint of another world, or a damaged one,
// is refused as bad input.
#include "body_worlds.hpp"

#include "hydrolink/driver/checkpoint.hpp"
#include "hydrolink/input_error.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace hydrolink {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path &file) {
  std::ifstream in(file, std::ios::binary);
  EXPECT_TRUE(in) << file;
  return {std::istreambuf_iterator<char>(in), {}};
}

class Checkpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hydrolink_checkpoint_" + std::to_string(getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::unique_ptr<driver::World> floating_box() {
    return driver::build_world(
        scene::load_world(std::string(HYDROLINK_SOURCE_DIR) + "/worlds/floating_box.sdf"));
  }
  void run(driver::World &world, const fs::path &out, double until, double every,
           const fs::path &resume = {}) const {
    driver::RunOptions options;
    options.end_time = until;
    options.out = out;
    options.checkpoint_every = every;
    options.resume = resume;
    driver::run(world, options);
  }
  // The rows a resumed run wrote into `table` after its header are the last rows of the whole
  // run's.
  void expect_same_tail(const char *table) const {
    if (!fs::exists(dir_ / "whole" / table)) return;
    const std::string whole_rows = slurp(dir_ / "whole" / table);
    std::string resumed_rows = slurp(dir_ / "resumed" / table);
    resumed_rows = resumed_rows.substr(resumed_rows.find('\n') + 1);
    ASSERT_FALSE(resumed_rows.empty()) << table;
    EXPECT_EQ(whole_rows.substr(whole_rows.size() - resumed_rows.size()), resumed_rows) << table;
    std::printf("  %zu bytes of %s identical\n", resumed_rows.size(), table);
  }

  // Runs to 0.32 s with checkpoints every 0.16 s, resumes a second world from the first one and
  // compares every frame file the resumed run wrote: `frames` fluid and as many body frames
  // (those after t = 0.16 s).
  template <class Build>
  void expect_identical_resume(Build build, int frames) {
    auto whole = build();
    run(*whole, dir_ / "whole", 0.32, 0.16);
    const fs::path checkpoint = dir_ / "whole" / "checkpoints" / "checkpoint_000001.bin";
    ASSERT_TRUE(fs::exists(checkpoint));
    EXPECT_TRUE(fs::exists(dir_ / "whole" / "checkpoints" / "checkpoint_000002.bin"));

    auto resumed = build();
    run(*resumed, dir_ / "resumed", 0.32, 0.0, checkpoint);
    int compared = 0;
    for (const char *sub : {"fluid", "bodies"})
      for (const auto &f : fs::directory_iterator(dir_ / "resumed" / sub)) {
        const fs::path same = dir_ / "whole" / sub / f.path().filename();
        ASSERT_TRUE(fs::exists(same)) << same;
        EXPECT_EQ(slurp(f.path()), slurp(same)) << f.path().filename();
        ++compared;
      }
    EXPECT_EQ(compared, 2 * frames);
    std::printf("  %d frame files identical after resuming at 0.16 s\n", compared);
    expect_same_tail("bodies.csv");
    expect_same_tail("joints.csv");
  }
  fs::path dir_;
};

// A world run again in memory (the tests' and an embedding program's way to go on) continues
// from its own time: every step goes forward, and the run ends at the new end time.
TEST(Run, GoesOnFromTheWorldsTimeWhenRunAgain) {
  auto world = driver::build_world(testing::load_text_world(testing::tank_world({}, ""), "again"));
  testing::run_in_memory(*world, 0.1, {});
  double shortest = 1.0;
  testing::run_in_memory(*world, 0.2, [&](const driver::World &, const sph::StepStats &s) {
    shortest = std::min(shortest, s.dt);
  });
  std::printf("  second run: shortest step %.3g s, ends at t = %.6f s\n", shortest,
              world->fluid.time());
  EXPECT_GT(shortest, 0.0);
  EXPECT_NEAR(world->fluid.time(), 0.2, 1e-9);
}

// Output at 25 frames/s: frames 5..8 (t = 0.2 ... 0.32) after resuming.
TEST_F(Checkpoint, ResumedRunWritesTheSameBytes) { expect_identical_resume(floating_box, 4); }

// No moving link: no rigid state. Output at 100 frames/s: frames 17..32.
TEST_F(Checkpoint, ResumedFluidOnlyRunWritesTheSameBytes) {
  expect_identical_resume([] { return driver::build_world(testing::test_world("tiny_tank.sdf")); },
                          16);
}

TEST_F(Checkpoint, ResumedControlledChainWritesTheSameBytes) {
  const std::string world = testing::chain_world(
      "<plugin filename=\"hydrolink\" name=\"hydrolink::TravellingWave\">"
      "<amplitude>0.3</amplitude><frequency>3</frequency><ramp_time>0.1</ramp_time>"
      "<kp>0.05</kp><kd>0.001</kd></plugin>");
  const scene::WorldConfig config = testing::load_text_world(world, "checkpoint_chain");
  expect_identical_resume([&] { return driver::build_world(config); }, 4);
  ASSERT_TRUE(fs::exists(dir_ / "whole" / "joints.csv"));
}

// Particles entering (a jet from above) and leaving (a drain in a corner of the floor) on both
// sides of the checkpoint: the layers out, the next id and the counts are in it, and so is the
// state a stage carries for each particle (the vorticity's angular velocities).
TEST_F(Checkpoint, ResumedRunWithAnEmitterAndASinkWritesTheSameBytes) {
  testing::TankSpec t;
  t.side = 0.1;
  t.fluids =
      "<fluid name=\"water\"><vorticity>1e-4</vorticity>"
      "<block><min>0 0 0</min><max>0.1 0.1 0.03</max></block>"
      "<emitter><pose>0.05 0.05 0.15 3.14159265 0 0</pose><size>0.03</size><speed>0.5</speed>"
      "</emitter><sink><pose>0.015 0.015 0.015 0 0 0</pose><size>0.03 0.03 0.03</size></sink>"
      "</fluid><output><rate>25</rate></output>";
  const scene::WorldConfig config =
      testing::load_text_world(testing::tank_world(t, ""), "checkpoint_flow");
  expect_identical_resume([&] { return driver::build_world(config); }, 4);
  const std::string summary = slurp(dir_ / "resumed" / "summary.json");
  std::printf("  %s", summary.substr(summary.find("\"emitted_particles\""), 80).c_str());
  EXPECT_EQ(summary.find("\"emitted_particles\": 0,"), std::string::npos);
  EXPECT_EQ(summary.find("\"removed_by_sinks\": 0,"), std::string::npos);
}

TEST_F(Checkpoint, RefusesAnotherWorldAndADamagedFile) {
  auto world = floating_box();
  run(*world, dir_ / "a", 0.05, 0.04);
  const fs::path checkpoint = dir_ / "a" / "checkpoints" / "checkpoint_000001.bin";
  ASSERT_TRUE(fs::exists(checkpoint));

  auto other = driver::build_world(testing::test_world("tiny_tank.sdf"));
  try {
    driver::load_checkpoint(checkpoint, *other);
    ADD_FAILURE() << "accepted a checkpoint of another world";
  } catch (const InputError &e) {
    std::printf("  other world: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("another world"), std::string::npos) << e.what();
  }

  std::string bytes = slurp(checkpoint);
  bytes[bytes.size() / 2] ^= 0x5a;
  const fs::path damaged = dir_ / "damaged.bin";
  std::ofstream(damaged, std::ios::binary) << bytes;
  auto same = floating_box();
  try {
    driver::load_checkpoint(damaged, *same);
    ADD_FAILURE() << "accepted a damaged checkpoint";
  } catch (const InputError &e) {
    std::printf("  damaged: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
  }
  std::ofstream(damaged, std::ios::binary) << bytes.substr(0, 100);
  EXPECT_THROW(driver::load_checkpoint(damaged, *same), InputError);
}

}  // namespace
}  // namespace hydrolink
