"""Gymnasium-style environments on hydrolink worlds (docs/python.md).

Gymnasium is not packaged for Debian 12, so these follow its API by shape: reset(seed, options)
returns (observation, info), step(action) returns (observation, reward, terminated, truncated,
info), and observation_space / action_space are Box objects with low, high, shape, dtype,
sample() and contains(). gymnasium.spaces.Box(space.low, space.high, dtype=space.dtype) turns
one into the real thing for an RL library.
"""

import math

import numpy as np

from hydrolink import _paths
from hydrolink._core import World


class Box:
    """A box in R^n: low <= x <= high, element-wise."""

    def __init__(self, low, high, dtype=np.float64):
        self.low = np.asarray(low, dtype=dtype)
        self.high = np.asarray(high, dtype=dtype)
        if self.low.shape != self.high.shape:
            raise ValueError("low and high differ in shape")
        self.shape = self.low.shape
        self.dtype = np.dtype(dtype)

    def sample(self, rng=None):
        """A uniform sample (infinite bounds sample a standard normal)."""
        rng = rng if rng is not None else np.random.default_rng()
        finite = np.isfinite(self.low) & np.isfinite(self.high)
        x = rng.standard_normal(self.shape)
        x[finite] = rng.uniform(self.low[finite], self.high[finite])
        return x.astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box(low={self.low}, high={self.high}, shape={self.shape}, dtype={self.dtype})"


class SwimEnv:
    """The amphibot swimming: reward is its speed along its heading.

    The robot's joints follow targets from the action, held by PD control at every rigid step
    (gains kp, kd: those of worlds/amphibot_forward.sdf's TravellingWave by default); the
    world's own controller is overridden throughout.

    action_mode "wave" (default): action = [amplitude (rad), frequency (Hz), wave_number,
      bias (rad)], a head-to-tail travelling wave as hydrolink::TravellingWave draws it: joint i
      of J aims at bias + amplitude sin(phase - 2 pi wave_number i / J), with target rates. The
      phase advances by 2 pi frequency dt, so changing the frequency never jumps the joints.
      For the first ramp_time seconds of an episode the targets grow from 0.
    action_mode "joints": action = the J joint target angles (rad), held over the control
      interval at zero target rate.

    Observation (float64, 13 + 2 J + 6 K; amphibot: J = 7 joints, K = 8 links, 75 numbers):
      head position (3, m), head orientation (4, quaternion w x y z), head linear and angular
      velocity (3 + 3), joint positions (J, rad) and velocities (J, rad/s), then per link the
      fluid force (3, N) and torque (3, N m) of the last fluid step.

    Reward: the displacement over the control interval of the links' mean position, along the
    heading (from the last link towards the first, horizontal, at the interval's start),
    divided by the interval: m/s.

    An episode is truncated after episode_time simulated seconds; it never terminates early.
    A diverging world raises hydrolink.DivergenceError. reset() restores the world's state at
    t = 0 in memory (no re-parse), so episodes are cheap to start.
    """

    metadata = {"render_modes": []}

    def __init__(self, world=None, *, control_rate=20.0, episode_time=4.0, action_mode="wave",
                 kp=2.0, kd=0.02, ramp_time=0.5, threads=None):
        if action_mode not in ("wave", "joints"):
            raise ValueError(f"action_mode must be 'wave' or 'joints', not {action_mode!r}")
        if not control_rate > 0 or not episode_time > 0 or not ramp_time >= 0:
            raise ValueError("control_rate and episode_time must be > 0, ramp_time >= 0")
        path = str(world) if world is not None else str(_paths.WORLDS / "amphibot_forward.sdf")
        self.world = World(path, threads=threads)
        self.period = 1.0 / control_rate
        self.episode_time = episode_time
        self.action_mode = action_mode
        self.kp, self.kd, self.ramp_time = kp, kd, ramp_time
        self.joint_count = len(self.world.joints().names)
        links = self.world.links()
        if self.joint_count == 0 or len(links.names) < 2:
            raise ValueError(f"{path}: SwimEnv needs a robot with joints and two or more links")
        self.link_count = len(links.names)
        if action_mode == "wave":
            self.action_space = Box([0.0, 0.0, -3.0, -1.0], [1.0, 3.0, 3.0, 1.0])
        else:
            self.action_space = Box(np.full(self.joint_count, -1.5),
                                    np.full(self.joint_count, 1.5))
        size = 13 + 2 * self.joint_count + 6 * self.link_count
        self.observation_space = Box(np.full(size, -np.inf), np.full(size, np.inf))
        self._phase = 0.0
        self.rng = np.random.default_rng()

    def reset(self, seed=None, options=None):
        """Back to t = 0. The world is deterministic; seed only seeds self.rng for sampling."""
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        self.world.reset()
        self._phase = 0.0
        return self._observation(), self._info(0.0)

    def step(self, action):
        action = np.asarray(action, dtype=np.float64)
        if action.shape != self.action_space.shape or not np.all(np.isfinite(action)):
            raise ValueError(f"action: expected {self.action_space.shape} finite numbers, "
                             f"got {action.shape}")
        action = np.clip(action, self.action_space.low, self.action_space.high)
        start = self._centroid_and_heading()
        t_end = self.world.time + self.period
        while self.world.time < t_end - 1e-9:
            targets, rates = self._targets(action, self.world.time)
            self.world.set_joint_targets(targets, rates, kp=self.kp, kd=self.kd)
            before = self.world.time
            self.world.step(max_dt=t_end - self.world.time)
            if self.action_mode == "wave":
                self._phase += 2.0 * math.pi * action[1] * (self.world.time - before)
        centroid, _ = self._centroid_and_heading()
        speed = float(np.dot(centroid - start[0], start[1]) / self.period)
        truncated = self.world.time >= self.episode_time - 1e-9
        return self._observation(), speed, False, truncated, self._info(speed)

    def _targets(self, action, time):
        if self.action_mode == "joints":
            return action, np.zeros(self.joint_count)
        amplitude, frequency, wave_number, bias = action
        ramp = 1.0 if self.ramp_time == 0 else min(1.0, time / self.ramp_time)
        ramp_rate = 0.0 if ramp >= 1.0 else 1.0 / self.ramp_time
        i = np.arange(self.joint_count)
        phase = self._phase - 2.0 * math.pi * wave_number * i / self.joint_count
        shape = amplitude * np.sin(phase) + bias
        rate = ramp_rate * shape + ramp * amplitude * 2.0 * math.pi * frequency * np.cos(phase)
        return ramp * shape, rate

    def _centroid_and_heading(self):
        x = self.world.links().position
        heading = x[0] - x[-1]
        heading[2] = 0.0
        return x.mean(axis=0), heading / max(np.linalg.norm(heading), 1e-12)

    def _observation(self):
        links, joints = self.world.links(), self.world.joints()
        return np.concatenate([
            links.position[0], links.orientation[0], links.linear_velocity[0],
            links.angular_velocity[0], joints.position, joints.velocity,
            np.hstack([links.force, links.torque]).ravel()])

    def _info(self, speed):
        return {"time": self.world.time, "head_position": self.world.links().position[0],
                "speed": speed}


__all__ = ["Box", "SwimEnv"]
