#!/usr/bin/python3
"""What stepping a world from Python costs against the command line (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py \
        [WORLD] [--seconds 0.5] [--threads 1] [--rounds 2] [--control-rate 0]

Runs the world for --seconds simulated seconds, alternately with `build/hydrolink run` (its
summary's wall_time_s: stepping only, output excluded) and with hydrolink.World.advance()
(timed around the stepping alone), --rounds times each, and prints the wall times and their
ratio per step. --control-rate R steps from Python in R calls per simulated second, each
setting every joint's target first, as a control loop does; steps then also end on those
times, so there are more of them. Without it the two runs take the same steps (the Python test
suite checks that they write the same bytes).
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
    return time.perf_counter() - start, w.steps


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
        seconds, py_steps = python_seconds(args.world, args.seconds, args.threads,
                                           args.control_rate)
        py.append(seconds)
        print(f"cli {wall:.3f} s, python {py[-1]:.3f} s", flush=True)
    best_cli, best_py = min(cli), min(py)
    cli_rate = particles * steps / best_cli / 1e6
    py_rate = particles * py_steps / best_py / 1e6
    print(f"{args.world}: {particles} fluid particles, {args.threads} thread(s)")
    print(f"command line: {steps} steps in {best_cli:.3f} s, {cli_rate:.3f} M particle-steps/s; "
          f"Python: {py_steps} steps in {best_py:.3f} s, {py_rate:.3f} M; cost per step, "
          f"Python / command line = {cli_rate / py_rate:.4f} (best of {args.rounds} each)")


if __name__ == "__main__":
    main()
