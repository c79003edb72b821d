#include "hydrolink/driver/checkpoint.hpp"

#include "hydrolink/hash.hpp"
#include "hydrolink/input_error.hpp"
#include "hydrolink/io/atomic_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <type_traits>

namespace hydrolink::driver {
namespace {

constexpr std::string_view kMagic = "HYDROLINK-CHECKPOINT";
constexpr std::uint32_t kVersion = 4;

// The sections in file order, with the version of each one's content.
struct Section {
  char tag[5];
  std::uint32_t version;
};
constexpr Section kClock{"CLCK", 2}, kParticles{"PART", 2}, kStages{"STGE", 1}, kFlow{"FLOW", 2},
    kWalls{"WALL", 1}, kRigid{"RIGD", 3}, kSolids{"SOLD", 1}, kRunPosition{"RUNP", 1};

std::string read_file(const std::filesystem::path &file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read the file");
  return {std::istreambuf_iterator<char>(in), {}};
}

class Writer {
 public:
  template <class T>
  void put(const T &value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char *>(&value), sizeof(T));
  }
  void begin(const Section &s) {
    bytes_.append(s.tag, 4);
    put(s.version);
  }
  template <class T>
  void put(const std::vector<T> &values) {
    put(static_cast<std::uint64_t>(values.size()));
    if (!values.empty())
      bytes_.append(reinterpret_cast<const char *>(values.data()), values.size() * sizeof(T));
  }
  std::string finish() {
    put(fnv1a(bytes_));
    return std::move(bytes_);
  }

 private:
  std::string bytes_;
};

class Reader {
 public:
  Reader(std::string bytes, std::string file) : bytes_(std::move(bytes)), file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string &why) const {
    throw InputError(file_ + ": not a usable checkpoint: " + why);
  }
  void take(void *out, std::size_t n) {
    if (n > bytes_.size() - at_) fail("it ends early (truncated?)");
    if (n == 0) return;  // out may be an empty vector's null data()
    std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  void begin(const Section &s) {
    std::string tag(4, '\0');
    take(tag.data(), tag.size());
    if (tag != std::string_view(s.tag, 4))
      fail(fmt::format("section '{}' expected, found '{}'", s.tag, tag));
    if (const auto version = get<std::uint32_t>(); version != s.version)
      fail(fmt::format("section {} has version {} (this hydrolink reads {})", s.tag, version,
                       s.version));
  }
  template <class T>
  T get() {
    T value;
    take(&value, sizeof(T));
    return value;
  }
  // A count of items that take at least `each` bytes apiece in the rest of the file.
  std::uint64_t get_count(std::size_t each) {
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - at_) / each) fail("a section is longer than the file");
    return n;
  }
  template <class T>
  void get(std::vector<T> &values) {
    const auto n = get_count(sizeof(T));
    values.resize(n);
    take(values.data(), n * sizeof(T));
  }
  void check_checksum() {
    if (bytes_.size() < sizeof(std::uint64_t)) fail("it is too short");
    const std::size_t body = bytes_.size() - sizeof(std::uint64_t);
    std::uint64_t stored;
    std::memcpy(&stored, bytes_.data() + body, sizeof(stored));
    if (stored != fnv1a(std::string_view(bytes_).substr(0, body)))
      fail("its checksum does not match (damaged file)");
  }
  void check_consumed() const {
    if (at_ + sizeof(std::uint64_t) != bytes_.size()) fail("unexpected data at its end");
  }

 private:
  std::string bytes_, file_;
  std::size_t at_ = 0;
};

// The rigid engine asserts on non-finite poses, so every number of its state and of the last
// exchange must be finite and within 1e9 (m, rad, m/s, N, N m: far beyond any run), and each
// list as long as the world's links or joints.
void check_rigid(const Reader &r, const World &world, const std::vector<double> &state,
                 const coupling::Exchange &e) {
  if (!world.rigid && !state.empty()) r.fail("a rigid-body state for a world without links");
  const std::size_t links = world.rigid ? world.config.links.size() : 0;
  const std::size_t joints = world.rigid ? world.config.joints.size() : 0;
  // Empty before the first exchange.
  for (std::size_t n : {e.wrenches.size(), e.joint_wrenches.size()})
    if (n != 0 && n != links) r.fail("the last exchange has another number of links");
  for (std::size_t n : {e.joints.size(), e.commands.size(), e.efforts.size()})
    if (n != 0 && n != joints) r.fail("the last exchange has another number of joints");
  const auto in_range = [](const double *x, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k)
      if (!(std::abs(x[k]) <= 1e9)) return false;
    return true;
  };
  const auto all_in_range = [&](const auto &items) {
    return in_range(reinterpret_cast<const double *>(items.data()),
                    items.size() * sizeof(items[0]) / sizeof(double));
  };
  if (!in_range(state.data(), state.size())) r.fail("a rigid-body state number is out of range");
  // A joint command's setpoint is NaN where the controller aims at none.
  std::vector<double> efforts;
  for (const control::JointCommand &c : e.commands) efforts.push_back(c.effort);
  if (!all_in_range(e.wrenches) || !all_in_range(e.joint_wrenches) || !all_in_range(e.joints) ||
      !all_in_range(efforts) || !all_in_range(e.efforts))
    r.fail("a number of the last exchange is out of range");
}

}  // namespace

std::string checkpoint_bytes(const World &world, const RunPosition &position) {
  Writer w;
  for (char c : kMagic) w.put(c);
  w.put(kVersion);
  w.put(world.config.source_hash);
  const sph::Simulation::Clock clock = world.fluid.clock();
  w.begin(kClock);
  w.put(clock.time), w.put(clock.dt), w.put(static_cast<std::uint64_t>(clock.steps));
  w.put(clock.next_id);
  w.begin(kParticles);
  std::apply([&](const auto &...array) { (w.put(array), ...); }, world.fluid.particles().arrays());
  w.begin(kStages);
  for (const sph::Stage *stage : world.fluid.stages()) {
    w.put(static_cast<std::uint64_t>(stage->state().size()));
    for (const std::vector<float> &array : stage->state()) w.put(array);
  }
  const coupling::EmittersAndSinks::State &flow = world.flow.state();
  w.begin(kFlow);
  w.put(flow.layers), w.put(flow.driven);
  w.put(flow.emitted), w.put(flow.removed), w.put(flow.dropped_layers);
  w.put(flow.escaped), w.put(flow.first_escape_time);
  for (int k = 0; k < 3; ++k) w.put(flow.first_escape[k]);
  const boundary::StaticBoundary::State walls = world.boundary.walls().state();
  w.begin(kWalls);
  w.put(walls.x), w.put(walls.volume), w.put(walls.count);
  w.put(static_cast<std::uint64_t>(walls.sampled.size()));
  for (const auto &tiles : walls.sampled) w.put(tiles);
  w.begin(kRigid);
  w.put(world.rigid ? world.rigid->save_state() : std::vector<double>{});
  // The last exchange but its link states, which the next step reads afresh (and whose
  // Eigen::Isometry3d is padded differently with and without -march=native).
  const coupling::Exchange &e = world.exchange;
  w.put(e.wrenches), w.put(e.joint_wrenches), w.put(e.joints), w.put(e.commands);
  w.put(e.efforts);
  w.begin(kSolids);
  w.put(std::vector<Vec3>(world.solids.x().begin(), world.solids.x().end()));
  w.put(std::vector<Vec3>(world.solids.v().begin(), world.solids.v().end()));
  w.begin(kRunPosition);
  w.put(position.frames), w.put(position.impulse_sums), w.put(position.interval);
  return w.finish();
}

void save_checkpoint(const std::filesystem::path &file, const World &world,
                     const RunPosition &position) {
  const std::string bytes = checkpoint_bytes(world, position);
  io::create_output_directories(file.parent_path());
  io::write_atomically(file, [&](std::ostream &out) { out.write(bytes.data(), bytes.size()); });
}

RunPosition load_checkpoint(const std::filesystem::path &file, World &world) {
  return restore_checkpoint(read_file(file), file.string(), world);
}

RunPosition restore_checkpoint(std::string bytes, const std::string &name, World &world) {
  Reader r(std::move(bytes), name);
  std::string magic(kMagic.size(), '\0');
  r.take(magic.data(), magic.size());
  if (magic != kMagic) r.fail("it does not start with " + std::string(kMagic));
  r.check_checksum();
  if (const auto version = r.get<std::uint32_t>(); version != kVersion)
    r.fail(fmt::format("version {} (this hydrolink reads {})", version, kVersion));
  if (r.get<std::uint64_t>() != world.config.source_hash)
    r.fail("it was written for another world (or the world file " + world.config.file +
           " has changed since)");
  sph::Simulation::Clock clock;
  r.begin(kClock);
  clock.time = r.get<double>(), clock.dt = r.get<float>();
  clock.steps = r.get<std::uint64_t>();
  clock.next_id = r.get<std::int64_t>();
  sph::FluidParticles particles;
  r.begin(kParticles);
  std::apply([&](auto &...array) { (r.get(array), ...); }, particles.arrays());
  std::apply(
      [&](const auto &...array) {
        if (((array.size() != particles.size()) || ...)) r.fail("particle arrays differ in length");
      },
      particles.arrays());
  // Positions become integer cell and plane tile coordinates: finite, and within 1e9 m (farther
  // than any run gets, and no float-to-integer overflow).
  for (const Vec3f &x : particles.x)
    if (!(x.array().abs() <= 1e9f).all())
      r.fail("a particle position is not finite or beyond 1e9 m");
  // Frames list the particles by id: each id once, below the next one to be given.
  if (clock.next_id < 0 || clock.next_id > std::numeric_limits<std::int32_t>::max())
    r.fail("the next particle id is out of range");
  std::vector<std::int32_t> ids = particles.id;
  std::sort(ids.begin(), ids.end());
  if (std::adjacent_find(ids.begin(), ids.end()) != ids.end() ||
      (!ids.empty() && (ids.front() < 0 || ids.back() >= clock.next_id)))
    r.fail("particle ids are not unique, or not in 0 .. the next id");
  // Each stage's arrays: as many as the stage has, each empty (not used yet) or one per particle.
  r.begin(kStages);
  std::vector<std::vector<std::vector<float>>> stage_states;
  for (const sph::Stage *stage : world.fluid.stages()) {
    if (r.get_count(sizeof(std::uint64_t)) != stage->state().size())
      r.fail(fmt::format("stage {} has a different number of arrays", stage->name()));
    auto &arrays = stage_states.emplace_back(stage->state().size());
    for (std::vector<float> &array : arrays) {
      r.get(array);
      if (!array.empty() && array.size() != particles.size())
        r.fail(fmt::format("an array of stage {} differs in length", stage->name()));
    }
  }
  coupling::EmittersAndSinks::State flow;
  r.begin(kFlow);
  r.get(flow.layers), r.get(flow.driven);
  flow.emitted = r.get<std::uint64_t>(), flow.removed = r.get<std::uint64_t>();
  flow.dropped_layers = r.get<std::uint64_t>();
  flow.escaped = r.get<std::uint64_t>(), flow.first_escape_time = r.get<double>();
  for (int k = 0; k < 3; ++k) flow.first_escape[k] = r.get<double>();
  boundary::StaticBoundary::State walls;
  r.begin(kWalls);
  r.get(walls.x), r.get(walls.volume), r.get(walls.count);
  walls.sampled.resize(r.get_count(sizeof(std::uint64_t)));  // each list starts with its count
  for (auto &tiles : walls.sampled) r.get(tiles);
  std::vector<double> rigid_state;
  coupling::Exchange exchange;
  r.begin(kRigid);
  r.get(rigid_state);
  r.get(exchange.wrenches), r.get(exchange.joint_wrenches), r.get(exchange.joints);
  r.get(exchange.commands), r.get(exchange.efforts);
  std::vector<Vec3> solid_x, solid_v;
  r.begin(kSolids);
  r.get(solid_x), r.get(solid_v);
  RunPosition position;
  r.begin(kRunPosition);
  position.frames = r.get<int>();
  r.get(position.impulse_sums);
  position.interval = r.get<double>();
  r.check_consumed();
  if (position.impulse_sums.size() != world.config.links.size()) r.fail("link count differs");
  check_rigid(r, world, rigid_state, exchange);
  if (solid_x.size() != world.solids.size() || solid_v.size() != world.solids.size())
    r.fail("solid particle count differs");
  try {
    world.boundary.restore_walls(std::move(walls));
    if (world.rigid) world.rigid->restore_state(rigid_state);
    world.flow.restore(std::move(flow));
  } catch (const std::invalid_argument &e) {
    r.fail(e.what());
  }
  world.fluid.restore(std::move(particles), clock);
  world.solids.restore(std::move(solid_x), std::move(solid_v));
  const std::vector<sph::Stage *> stages = world.fluid.stages();
  for (std::size_t k = 0; k < stages.size(); ++k) stages[k]->state() = std::move(stage_states[k]);
  exchange.boundary_seconds = world.exchange.boundary_seconds;
  exchange.flow_seconds = world.exchange.flow_seconds;
  exchange.rigid_seconds = world.exchange.rigid_seconds;
  world.exchange = std::move(exchange);
  return position;
}

}  // namespace hydrolink::driver
