"""hydrolink.envs.SwimEnv on the amphibot in a narrow lane (tests/worlds/amphibot_lane.sdf, the
resolution and gains of worlds/amphibot_forward.sdf, 10 000 particles)."""

import pathlib

import numpy as np
import pytest

from hydrolink.envs import Box, SwimEnv

LANE = pathlib.Path(__file__).resolve().parents[1] / "worlds/amphibot_lane.sdf"


def test_a_fixed_wave_swims_forward_and_no_wave_does_not():
    env = SwimEnv(LANE, episode_time=1.5, threads=1)
    assert env.action_space.shape == (4,)
    assert env.observation_space.shape == (13 + 2 * 7 + 6 * 8,)
    obs, info = env.reset(seed=1)
    assert obs.shape == env.observation_space.shape and info["time"] == 0.0
    rewards, truncated = [], False
    while not truncated:
        obs, reward, terminated, truncated, info = env.step([0.4, 1.0, 1.0, 0.0])
        assert not terminated and obs.shape == env.observation_space.shape
        rewards.append(reward)
    assert len(rewards) == 30 and info["time"] == pytest.approx(1.5)
    # The last half second, after the 0.5 s ramp and one stroke: at least a tenth of the body
    # length (0.56 m) per second; the pool of worlds/amphibot_forward.sdf, with the world's own
    # controller, gives 0.087 m/s once steady (docs/amphibot.md).
    late = float(np.mean(rewards[-10:]))
    print(f"wave 0.4 rad, 1 Hz, 1 wave: {late:.4f} m/s over 1.0-1.5 s")
    assert late > 0.056
    # Holding every joint straight, the robot only floats.
    env.reset()
    still = [env.step([0.0, 1.0, 1.0, 0.0])[1] for _ in range(10)]
    print(f"no wave: {np.mean(still):+.5f} m/s")
    assert abs(np.mean(still)) < 0.005


def test_actions_are_checked():
    env = SwimEnv(LANE, action_mode="joints", threads=1)
    assert env.action_space.shape == (7,)
    assert env.action_space.contains(env.action_space.sample(np.random.default_rng(0)))
    env.reset()
    with pytest.raises(ValueError, match=r"expected \(7,\)"):
        env.step([0.0, 0.0])
    with pytest.raises(ValueError, match="action_mode"):
        SwimEnv(LANE, action_mode="fins")
    with pytest.raises(ValueError):
        Box([0.0], [1.0, 2.0])
