#include "hydrolink/coupling/emitters_and_sinks.hpp"

#include <algorithm>
#include <stdexcept>

namespace hydrolink::coupling {

EmittersAndSinks::EmittersAndSinks(std::vector<Emitter> emitters, std::vector<sph::SinkModel> sinks,
                                   std::optional<sph::EscapeFloor> floor, std::size_t max_particles)
    : emitters_(std::move(emitters)),
      sinks_(std::move(sinks)),
      floor_(floor),
      max_particles_(max_particles) {
  state_.layers.assign(emitters_.size(), 0);
}

void EmittersAndSinks::restore(State state) {
  if (state.layers.size() != emitters_.size())
    throw std::invalid_argument("it has another number of emitters");
  for (const DrivenLayer &l : state.driven)
    if (l.emitter >= emitters_.size()) throw std::invalid_argument("a driven layer of no emitter");
  state_ = std::move(state);
}

void EmittersAndSinks::remove_outflow(sph::Simulation &fluid) {
  if (sinks_.empty() && !floor_) return;
  const sph::FluidParticles &p = fluid.particles();
  const Vec3 g = fluid.model().gravity.cast<double>();
  std::vector<bool> remove(p.size(), false);
  bool any = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool sunk = std::any_of(sinks_.begin(), sinks_.end(), [&](const sph::SinkModel &s) {
      return s.takes(p.x[i], p.phase[i]);
    });
    const bool escaped = !sunk && floor_ && floor_->below(p.x[i]);
    if (escaped && state_.escaped++ == 0) {
      state_.first_escape_time = fluid.time();
      state_.first_escape = p.x[i].cast<double>();
    }
    remove[i] = sunk || escaped;
    if (remove[i]) flow_energy_ -= sph::mechanical_energy(p, i, g);
    any = any || remove[i];
  }
  if (!any) return;
  const std::size_t before = p.size();
  fluid.remove_particles(remove);
  state_.removed += before - fluid.particles().size();
}

sph::EmitterMotion EmittersAndSinks::motion_of(const Emitter &e,
                                               std::span<const rigid::LinkState> links) const {
  if (e.link < 0) return {e.pose, Vec3::Zero(), Vec3::Zero()};
  const rigid::LinkState &l = links[e.link];
  const Eigen::Isometry3d pose = l.pose * e.pose;
  const Vec3 origin = pose.translation();
  return {pose, l.linear_velocity + l.angular_velocity.cross(origin - l.center_of_mass),
          l.angular_velocity};
}

void EmittersAndSinks::push_back_on_link(std::size_t emitter, const Vec3 &x, double m,
                                         const Vec3 &dv) {
  const int link = emitters_[emitter].link;
  if (link < 0) return;  // a fixed nozzle: the world takes it
  reactions_[link].linear -= m * dv;
  reactions_[link].angular -= x.cross(m * dv);
}

double EmittersAndSinks::drive(sph::Simulation &fluid, double time,
                               std::span<const sph::EmitterMotion> motions) {
  std::erase_if(state_.driven, [&](const DrivenLayer &l) {
    const sph::EmitterModel &m = emitters_[l.emitter].model;
    return m.offset(l.layer, time) >= m.drive_length;
  });
  if (state_.driven.empty()) return 0.0;
  sph::FluidParticles &p = fluid.particles_between_steps();
  const Vec3 g = fluid.model().gravity.cast<double>();
  double work = 0.0;
  Vec3 x, v;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (const DrivenLayer &l : state_.driven) {
      const sph::EmitterModel &m = emitters_[l.emitter].model;
      const std::int64_t q = p.id[i] - l.first_id;
      if (q < 0 || q >= static_cast<std::int64_t>(m.points.size())) continue;
      m.place(m.points[q], m.offset(l.layer, time), motions[l.emitter], x, v);
      work += double(p.mass[i]) * (v - p.v[i].cast<double>()).dot(v);
      // The change as stored, in float, so that the reaction matches it exactly.
      push_back_on_link(l.emitter, x, double(p.mass[i]),
                        v.cast<float>().cast<double>() - p.v[i].cast<double>());
      flow_energy_ -= sph::mechanical_energy(p, i, g);
      p.x[i] = x.cast<float>();
      p.v[i] = v.cast<float>();
      flow_energy_ += sph::mechanical_energy(p, i, g);
      break;
    }
  return std::max(work, 0.0);
}

void EmittersAndSinks::apply(sph::Simulation &fluid, std::span<const rigid::LinkState> links) {
  emitted_energy_ = 0.0;
  flow_energy_ = 0.0;
  reactions_.assign(links.size(), {});
  if (empty()) return;
  remove_outflow(fluid);
  const double time = fluid.time();
  std::vector<sph::EmitterMotion> motions;
  for (const Emitter &e : emitters_) motions.push_back(motion_of(e, links));
  emitted_energy_ += drive(fluid, time, motions);
  sph::FluidParticles added;
  for (std::size_t k = 0; k < emitters_.size(); ++k) {
    const sph::EmitterModel &m = emitters_[k].model;
    const std::uint64_t due = m.layers_due(time);
    std::uint64_t &out = state_.layers[k];
    if (due <= out) continue;
    const std::size_t room = max_particles_ > fluid.particles().size() + added.size()
                                 ? max_particles_ - fluid.particles().size() - added.size()
                                 : 0;
    const std::uint64_t fit = std::min<std::uint64_t>(due - out, room / m.points.size());
    // When the fluid is full, the newest layers that fit.
    for (std::uint64_t layer = due - fit; layer < due; ++layer) {
      const auto first_id = fluid.clock().next_id + static_cast<std::int64_t>(added.size());
      state_.driven.push_back({k, layer, first_id});
      const std::size_t before = added.size();
      m.emit(layer, layer + 1, time, motions[k], added);
      for (std::size_t i = before; i < added.size(); ++i)
        push_back_on_link(k, added.x[i].cast<double>(), double(added.mass[i]),
                          added.v[i].cast<double>());
    }
    state_.dropped_layers += due - out - fit;
    out = due;
  }
  const Vec3 g = fluid.model().gravity.cast<double>();
  for (std::size_t i = 0; i < added.size(); ++i) {
    emitted_energy_ += 0.5 * double(added.mass[i]) * double(added.v[i].squaredNorm());
    flow_energy_ += sph::mechanical_energy(added, i, g);
  }
  state_.emitted += added.size();
  fluid.add_particles(added);
}

}  // namespace hydrolink::coupling
