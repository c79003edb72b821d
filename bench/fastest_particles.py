#!/usr/bin/env python3
"""What sets the time step of a run: the fastest fluid particles, where they are, where they go.

The CFL condition makes a step dt = cfl * 2r / v_max, so the few fastest particles decide how
many steps a simulated second takes. For each window of simulated time this prints the steps,
the mean step, the largest speed, the 99.9th percentile and, for the fastest 0.5 % of the
particles, the box they occupy and their mean velocity.

    PYTHONPATH=build/python /usr/bin/python3 bench/fastest_particles.py \\
        bench/worlds/dam_break_59k.sdf --seconds 1 --window 0.1
"""
import argparse

import numpy as np

import hydrolink


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("world")
    parser.add_argument("--seconds", type=float, default=1.0)
    parser.add_argument("--window", type=float, default=0.1, help="simulated seconds per line")
    parser.add_argument("--threads", type=int, default=None)
    args = parser.parse_args()

    world = hydrolink.World(args.world, threads=args.threads)
    window_end, steps, dts = args.window, 0, []
    v_max, v_999, fast_lo, fast_hi, fast_v = [], [], [], [], []
    print("window (s)   steps  mean dt (ms)  v_max (m/s)  v_99.9% (m/s)  "
          "fastest 0.5 %: box min .. max (m), mean velocity (m/s)")
    while world.time < args.seconds - 1e-9:
        world.step()
        p = world.particles()
        speed = np.linalg.norm(p.velocity, axis=1)
        fast = speed >= np.percentile(speed, 99.5)
        steps += 1
        dts.append(world.dt)
        v_max.append(speed.max())
        v_999.append(np.percentile(speed, 99.9))
        fast_lo.append(p.position[fast].min(axis=0))
        fast_hi.append(p.position[fast].max(axis=0))
        fast_v.append(p.velocity[fast].mean(axis=0))
        if world.time >= window_end - 1e-9 or world.time >= args.seconds - 1e-9:
            fmt = lambda v: "(" + ", ".join(f"{c:5.2f}" for c in v) + ")"
            print(f"{window_end - args.window:4.2f}-{window_end:4.2f}  {steps:6d}  "
                  f"{1e3 * np.mean(dts):12.2f}  {np.max(v_max):11.2f}  {np.mean(v_999):13.2f}  "
                  f"{fmt(np.min(fast_lo, axis=0))} .. {fmt(np.max(fast_hi, axis=0))}, "
                  f"{fmt(np.mean(fast_v, axis=0))}")
            window_end += args.window
            steps, dts, v_max, v_999, fast_lo, fast_hi, fast_v = 0, [], [], [], [], [], []


if __name__ == "__main__":
    main()
