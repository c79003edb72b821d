"""Types of hydrolink._core, the compiled module (python/core.cpp); docs/python.md."""

import os
from typing import Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

Commands = Union[Mapping[str, float], Sequence[float], npt.NDArray[np.float64]]

class InputError(ValueError):
    """A bad world file or saved state: "FILE:LINE: <element>: what is wrong" (exit code 2)."""

class DivergenceError(RuntimeError):
    """The run blew up: when, which check and where (exit code 3)."""

class OutputError(OSError):
    """An output file could not be written (exit code 4)."""

class Particles:
    """Read-only views (no copy) of the fluid particles, in the simulation's storage order,
    which changes from step to step (it is sorted in space): follow particles by `id`.

    The views show the state at the time particles() was called, and stay valid after the
    world steps on or is gone: a world whose views are alive hands them its arrays before it
    changes and goes on with a copy. np.array(view) copies."""

    position: npt.NDArray[np.float32]  # (N, 3), m
    velocity: npt.NDArray[np.float32]  # (N, 3), m/s
    density: npt.NDArray[np.float32]  # (N,), kg/m^3
    pressure: npt.NDArray[np.float32]  # (N,), Pa
    id: npt.NDArray[np.int32]  # (N,), unique over the run, never reused
    phase: npt.NDArray[np.uint8]  # (N,), index of the particle's <fluid> in the world file

class Links:
    """The moving links now (copies), in world order, named "model::link"."""

    names: list[str]
    position: npt.NDArray[np.float64]  # (K, 3), link frame origin, m
    orientation: npt.NDArray[np.float64]  # (K, 4), quaternion w, x, y, z
    linear_velocity: npt.NDArray[np.float64]  # (K, 3), of the centre of mass, m/s
    angular_velocity: npt.NDArray[np.float64]  # (K, 3), rad/s
    force: npt.NDArray[np.float64]  # (K, 3), the fluid's over the last step, N
    torque: npt.NDArray[np.float64]  # (K, 3), about the centre of mass, N m

class Joints:
    """The joints with one degree of freedom (revolute, continuous, prismatic), "model::joint"."""

    names: list[str]
    position: npt.NDArray[np.float64]  # (J,), rad or m
    velocity: npt.NDArray[np.float64]  # (J,), rad/s or m/s
    effort: npt.NDArray[np.float64]  # (J,), applied in the last rigid step, N m or N

class World:
    """A hydrolink world (an SDF file with a hydrolink::Fluid element), stepped from Python.

    Deterministic: the same file and the same commands give the same arrays, for any thread
    count. Steps land on the world's output frame times, as `hydrolink run` does. The GIL is
    released while the world steps. One World is not to be used from two threads at once."""

    def __init__(self, path: Union[str, os.PathLike], threads: Optional[int] = None) -> None:
        """Loads and builds the world; raises InputError as `hydrolink run` exits 2.
        threads: OpenMP threads for this world's steps (default: OMP_NUM_THREADS or all)."""
    @property
    def time(self) -> float:
        """Simulated time, s."""
    @property
    def dt(self) -> float:
        """The last step's time step, s."""
    @property
    def steps(self) -> int:
        """Fluid steps (coupled exchanges) taken since t = 0."""
    @property
    def frame_rate(self) -> float:
        """The world's <output><rate>, frames per simulated second."""
    @property
    def end_time(self) -> float:
        """The world's <end_time>, s (nothing stops a World there)."""
    @property
    def warnings(self) -> list[str]:
        """What `hydrolink run` would warn about on loading this world."""
    def step(self, max_dt: Optional[float] = None) -> None:
        """One coupled exchange (a fluid step and its rigid sub-steps), no longer than max_dt
        and ending no later than the next frame time. Raises DivergenceError."""
    def advance(self, seconds: float) -> None:
        """Steps until `seconds` more have been simulated; the last step lands on it. Ctrl-C
        stops it between two steps (KeyboardInterrupt)."""
    def particles(self) -> Particles: ...
    def links(self) -> Links: ...
    def joints(self) -> Joints: ...
    def set_joint_efforts(self, efforts: Commands) -> None:
        """Efforts (N m or N) for the next step() or advance(), replacing the controllers' for
        the joints named: a dict by name, or one number per joints() entry. Bounded by each
        joint's effort limit. Unknown names raise KeyError; a wrong shape ValueError."""
    def set_joint_targets(self, targets: Commands, velocities: Optional[Commands] = None,
                          kp: Optional[float] = None, kd: Optional[float] = None) -> None:
        """Target positions (and rates) for the next step() or advance(), held at every rigid
        step by PD control: kp (target - position) + kd (rate - velocity), bounded by the
        effort limit. Default gains: those JointTrajectory derives from the joint's inertia
        (docs/world-format.md)."""
    def save(self) -> bytes:
        """The whole state (a checkpoint in memory)."""
    def restore(self, state: bytes) -> None:
        """Back to a save() of this world; the steps that follow repeat bit for bit. Raises
        InputError for a state of another world or damaged bytes."""
    def reset(self) -> None:
        """Back to t = 0 without reading the world again."""
    def write_frame(self, dir: Union[str, os.PathLike]) -> None:
        """Writes the current state as the next frame into dir (fluid and bodies VTK,
        frames.csv, bodies.csv, joints.csv, ParaView series), as `hydrolink run` does; a new
        directory starts at frame 0. Raises OutputError."""
