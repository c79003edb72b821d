#!/usr/bin/python3
"""What stepping a world from Python costs against the command line (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py \
        [WORLD] [--seconds 0.5] [--threads 1] [--rounds 2] [--control-rate 0]

Runs the world for --seconds simulated seconds, alternately with `build/hydrolink run` (its
summary's wall_time_s: stepping only, output excluded) and with hydrolink.World.advance()
(timed around the stepping alone), --rounds times each, and prints the wall times and their
ratio. --control-rate R steps from Python in R calls per simulated second, each setting every
joint's target first, as a control loop does. The two runs take the same steps: the Python
test suite checks that they write the same bytes.
"""

import argparse
import json
import pathlib
import subprocess
import tempfile
import time

import hydrolink

ROOT = pathlib.Path(__file__).resolve().parents[1]


def cli_seconds(world, seconds, threads):
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([str(ROOT / "build/hydrolink"), "run", world, "--until", str(seconds),
                        "--threads", str(threads), "--out", out, "--quiet"], check=True)
        summary = json.loads((pathlib.Path(out) / "summary.json").read_text())
    return summary["wall_time_s"], summary["steps"], summary["fluid_particles"]


def python_seconds(world, seconds, threads, control_rate):
    w = hydrolink.World(world, threads=threads)
    joints = len(w.joints().names)
    start = time.perf_counter()
    if control_rate > 0:
        for _ in range(round(seconds * control_rate)):
            if joints:
                w.set_joint_targets(w.joints().position)
            w.advance(1.0 / control_rate)
    else:
        w.advance(seconds)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("world", nargs="?", default=str(ROOT / "worlds/amphibot_forward.sdf"))
    parser.add_argument("--seconds", type=float, default=0.5)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--control-rate", type=float, default=0.0)
    args = parser.parse_args()
    cli, py = [], []
    for _ in range(args.rounds):
        wall, steps, particles = cli_seconds(args.world, args.seconds, args.threads)
        cli.append(wall)
        py.append(python_seconds(args.world, args.seconds, args.threads, args.control_rate))
        print(f"cli {wall:.3f} s, python {py[-1]:.3f} s", flush=True)
    best_cli, best_py = min(cli), min(py)
    print(f"{args.world}: {particles} fluid particles, {steps} steps, {args.threads} thread(s)")
    print(f"command line: {best_cli:.3f} s ({particles * steps / best_cli / 1e6:.3f} M "
          f"particle-steps/s); Python: {best_py:.3f} s ({particles * steps / best_py / 1e6:.3f} "
          f"M); Python / command line = {best_py / best_cli:.4f} (best of {args.rounds} each)")


if __name__ == "__main__":
    main()
