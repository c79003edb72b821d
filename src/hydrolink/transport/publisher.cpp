// Publisher: snapshot on the simulation thread, messages on a background thread. Three
// snapshot buffers change hands by swapping, so no particle array is reallocated once the
// buffers have grown: `spare` belongs to the simulation thread, `pending` to whoever holds the
// mutex, `working` to the background thread.
#include "hydrolink/transport/publisher.hpp"

#include "hydrolink/input_error.hpp"

#include <fmt/format.h>
#include <ignition/msgs/param_v.pb.h>
#include <ignition/msgs/pointcloud_packed.pb.h>
#include <ignition/msgs/pose_v.pb.h>
#include <ignition/msgs/world_stats.pb.h>
#include <ignition/transport/Node.hh>
#include <ignition/transport/TopicUtils.hh>

#include <bit>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace hydrolink::transport {
namespace {

namespace msgs = ignition::msgs;

// The point layout of the particles topic: seven little-endian float32 per particle.
constexpr const char *kPointFields[] = {"x", "y", "z", "vx", "vy", "vz", "pressure"};
constexpr std::uint32_t kPointStep = 4 * std::size(kPointFields);

char *put_little_endian(char *out, float value) {
  auto u = std::bit_cast<std::uint32_t>(value);
  if constexpr (std::endian::native == std::endian::big) u = __builtin_bswap32(u);
  std::memcpy(out, &u, 4);
  return out + 4;
}

void set_time(msgs::Time &t, double seconds) {
  const long long ns = std::llround(seconds * 1e9);
  t.set_sec(ns / 1'000'000'000);
  t.set_nsec(static_cast<std::int32_t>(ns % 1'000'000'000));
}

void set_vector(msgs::Vector3d &m, const Vec3 &v) {
  m.set_x(v.x());
  m.set_y(v.y());
  m.set_z(v.z());
}

void set_any(msgs::Any &m, const Vec3 &v) {
  m.set_type(msgs::Any::VECTOR3D);
  set_vector(*m.mutable_vector3d_value(), v);
}

}  // namespace

struct Publisher::Impl {
  explicit Impl(const scene::WorldConfig &config) {
    const std::string prefix = "/world/" + config.name;
    particles = advertise<msgs::PointCloudPacked>(config, prefix + "/fluid/particles");
    poses = advertise<msgs::Pose_V>(config, prefix + "/pose/info");
    wrenches = advertise<msgs::Param_V>(config, prefix + "/fluid/wrench");
    stats = advertise<msgs::WorldStatistics>(config, prefix + "/stats");
    // Scoped link names, as gz-sim writes them: "model::link" (nested models: "a::b::link").
    for (const scene::Link &link : config.links)
      link_names.push_back(link.model + "::" + link.name);

    auto *frame = cloud.mutable_header()->add_data();
    frame->set_key("frame_id");
    frame->add_value("world");
    for (std::uint32_t k = 0; k < std::size(kPointFields); ++k) {
      auto *field = cloud.add_field();
      field->set_name(kPointFields[k]);
      field->set_offset(4 * k);
      field->set_datatype(msgs::PointCloudPacked::Field::FLOAT32);
      field->set_count(1);
    }
    cloud.set_height(1);
    cloud.set_point_step(kPointStep);
    cloud.set_is_bigendian(false);
    // Started last: the thread uses everything above.
    thread = std::thread([this] { serve(); });
  }

  ~Impl() {
    {
      std::lock_guard lock(mutex);
      stop = true;
    }
    wake.notify_one();
    thread.join();
  }

  template <class Message>
  ignition::transport::Node::Publisher advertise(const scene::WorldConfig &config,
                                                 const std::string &topic) {
    // The world's name comes from the SDF file: an unusable one is the user's to fix.
    if (!ignition::transport::TopicUtils::IsValidTopic(topic))
      throw InputError(fmt::format("{}: <world name=\"{}\">: {} is not a valid transport topic",
                                   config.file, config.name, topic));
    auto publisher = node.Advertise<Message>(topic);
    if (!publisher) throw std::runtime_error("cannot advertise " + topic);
    return publisher;
  }

  void serve() {
    std::unique_lock lock(mutex);
    while (true) {
      wake.wait(lock, [&] { return has_pending || stop; });
      // Stopping still sends a waiting snapshot: the last state of a run is not lost.
      if (!has_pending) return;
      const Pending working = std::move(pending);
      has_pending = false;
      lock.unlock();
      send(*working.snapshot, working.real_time_factor);
      lock.lock();
    }
  }

  void send(const io::Snapshot &s, double real_time_factor) {
    send_particles(s);
    send_poses(s);
    send_wrenches(s);
    msgs::WorldStatistics stat;
    set_time(*stat.mutable_header()->mutable_stamp(), s.time);
    set_time(*stat.mutable_sim_time(), s.time);
    stat.set_real_time_factor(real_time_factor);
    stat.set_iterations(s.steps);
    stats.Publish(stat);
  }

  // Points in id order, as the VTK frames.
  void send_particles(const io::Snapshot &s) {
    const sph::FluidParticles &p = s.particles;
    const std::size_t n = p.size();
    by_id = p.id_order();
    std::string &data = *cloud.mutable_data();
    data.resize(n * kPointStep);
    char *out = data.data();
    bool dense = true;
    for (std::uint32_t i : by_id) {
      dense = dense && p.x[i].allFinite();
      for (int k = 0; k < 3; ++k) out = put_little_endian(out, p.x[i][k]);
      for (int k = 0; k < 3; ++k) out = put_little_endian(out, p.v[i][k]);
      out = put_little_endian(out, p.pressure[i]);
    }
    set_time(*cloud.mutable_header()->mutable_stamp(), s.time);
    cloud.set_width(static_cast<std::uint32_t>(n));
    cloud.set_row_step(static_cast<std::uint32_t>(n * kPointStep));
    cloud.set_is_dense(dense);
    particles.Publish(cloud);
  }

  // Link frames in world coordinates.
  void send_poses(const io::Snapshot &s) {
    msgs::Pose_V m;
    set_time(*m.mutable_header()->mutable_stamp(), s.time);
    for (std::size_t k = 0; k < s.links.size(); ++k) {
      msgs::Pose &p = *m.add_pose();
      p.set_name(link_names[k]);
      set_vector(*p.mutable_position(), s.links[k].pose.translation());
      const Eigen::Quaterniond q(s.links[k].pose.rotation());
      p.mutable_orientation()->set_w(q.w());
      p.mutable_orientation()->set_x(q.x());
      p.mutable_orientation()->set_y(q.y());
      p.mutable_orientation()->set_z(q.z());
    }
    poses.Publish(m);
  }

  // The installed ignition-msgs 8.2 has Wrench but no vector of them (no Wrench_V, no
  // EntityWrench), so one message per exchange is a Param_V: per link, in config order, a Param
  // whose params are
  //   "name"           STRING    "model::link", as in pose/info
  //   "force"          VECTOR3D  N, world frame
  //   "torque"         VECTOR3D  N m, world frame, about "center_of_mass"
  //   "center_of_mass" VECTOR3D  m, world frame, at the start of the exchange
  // i.e. the constant wrench the fluid applied over the last exchange (coupling::wrench_of).
  // Param's map field changes layout under -fsanitize=thread (protobuf's map_field.h) while
  // Debian's libignition-msgs8 is not instrumented: a ThreadSanitizer build must compile this
  // file and its test with -U__SANITIZE_THREAD__.
  void send_wrenches(const io::Snapshot &s) {
    msgs::Param_V m;
    set_time(*m.mutable_header()->mutable_stamp(), s.time);
    for (std::size_t k = 0; k < s.wrenches.size(); ++k) {
      auto &params = *m.add_param()->mutable_params();
      params["name"].set_type(msgs::Any::STRING);
      params["name"].set_string_value(link_names[k]);
      set_any(params["force"], s.wrenches[k].force);
      set_any(params["torque"], s.wrenches[k].torque);
      set_any(params["center_of_mass"], s.torque_centers[k]);
    }
    wrenches.Publish(m);
  }

  ignition::transport::Node node;
  ignition::transport::Node::Publisher particles, poses, wrenches, stats;
  std::vector<std::string> link_names;

  struct Pending {
    std::shared_ptr<const io::Snapshot> snapshot;
    double real_time_factor = 0.0;
  };
  std::mutex mutex;
  std::condition_variable wake;
  Pending pending;           // guarded by mutex
  bool has_pending = false;  // guarded by mutex
  bool stop = false;         // guarded by mutex

  // Background thread only; the point cloud is kept so that its data buffer is reused.
  std::vector<std::uint32_t> by_id;
  msgs::PointCloudPacked cloud;

  std::thread thread;
};

Publisher::Publisher(const scene::WorldConfig &config)
    : impl_(std::make_unique<Impl>(config)) {}

Publisher::~Publisher() = default;

void Publisher::publish(std::shared_ptr<const io::Snapshot> snapshot, double real_time_factor) {
  {
    std::lock_guard lock(impl_->mutex);
    // A snapshot still waiting is dropped for this newer one.
    impl_->pending = {std::move(snapshot), real_time_factor};
    impl_->has_pending = true;
  }
  impl_->wake.notify_one();
}

}  // namespace hydrolink::transport
