"""hydrolink: SPH fluids two-way coupled with articulated rigid bodies, driven from Python.

    import hydrolink
    world = hydrolink.World("worlds/amphibot_forward.sdf", threads=1)
    world.advance(0.5)
    p = world.particles()        # read-only NumPy views, see World.particles
    f = world.links().force      # the fluid's force on each moving link

docs/python.md describes the API; hydrolink.envs holds the Gymnasium-style environments.
"""

from hydrolink._core import (
    DivergenceError,
    InputError,
    Joints,
    Links,
    OutputError,
    Particles,
    World,
)

__all__ = ["DivergenceError", "InputError", "Joints", "Links", "OutputError", "Particles", "World"]
