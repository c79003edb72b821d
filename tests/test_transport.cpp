// Live transport topics: a subscriber in the same process receives the particles, link poses,
// wrenches and statistics of a stepped world with a floating box, and they match the world.
#include "body_worlds.hpp"

#include "hydrolink/driver/snapshot.hpp"
#include "hydrolink/transport/publisher.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <ignition/msgs/param_v.pb.h>
#include <ignition/msgs/pointcloud_packed.pb.h>
#include <ignition/msgs/pose_v.pb.h>
#include <ignition/msgs/world_stats.pb.h>
#include <unistd.h>
#include <ignition/transport/Node.hh>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

namespace hydrolink {
namespace {

namespace msgs = ignition::msgs;
using namespace std::chrono_literals;

// Transport reads these when the process creates its first node: the loopback interface needs
// no network, and a partition of its own keeps the test from hearing other runs of itself.
void isolate_transport() {
  ::setenv("IGN_IP", "127.0.0.1", 1);
  ::setenv("IGN_PARTITION", fmt::format("hydrolink_test_transport_{}", ::getpid()).c_str(), 1);
}

double seconds(const msgs::Time &t) { return double(t.sec()) + 1e-9 * double(t.nsec()); }

// The latest message of each topic. Transport runs the callbacks on its own thread, and may
// still be running one after the subscribing node is gone: the callbacks share ownership.
struct Inbox {
  std::mutex mutex;
  std::condition_variable arrived;
  msgs::PointCloudPacked cloud;
  msgs::Pose_V poses;
  msgs::Param_V wrenches;
  msgs::WorldStatistics stats;

  // Every topic has delivered the snapshot taken at `time` (snapshots are >= 1 ms apart).
  bool all_at(double time) const {
    auto at = [&](const msgs::Header &h) { return std::abs(seconds(h.stamp()) - time) < 1e-7; };
    return at(cloud.header()) && at(poses.header()) && at(wrenches.header()) && at(stats.header());
  }
};

template <class Message>
bool subscribe(ignition::transport::Node &node, const std::string &topic,
               const std::shared_ptr<Inbox> &inbox, Message Inbox::*slot) {
  std::function<void(const Message &)> keep = [inbox, slot](const Message &m) {
    {
      std::lock_guard lock(inbox->mutex);
      (*inbox).*slot = m;
    }
    inbox->arrived.notify_all();
  };
  return node.Subscribe(topic, keep);
}

float float_at(const std::string &data, std::size_t offset) {
  std::uint32_t u = 0;
  for (int b = 3; b >= 0; --b) u = (u << 8) | static_cast<unsigned char>(data.at(offset + b));
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

void expect_vector(const msgs::Any &any, const Eigen::Vector3d &v) {
  ASSERT_EQ(any.type(), msgs::Any::VECTOR3D);
  EXPECT_DOUBLE_EQ(any.vector3d_value().x(), v.x());
  EXPECT_DOUBLE_EQ(any.vector3d_value().y(), v.y());
  EXPECT_DOUBLE_EQ(any.vector3d_value().z(), v.z());
}

TEST(Transport, SubscriberReceivesParticlesPosesWrenchesAndStats) {
  isolate_transport();
  auto world = driver::build_world(testing::load_text_world(
      testing::tank_world(testing::TankSpec{}, testing::box_model("box", "0.1 0.1 0.07 0 0 0",
                                                                  {0.08, 0.08, 0.04}, 500.0)),
      "transport"));
  ASSERT_EQ(world->config.links.size(), 1u);

  const auto inbox = std::make_shared<Inbox>();
  ignition::transport::Node node;
  const std::string prefix = "/world/" + world->config.name;
  ASSERT_TRUE(subscribe(node, prefix + "/fluid/particles", inbox, &Inbox::cloud));
  ASSERT_TRUE(subscribe(node, prefix + "/pose/info", inbox, &Inbox::poses));
  ASSERT_TRUE(subscribe(node, prefix + "/fluid/wrench", inbox, &Inbox::wrenches));
  ASSERT_TRUE(subscribe(node, prefix + "/stats", inbox, &Inbox::stats));

  transport::Publisher publisher(world->config);
  auto snapshot = [&] { return std::make_shared<const io::Snapshot>(driver::take_snapshot(*world)); };
  for (int k = 0; k < 5; ++k) {
    world->step(0.002);
    publisher.publish(snapshot(), 0.5);
  }
  // Delivery is asynchronous (in-process subscribers are called on transport's thread; others
  // only get what is published after discovery has matched them), so the final state is
  // published again until it has come through on every topic.
  const double time = world->fluid.time();
  const auto start = std::chrono::steady_clock::now();
  int publications = 5;
  {
    std::unique_lock lock(inbox->mutex);
    while (!inbox->all_at(time) && std::chrono::steady_clock::now() - start < 10s) {
      lock.unlock();
      publisher.publish(snapshot(), 0.5);
      ++publications;
      lock.lock();
      inbox->arrived.wait_for(lock, 100ms, [&] { return inbox->all_at(time); });
    }
  }
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::lock_guard lock(inbox->mutex);
  ASSERT_TRUE(inbox->all_at(time)) << "no message of the final state within 10 s";
  std::printf("  final state (t = %.4f s) received %.3f s after the 5th step, %d publications\n",
              time, waited, publications);

  // Particles: point 0 is the particle with id 0, every field as the simulation holds it.
  const sph::FluidParticles &p = world->fluid.particles();
  const msgs::PointCloudPacked &cloud = inbox->cloud;
  ASSERT_EQ(cloud.field_size(), 7);
  const char *names[] = {"x", "y", "z", "vx", "vy", "vz", "pressure"};
  for (int k = 0; k < 7; ++k) {
    EXPECT_EQ(cloud.field(k).name(), names[k]);
    EXPECT_EQ(cloud.field(k).offset(), 4u * k);
    EXPECT_EQ(cloud.field(k).datatype(), msgs::PointCloudPacked::Field::FLOAT32);
    EXPECT_EQ(cloud.field(k).count(), 1u);
  }
  EXPECT_EQ(cloud.width(), p.size());
  EXPECT_EQ(cloud.height(), 1u);
  EXPECT_EQ(cloud.point_step(), 28u);
  EXPECT_EQ(cloud.row_step(), 28u * p.size());
  EXPECT_FALSE(cloud.is_bigendian());
  EXPECT_TRUE(cloud.is_dense());
  ASSERT_EQ(cloud.data().size(), 28u * p.size());
  std::size_t first = 0;
  while (p.id[first] != 0) ++first;
  const float expected[] = {p.x[first].x(), p.x[first].y(), p.x[first].z(),   p.v[first].x(),
                            p.v[first].y(), p.v[first].z(), p.pressure[first]};
  for (int k = 0; k < 7; ++k) EXPECT_EQ(float_at(cloud.data(), 4 * k), expected[k]) << names[k];
  std::printf(
      "  particles: %u points of %u bytes; point 0 at (%.4f, %.4f, %.4f), v (%.4f, %.4f, "
      "%.4f), p %.1f Pa\n",
      cloud.width(), cloud.point_step(), float_at(cloud.data(), 0), float_at(cloud.data(), 4),
      float_at(cloud.data(), 8), float_at(cloud.data(), 12), float_at(cloud.data(), 16),
      float_at(cloud.data(), 20), float_at(cloud.data(), 24));

  // Poses: the link frame in world coordinates, now.
  const rigid::LinkState link = testing::link_state(*world, 0);
  ASSERT_EQ(inbox->poses.pose_size(), 1);
  const msgs::Pose &pose = inbox->poses.pose(0);
  EXPECT_EQ(pose.name(), "box::link");
  EXPECT_DOUBLE_EQ(pose.position().x(), link.pose.translation().x());
  EXPECT_DOUBLE_EQ(pose.position().y(), link.pose.translation().y());
  EXPECT_DOUBLE_EQ(pose.position().z(), link.pose.translation().z());
  const Eigen::Quaterniond q(link.pose.rotation());
  EXPECT_NEAR(std::abs(pose.orientation().w() * q.w() + pose.orientation().x() * q.x() +
                       pose.orientation().y() * q.y() + pose.orientation().z() * q.z()),
              1.0, 1e-12);
  std::printf("  pose/info: %s at (%.5f, %.5f, %.5f), q (%.5f, %.5f, %.5f, %.5f)\n",
              pose.name().c_str(), pose.position().x(), pose.position().y(), pose.position().z(),
              pose.orientation().w(), pose.orientation().x(), pose.orientation().y(),
              pose.orientation().z());

  // Wrenches: the last exchange's, the torque about the centre of mass it used.
  ASSERT_EQ(inbox->wrenches.param_size(), 1);
  const auto &params = inbox->wrenches.param(0).params();
  ASSERT_TRUE(params.contains("name"));
  EXPECT_EQ(params.at("name").string_value(), "box::link");
  ASSERT_TRUE(params.contains("force") && params.contains("torque") &&
              params.contains("center_of_mass"));
  expect_vector(params.at("force"), world->exchange.wrenches[0].force);
  expect_vector(params.at("torque"), world->exchange.wrenches[0].torque);
  expect_vector(params.at("center_of_mass"), world->exchange.links[0].center_of_mass);
  const auto &f = params.at("force").vector3d_value();
  const auto &t = params.at("torque").vector3d_value();
  std::printf("  fluid/wrench: %s force (%.4f, %.4f, %.4f) N, torque (%.2e, %.2e, %.2e) N m\n",
              params.at("name").string_value().c_str(), f.x(), f.y(), f.z(), t.x(), t.y(), t.z());

  // Statistics.
  EXPECT_NEAR(seconds(inbox->stats.sim_time()), world->fluid.time(), 1e-9);
  EXPECT_EQ(inbox->stats.iterations(), world->fluid.steps());
  EXPECT_EQ(inbox->stats.real_time_factor(), 0.5);
  std::printf("  stats: sim_time %.6f s, %llu iterations, real-time factor %.2f\n",
              seconds(inbox->stats.sim_time()),
              static_cast<unsigned long long>(inbox->stats.iterations()),
              inbox->stats.real_time_factor());
}

}  // namespace
}  // namespace hydrolink
