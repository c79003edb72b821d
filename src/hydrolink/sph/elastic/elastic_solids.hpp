// Elastic solids in SPH: corotated linear elasticity on reference neighbourhoods, advanced
// implicitly with a matrix-free conjugate gradient solve, after Peer et al. (2018), "An
// Implicit SPH Formulation for Incompressible Linearly Elastic Solids" (CGF 37), and Kugelstadt
// et al. (2021), "Fast Corotated Elastic SPH Solids with Implicit Zero-Energy Mode Control"
// (PACMCGIT 4). Kugelstadt's formulation is the one followed, for it derives every force from
// one energy: the system matrix is symmetric (CG applies) and the zero-energy control enters the
// same solve instead of an explicit force that would bound the time step. Two things differ:
// the deformation gradient is exact for quadratic fields (sph/elastic/reference.hpp), and the
// solve linearises the rotations too, with the trapezoidal rule, below.
//
// With F_i = sum_j V_j (x_j - x_i) g_ij^T (sph/elastic/reference.hpp) and R_i its polar factor,
// the energy
//
//   E = sum_i V_i [ mu |F_i - R_i|^2 + lambda/2 (tr(R_i^T F_i) - 3)^2 ]                 (elastic)
//     + sum_i V_i alpha E_Y / 2 sum_j w_ij |e_ij|^2,   e_ij = x_ij - F_i X_ij   (zero-energy modes)
//
// has Lame constants mu = E_Y / (2 (1 + nu)), lambda = E_Y nu / ((1 + nu)(1 - 2 nu)) and
// w_ij = V_j W_ij / |X_ij|^2. Its force f = -grad E is
//
//   f_k = V_k P_k sum_j V_j g_kj - sum_j V_j V_k P_j g_jk
//         + alpha E_Y V_k sum_j w_kj (2 x_kj - (F_k + F_j) X_kj),
//   P_i = 2 mu (F_i - R_i) + lambda (tr(R_i^T F_i) - 3) R_i - alpha E_Y sum_j w_ij e_ij X_ij^T,
//
// which sums to zero over a solid (Newton's third law). A step is the theta method, linearised
// once about the step's start with the tangent stiffness K = -df/dx, rotations' turning
// included (McAdams et al. 2011, "Efficient elasticity for character skinning with contact and
// collisions", the polar decomposition's differential):
//
//   (M (1 + c dt) + (theta^2 dt^2 + beta dt) K) v' = M v + dt (f(x) + M g)
//                                                    - theta (1 - theta) dt^2 K v,
//   x' = x + dt ((1 - theta) v + theta v'),
//
// c the mass-proportional damping, beta the stiffness-proportional one (Rayleigh's). At theta =
// 1/2 (the trapezoidal rule, <step_dissipation> 0) it keeps a vibration's energy: implicit Euler
// damps each mode by 1 / sqrt(1 + (omega dt)^2) per step, and a solve that holds R fixed over the
// step (Kugelstadt's) damps every bending: a clamped beam swinging at 5.7 Hz crept to its sagged
// shape without a single swing at 1 ms steps. But the trapezoidal rule reverses a vibration far
// faster than the step each step instead of damping it, whatever beta is, and a stiff ball (1e8
// to 1e9 Pa) landing on a floor gained energy from them until it flew off; theta a little above
// 1/2 damps them by (2 theta - 1) / theta a step. Held particles move as they are told (a clamp
// keeps its place, a link carries its particles) at the velocity given, v'; what holds them
// takes what the elastic forces and the fluid put on them over the step, their rows of rhs - A v'
// less their own inertia and weight (the holder's to move: the link carries their mass). What
// else acts on a particle over the step (the fluid) enters as an impulse on the right-hand side.
// Contacts with walls constrain the solve (Baraff & Witkin 1998's filtered conjugate gradients): a
// particle at a wall keeps only its velocity along it, and the contact set is settled over a few
// solves: contacts that pull let go, particles that would end the step inside a wall land on it.
// What a wall gave each particle over the step is its row of A v' - rhs, A the elastic system
// without the friction: its push along the normal, its friction along the wall (and the
// solve's residual there, so that a moving wall takes exactly what the particle got).
//
// Friction is a regularised Coulomb law in the same solve: a contact with normal impulse N and
// slip s (its velocity along the wall relative to the wall's) adds the energy c/2 |P (v' -
// u')|^2, c = mu N / max(|s|, creep speed), P the projection on the wall's plane and u' the
// wall's velocity: an implicit drag towards the wall's motion, whose impulse c |s'| is mu N
// while it slides and less once it sticks. N and s are lagged, as Li et al. (2020, "Incremental
// Potential Contact") lag their normal forces: the first solve of a step runs without friction
// (it gives N), the next with s from the step's start, each later one with N and s of the solve
// before, until no weight changes by more than kFrictionChange (a fixed point: c |s'| = mu N).
// Keeping s from the start instead slowed a cube sliding down a 30 degree slope at mu = 0.5 by
// a third too much (its slip grows over the step). The drag keeps A symmetric positive
// definite and only damps: a contact that should stick creeps at less than the creep speed.
// Coulomb's law applied after the solve (Bridson et al. 2002), and holding sticking contacts
// fixed in the solve, were tried before and dropped: each switch between sticking and sliding
// set off particle-scale vibrations, and a cube on a 30 degree slope held less at mu = 0.8 than
// at 0.4.
//
// A moving wall belongs to a rigid body (a link: a Mover), which takes part in the solve as a
// free body with its mass and inertia: the particles at it move with it along its normal, and
// the body's velocity is an unknown of the same solve, under what the particles and the rest of
// the world (its weight, the fluid) do to it over the step. The rigid engine then takes the
// contacts' impulses as a constant wrench, and moves the body by dt (u0 + u') / 2; each particle
// at it is displaced along the normal by what that path and its distance from the wall ask
// beyond its own step (its gap), inside the solve (its force is taken at x + theta dx, dx the
// gap included). Two couplings failed a 20 g lid dropped on a 1e6 Pa cube: taking the reaction
// explicitly (the particles moving at the body's velocity at the step's start) overshot, the
// lid bouncing higher at each landing at any step; moving the particles along the body's path
// after the solve put ten times the lid's energy into the cube's top layer at each landing. A
// link's joints only make it harder to move than the free body the solve assumes, so the solve
// errs towards yielding too much, which the next step corrects.
//
// Solids touch each other (and a solid folded onto itself touches itself) as a particle touches
// a moving wall: a particle closer than a spacing (two radii) to another solid's surface (the
// follower) keeps only its velocity along that surface and moves with it along its normal, so
// that it ends the step a spacing out. The surface there is the mean of the other solid's
// particles near the follower (its leaders), weighted by distance; its normal is the flatter
// side's face normal (see contact_normal()). As the follower slides, the surface under it stays
// flat (a single particle as the leader let a particle over the hollow between others slide off it
// along the line between the centres, each an inverted pendulum on the one below, and one squeezed
// between two leaders changed leader at every round). The follower's velocity along the normal is
// its leaders', not an unknown of its own: the solids in contact are solved together in one
// filtered CG in those reduced coordinates, so what the leaders give the follower they take back
// exactly, and a follower does not pass into the other solid however soft the two are (springs
// between pairs of particles, tried before, let a soft ball sink into a stiff block and push it
// through the floor). Leaders have a higher index than their follower, so the chains they form end.
// A particle has one constraint: at a wall it follows no solid. Friction between solids is the
// walls' regularised Coulomb law above, the slip taken against the leaders' mean velocity and
// what the follower gets the leaders taking back, each its weight's share; mu is the smaller
// of the two solids' (as DART combines two surfaces').
#pragma once

#include "hydrolink/sph/elastic/reference.hpp"
#include "hydrolink/sph/kernel.hpp"
#include "hydrolink/types.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace hydrolink::sph {

class ElasticSolids {
 public:
  struct Body {
    std::string name;
    std::size_t first = 0, count = 0;  // its particles
    double density = 1000.0;           // kg/m^3
    double young_modulus = 0.0;        // Pa
    double poisson_ratio = 0.0;
    double damping = 0.0;  // 1/s
    double zero_energy_stiffness = 0.0;
    double tolerance = 1e-6;    // relative residual of the solve
    double grid_damping = 0.0;  // damping ratio of the fastest lattice vibration (kGridDamping)
    double step_dissipation = 0.0;  // kStepDissipation; 0: the trapezoidal rule
    double friction = 0.0;  // Coulomb's coefficient against walls (see WallTouch) and solids
    double creep_speed = 1e-3;      // m/s, kCreepSpeed

    double mu() const { return young_modulus / (2.0 * (1.0 + poisson_ratio)); }
    double lambda() const {
      return young_modulus * poisson_ratio / ((1.0 + poisson_ratio) * (1.0 - 2.0 * poisson_ratio));
    }
    // The theta method's weight of the step's end: 1/2 is the trapezoidal rule, more damps the
    // vibrations faster than the step by step_dissipation a step.
    double theta() const { return 1.0 / (2.0 - step_dissipation); }
    // Stiffness-proportional damping beta (s): damping force -beta K v, which damps a mode of
    // angular frequency w at ratio beta w / 2; the fastest lattice mode, 2 c / spacing, at
    // grid_damping.
    double stiffness_damping(double spacing) const {
      const double p_wave_speed = std::sqrt((lambda() + 2.0 * mu()) / density);
      return grid_damping * spacing / p_wave_speed;
    }
  };
  // The solve of the last step, over all bodies: the most iterations one took and the largest
  // relative residual one stopped at.
  struct Stats {
    int iterations = 0;
    double residual = 0.0;
  };

  ElasticSolids() = default;  // no solid
  // Each body's particles lie at rest at `rest[first ..]`, on a lattice of `spacing` (each
  // particle's volume is spacing^3), moving at `velocity`; `held` ones stay where they are.
  ElasticSolids(std::vector<Body> bodies, std::vector<Vec3> rest, std::vector<Vec3> velocity,
                std::vector<std::uint8_t> held, double spacing, const AnyKernel &kernel);

  // The walls the particles touch: the nearest to x within `reach` (m) that the particles of
  // solid `body` touch, if any.
  struct WallTouch {
    double distance;  // from the wall's surface, m (negative inside)
    Vec3 normal;      // out of the wall
    Vec3 velocity = Vec3::Zero();  // of the wall's surface there
    std::uint32_t wall = 0;        // which, for the caller
    std::uint32_t mover = kNone;   // the Mover it belongs to, or kNone (static)
    // Its Coulomb coefficient; a contact takes the smaller of this and its body's friction.
    double friction = std::numeric_limits<double>::infinity();
  };
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  // A rigid body that walls belong to, at the step's start (world axes).
  struct Mover {
    double mass = 0.0;                                      // kg
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();  // kg m^2, about the centre
    Vec3 centre = Vec3::Zero();                             // of mass
    Vec3 velocity = Vec3::Zero(), angular_velocity = Vec3::Zero();
    // What else acts on it over the step: its weight, the fluid (N s, N m s about the centre).
    Vec3 impulse = Vec3::Zero(), angular_impulse = Vec3::Zero();
  };
  using Walls =
      std::function<std::optional<WallTouch>(const Vec3 &x, double reach, std::uint32_t body)>;

  // `impulse`: what else acts on each particle over the step (N s; the fluid), or empty.
  // `walls`: what the free particles may not come closer to than a particle radius (their
  // surface), or empty; `movers`: the bodies its moving walls belong to (WallTouch::mover).
  void step(double dt, const Vec3 &gravity, std::span<const Vec3> impulse = {},
            const Walls &walls = {}, std::span<const Mover> movers = {});

  bool empty() const { return x_.empty(); }
  std::size_t size() const { return x_.size(); }
  const std::vector<Body> &bodies() const { return bodies_; }
  std::span<const Vec3> rest() const { return rest_; }
  std::span<const Vec3> x() const { return x_; }
  std::span<const Vec3> v() const { return v_; }
  std::span<const std::uint8_t> held() const { return held_; }
  std::span<const std::uint32_t> body_of() const { return body_of_; }  // per particle
  double mass(std::size_t i) const { return mass_[i]; }
  // u^T K u for a displacement u of every particle from the rest shape (the stiffness the
  // solid puts up against u, N/m for a u of unit length). Only before the first step: K is
  // taken at rest.
  double rest_stiffness(std::span<const Vec3> u);
  const Stats &stats() const { return stats_; }
  double max_speed() const;
  // The energies now, J: E above, and the kinetic energy.
  double elastic_energy() const;
  double kinetic_energy() const;
  // The energy of the particles' weight, -sum_i m_i g . x_i (J; zero at the origin).
  double gravity_energy(const Vec3 &gravity) const;
  // Von Mises stress of each particle's corotated Cauchy stress now, Pa.
  std::vector<double> von_mises() const;

  // Held particle i is at x now and moves at v over the next step (a link carries it). Clamped
  // ones stay still unless told.
  void carry(std::size_t i, const Vec3 &x, const Vec3 &v);
  // The impulse each held particle passed on to what holds it over the last step (N s; zero for
  // free ones): what the solid's elastic forces and the fluid put on it.
  std::span<const Vec3> held_impulse() const { return held_impulse_; }
  // What the walls gave the particles over the last step (N s): the stop of those that met a
  // wall at the step's start (an inelastic impact, along the normal), and the push and the
  // friction of those in contact at its end. A moving wall takes the opposite.
  struct WallImpulse {
    std::uint32_t particle, wall;  // wall: WallTouch::wall
    Vec3 impulse;
    Vec3 point;  // where the particle was at the step's start
  };
  std::span<const WallImpulse> wall_impulses() const { return wall_impulses_; }

  // The state a step depends on besides the reference (checkpoints).
  void restore(std::vector<Vec3> x, std::vector<Vec3> v);

 private:
  using Mat3 = Eigen::Matrix3d;
  Mat3 deformation_gradient(std::size_t i, std::span<const Vec3> y) const;
  // F_i of the positions y, for the particles of `b`, into deformation_.
  void deformation_gradients(const Body &b, std::span<const Vec3> y);
  // f = -grad E at y (affine = true) or its linear part -H y (affine = false: the R terms
  // dropped), for the particles of `b`; needs rotation_ and fills deformation_, stress_.
  void forces(const Body &b, std::span<const Vec3> y, bool affine, std::span<Vec3> f);
  void rotations(const Body &b);
  // The theta method's terms for a step of body b: A = M inertia + stiffness K.
  struct Scheme {
    double dt, theta, inertia, stiffness;
    // Where a particle at x ends a step it starts at velocity v0 and ends at v1.
    Vec3 end(const Vec3 &x, const Vec3 &v0, const Vec3 &v1) const {
      return x + dt * ((1.0 - theta) * v0 + theta * v1);
    }
  };
  Scheme scheme(const Body &b, double dt) const;
  // The bodies solved together in a step (in increasing index): one, or those whose particles
  // may touch each other over it (joined by candidate pairs).
  struct Group {
    std::vector<std::uint32_t> bodies;
  };
  // The step's candidate pairs (into candidate_first_ and candidates_) and the groups they join.
  std::vector<Group> find_pairs(double dt);
  // The outward normal of its solid's surface at particle i now, its length the particle's
  // openness (see the .cpp), or zero inside.
  Vec3 surface_normal(std::size_t i) const;
  // The normal of follower i's contact, `out` from its leaders' mean to it.
  Vec3 contact_normal(std::size_t i, const Vec3 &out) const;
  // How much flatter a side's particles must be than the other's (in openness) to give the
  // normal.
  static constexpr double kFlatter = 0.75;
  // sum_c w_c y_c over follower i's leaders.
  Vec3 leaders(std::size_t i, std::span<const Vec3> y) const;
  // Every particle of g in increasing index, and in decreasing (leaders before followers).
  template <class F>
  void each(const Group &g, F &&f) const;
  template <class F>
  void each_reverse(const Group &g, F &&f) const;
  Stats solve(const Group &g, double dt, const Vec3 &gravity, std::span<const Vec3> impulse,
              const Walls &walls);
  // Particle i, at y_i, follows the surface of the nearest solid among its candidates from now
  // on if it is nearer than `reach` to it (the particles at y): it moves with the weighted mean
  // of that solid's particles near it along the normal from there and ends the step a spacing
  // out. Whether it follows.
  bool follow(std::size_t i, std::span<const Vec3> y, double reach);
  static constexpr double kLeaderReach = 1.6;  // spacings
  // Free particles of g within a spacing of another solid's surface at the step's start follow
  // it.
  void start_followers(const Group &g);
  // After a solve: followers that their leaders pull let go, free particles that would end the
  // step closer than a spacing to another solid's surface follow it. Whether any changed.
  bool update_followers(const Group &g);
  // The followers' velocities along their normals, the leaders' (plus their offsets).
  void follow_leaders(const Group &g);
  // What constrains each of g's particles gave it over the solve (contact_impulse_): its row
  // of A v' - rhs, less what its followers gave it; for a follower, what its leaders gave it.
  void contact_impulses(const Group &g);
  // Fills freedom_ and normal_ for the step's start: held particles, and free ones within a
  // radius of a wall; these stop moving into it (an inelastic impact).
  void start_contacts(const Body &b, const Walls &walls, const Scheme &s);
  // Changes the contact set after a solve: contacts that pull on their wall let go, free
  // particles that would end the step closer than a radius to a wall land on it, and the
  // friction weights of the others follow the solve. Whether any contact or weight changed (a
  // weight by more than kFrictionChange of it).
  bool update_contacts(const Body &b, const Scheme &s, const Walls &walls);
  static constexpr double kFrictionChange = 0.1;
  // Contact i (at a wall or following) pushes with `normal_impulse` >= 0 in the last solve: its
  // friction weight for the next. Whether it changed by more than kFrictionChange of it.
  bool update_friction(std::size_t i, double normal_impulse);
  Stats conjugate_gradients(const Group &g);
  // The velocity of mover m's body at x, moving at w (velocity, angular velocity).
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  Vec3 mover_velocity(std::uint32_t m, const Vec6 &w, const Vec3 &x) const;
  // Mover m's velocity and angular velocity at the step's start.
  Vec6 mover_start(std::uint32_t m) const;
  // How far mover m's surface at x moves along n over a step of dt, as the rigid engine moves it
  // under a constant force: dt times the mean of its velocities at the start and in the solve.
  double mover_travel(std::uint32_t m, const Vec3 &x, const Vec3 &n, double dt) const;
  // Particle i, at a mover, moves with it along its normal: its velocity along the normal for
  // the mover's velocity now.
  void follow_mover(std::size_t i);
  // out = A u, for b's particles.
  void full_product(const Body &b, const Scheme &s, std::span<const Vec3> u, std::span<Vec3> out);
  // What an impulse per particle f does to each mover through its contacts, added to out.
  void add_to_movers(const Body &b, std::span<const Vec3> f, std::span<Vec6> out) const;
  // (A v' - rhs)_i, given product_ = -K v': the impulse that what constrains particle i (its
  // wall, its holder, its leader and followers) gave it over the step.
  Vec3 constraint_impulse(std::size_t i, const Scheme &s) const;
  // What the elastic forces and the fluid put on b's held particles over the step, into
  // held_impulse_, and what the walls in contact gave its particles, into wall_impulses_.
  void reactions(const Body &b, const Scheme &s, const Vec3 &gravity);
  // Particle i, moving at v0 at the step's start, touches a wall `distance` from it then: from
  // now on the solve keeps its velocity along the normal (a static wall's), or moves it with
  // the mover, displaced along the normal by its gap.
  void touch(std::size_t i, const WallTouch &touch, double distance, const Vec3 &v0,
             const Scheme &s);
  // The right-hand side with the gaps of the particles at movers (rhs_base_ without).
  void add_gaps(const Body &b, const Scheme &s);
  // The velocity of the surface particle i touches, for particle velocities u and mover
  // velocities w: a mover's there, its leaders' (their weighted mean), or zero (a static wall or
  // none); and the particle's slip on a surface moving at `surface` when it moves at u: their
  // difference along the surface.
  Vec3 touched_velocity(std::size_t i, std::span<const Vec3> u, std::span<const Vec6> w) const;
  Vec3 slip(std::size_t i, const Vec3 &u, const Vec3 &surface) const;
  // The friction's rows of A for velocities (u, w), times `sign`, added to out and mover_out:
  // c_i slip_i on each particle, the opposite on its mover or its leaders (each its weight's
  // share).
  void add_friction(const Body &b, std::span<const Vec3> u, std::span<const Vec6> w, double sign,
                    std::span<Vec3> out, std::span<Vec6> mover_out) const;
  // What a particle's velocity may do in the solve: anything, only move along a wall (normal_),
  // move along a mover's wall and with it along the normal, move along a leader's face and with
  // it along the normal, nothing (held).
  enum class Freedom : std::uint8_t { free, along, moving, following, none };
  Vec3 filter(std::size_t i, const Vec3 &y) const;
  double volume() const { return spacing_ * spacing_ * spacing_; }

  std::vector<Body> bodies_;
  std::vector<std::uint32_t> body_of_;
  double spacing_ = 0.0;
  Reference reference_;
  std::vector<Vec3> rest_, x_, v_;
  std::vector<double> mass_;
  std::vector<std::uint8_t> held_;
  std::vector<Vec3> held_velocity_, held_impulse_;  // v' and the reaction of held particles
  Stats stats_;
  // Scratch of a step.
  std::vector<Mat3> deformation_, rotation_, sensitivity_, stress_;
  std::vector<double> compression_;  // tr S - 3
  std::vector<Vec3> force_, previous_, rhs_, residual_, direction_, product_, preconditioned_;
  std::vector<double> diagonal_;
  std::vector<Freedom> freedom_;
  std::vector<Vec3> normal_;  // of the contacts in the solve
  std::vector<std::uint32_t> contact_wall_;  // of the contacts in the solve
  std::vector<std::uint32_t> mover_of_;      // ... their movers (kNone for static walls)
  std::vector<double> gap_;                  // m, see touch()
  std::vector<double> start_slip_;           // m/s, |s0| of the contacts
  std::vector<double> friction_weight_;      // kg, c of the contacts (0: none yet)
  std::vector<double> contact_friction_;     // mu of the contacts
  std::vector<Vec3> rhs_base_;
  std::vector<Scheme> schemes_;  // each body's, this step
  // The step's candidate pairs: the leaders particle i may follow are
  // candidates_[candidate_first_[i] .. candidate_first_[i + 1]], all of higher index.
  std::vector<std::uint32_t> candidate_first_, candidates_;
  std::vector<double> lead_weight_;    // of each candidate while its particle follows
  std::vector<Vec3> surface_normal_;   // unit, of the particles in pairs, at the step's start
  std::vector<double> surface_openness_;  // ... and their openness
  std::vector<double> follow_offset_;  // m/s, n . (v_i' - v_j') that ends the step a spacing apart
  std::vector<Vec3> contact_impulse_;  // N s, see contact_impulses()
  std::vector<WallImpulse> wall_impulses_;
  // The movers of a step, their velocities in the solve (the unknowns beside the particles')
  // and its scratch; active: touched by the body being solved.
  std::span<const Mover> movers_;
  std::vector<Vec6> mover_v_, mover_residual_, mover_direction_, mover_product_,
      mover_preconditioned_;
  std::vector<std::uint8_t> active_;
  std::vector<Vec3> expanded_;
};

}  // namespace hydrolink::sph
