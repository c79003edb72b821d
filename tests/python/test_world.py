"""hydrolink.World: determinism, save/restore/reset, the command line's bytes, zero-copy views,
joint commands and errors (docs/python.md). Run by ctest (python.*) with PYTHONPATH=build/python
and HYDROLINK_CLI=build/hydrolink."""

import filecmp
import os
import pathlib
import signal
import subprocess
import threading

import numpy as np
import pytest

import hydrolink

ROOT = pathlib.Path(__file__).resolve().parents[2]
STIRRED = str(ROOT / "tests/worlds/stirred_tank.sdf")  # 2280 particles, one driven joint


def state(world):
    """The world's particles in id order and its links, as copies."""
    p = world.particles()
    order = np.argsort(p.id)
    links = world.links()
    return {
        "id": p.id[order].copy(),
        "position": p.position[order].copy(),
        "velocity": p.velocity[order].copy(),
        "pressure": p.pressure[order].copy(),
        "link_position": links.position,
        "link_force": links.force,
        "joint_position": world.joints().position,
    }


def assert_same(a, b):
    for key in a:
        np.testing.assert_array_equal(a[key], b[key], err_msg=key)


def drive(world, steps):
    """A fixed command sequence: efforts, then targets with velocities, then the controller."""
    for k in range(steps):
        if k < steps // 3:
            world.set_joint_efforts({"stirrer::spin": 0.02 * np.sin(k)})
        elif k < 2 * steps // 3:
            world.set_joint_targets([0.3], velocities=[1.0])
        world.step()


def test_two_worlds_with_the_same_commands_stay_identical():
    a, b = hydrolink.World(STIRRED, threads=1), hydrolink.World(STIRRED, threads=1)
    drive(a, 30)
    drive(b, 30)
    assert a.time == b.time > 0.0
    assert_same(state(a), state(b))


def test_the_thread_count_does_not_change_the_results():
    a, b = hydrolink.World(STIRRED, threads=1), hydrolink.World(STIRRED, threads=2)
    drive(a, 12)
    drive(b, 12)
    assert_same(state(a), state(b))


def test_reset_then_the_same_commands_repeat_the_first_run():
    world = hydrolink.World(STIRRED, threads=1)
    start = state(world)
    drive(world, 30)
    first = state(world)
    world.reset()
    assert world.time == 0.0
    assert_same(state(world), start)
    drive(world, 30)
    assert_same(state(world), first)


def test_restore_mid_run_reproduces_the_continuation():
    world = hydrolink.World(STIRRED, threads=1)
    drive(world, 10)
    saved, saved_time = world.save(), world.time
    assert isinstance(saved, bytes)
    drive(world, 20)
    continued = state(world)
    world.restore(saved)
    assert world.time == saved_time
    drive(world, 20)
    assert_same(state(world), continued)


def test_a_state_of_another_world_is_refused():
    other = hydrolink.World(str(ROOT / "tests/worlds/tiny_tank.sdf"), threads=1)
    world = hydrolink.World(STIRRED, threads=1)
    with pytest.raises(hydrolink.InputError, match="another world"):
        world.restore(other.save())
    with pytest.raises(hydrolink.InputError, match="not a usable checkpoint"):
        world.restore(b"not a state")


def test_the_python_run_writes_the_bytes_of_the_command_line(tmp_path):
    cli, py = tmp_path / "cli", tmp_path / "python"
    end = 0.1
    subprocess.run([os.environ.get("HYDROLINK_CLI", str(ROOT / "build/hydrolink")), "run",
                    STIRRED, "--until", str(end), "--out", str(cli), "--threads", "1",
                    "--quiet"], check=True)
    world = hydrolink.World(STIRRED, threads=1)
    world.write_frame(py)
    while world.time < end - 1e-9:
        world.advance(1.0 / world.frame_rate)
        world.write_frame(py)
    names = sorted(str(f.relative_to(cli)) for f in cli.rglob("*")
                   if f.is_file() and f.name != "summary.json")
    assert len(names) == 2 * 6 + 5  # fluid and bodies frames 0..5, two series, three tables
    match, mismatch, errors = filecmp.cmpfiles(cli, py, names, shallow=False)
    assert (mismatch, errors) == ([], [])
    assert len(match) == len(names)


def test_particles_are_read_only_views_that_outlive_the_step():
    world = hydrolink.World(STIRRED, threads=1)
    world.step()
    p = world.particles()
    for a in (p.position, p.velocity, p.density, p.pressure, p.id, p.phase):
        assert not a.flags.writeable and not a.flags.owndata
        assert isinstance(a.base, hydrolink._core._ParticleMemory)
    assert p.position.shape == (2280, 3) and p.position.dtype == np.float32
    assert p.id.dtype == np.int32 and p.phase.dtype == np.uint8
    with pytest.raises(ValueError):
        p.position[0, 0] = 1.0
    # Two calls between steps see the same memory: no copy.
    assert np.shares_memory(p.position, world.particles().position)
    kept = p.position.copy(), p.id.copy()
    world.step()
    # The views kept across the step still show the state they were taken at ...
    np.testing.assert_array_equal(p.position, kept[0])
    np.testing.assert_array_equal(p.id, kept[1])
    # ... and no longer the simulation's memory, which has moved on.
    fresh = world.particles()
    assert not np.shares_memory(p.position, fresh.position)
    assert not np.array_equal(fresh.position[np.argsort(fresh.id)], kept[0][np.argsort(kept[1])])
    del world
    assert np.isfinite(p.position).all()  # still valid with the world gone


def test_joint_commands_override_the_controller_for_one_step():
    world = hydrolink.World(STIRRED, threads=1)
    assert world.joints().names == ["stirrer::spin"]
    assert world.links().names == ["stirrer::blade"]
    world.advance(0.1)
    assert world.joints().velocity[0] > 1.0  # the JointVelocity controller spins it at 2 rad/s
    world.set_joint_efforts({"stirrer::spin": 0.0})
    world.step()
    assert world.joints().effort[0] == 0.0
    world.step()  # the controller again
    assert world.joints().effort[0] > 0.0
    # Held at 0.5 rad for the whole of an advance(), the blade stops there against the swirl
    # it set going (in 0.3 s: the default gains leave the water's added inertia out).
    world.set_joint_targets({"stirrer::spin": 0.5})
    world.advance(0.4)
    joints = world.joints()
    print(f"target 0.5 rad: at {joints.position[0]:.4f} rad, {joints.velocity[0]:.4f} rad/s")
    assert joints.position[0] == pytest.approx(0.5, abs=0.02)
    assert abs(joints.velocity[0]) < 0.2
    # The water pushes back on the blade that stopped it.
    assert np.linalg.norm(world.links().torque[0]) > 0.0


def test_bad_input_raises_clear_exceptions():
    with pytest.raises(hydrolink.InputError, match="no_such_world.sdf"):
        hydrolink.World("no_such_world.sdf")
    bad = ROOT / "tests/worlds/bad/emitter_unknown_link.sdf"
    with pytest.raises(hydrolink.InputError, match=r"emitter_unknown_link\.sdf:\d+: <link>"):
        hydrolink.World(str(bad))
    assert issubclass(hydrolink.InputError, ValueError)
    world = hydrolink.World(STIRRED, threads=1)
    with pytest.raises(KeyError, match="no joint 'nope'.*stirrer::spin"):
        world.set_joint_efforts({"nope": 1.0})
    with pytest.raises(ValueError, match="sequence of 1 numbers"):
        world.set_joint_targets([0.1, 0.2])
    with pytest.raises(ValueError, match="sequence of 1 numbers"):
        world.set_joint_efforts(np.zeros((1, 1)))
    with pytest.raises(ValueError, match="finite"):
        world.set_joint_efforts([float("nan")])
    with pytest.raises(ValueError):
        world.advance(-1.0)
    with pytest.raises(ValueError):
        hydrolink.World(STIRRED, threads=0)


def test_divergence_raises_with_the_message_of_exit_code_3():
    world = hydrolink.World(str(ROOT / "tests/worlds/diverge.sdf"), threads=1)
    with pytest.raises(hydrolink.DivergenceError, match=r"diverged at t = .*wall check"):
        world.advance(1.0)


def test_ctrl_c_stops_a_long_advance_between_steps():
    world = hydrolink.World(STIRRED, threads=1)
    world.set_joint_efforts({"stirrer::spin": 0.0})
    threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    with pytest.raises(KeyboardInterrupt):
        world.advance(1000.0)
    stopped = world.time
    assert 0.0 < stopped < 1000.0
    world.step()  # the world steps on, and the interrupted advance's override is gone
    assert world.time > stopped and world.joints().effort[0] != 0.0
