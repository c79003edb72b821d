#!/usr/bin/python3
"""Searches the amphibot's travelling wave (amplitude, frequency, wave number) for the most body
lengths per cycle, with CMA-ES (Hansen 2016, "The CMA Evolution Strategy: A Tutorial") written
in NumPy, on short episodes of hydrolink.envs.SwimEnv. docs/python.md shows a result.

    PYTHONPATH=build/python /usr/bin/python3 examples/optimize_gait.py \
        [--world worlds/amphibot_forward.sdf] [--generations 8] [--out out/optimize_gait]

Each evaluation is one episode of --episode seconds; its score is the body's mean speed over
the last --window seconds (after the ramp), over frequency times the body length. Writes
OUT/evaluations.csv (every evaluation) and OUT/best.txt (the best gait), and prints progress.
"""

import argparse
import csv
import math
import pathlib
import sys

import numpy as np

from hydrolink.envs import SwimEnv

# The search box: amplitude (rad), frequency (Hz), wave number (waves along the body).
LOW = np.array([0.1, 0.5, 0.25])
HIGH = np.array([0.8, 2.0, 2.0])


def body_length(env):
    """Head to last link, at rest, plus one module (the links are module centres)."""
    x = env.world.links().position
    spacing = np.linalg.norm(x[0] - x[1])
    return float(np.linalg.norm(x[0] - x[-1]) + spacing)


def evaluate(env, gait, episode, window, length):
    """Body lengths per cycle of `gait` (amplitude, frequency, wave number), no bias."""
    env.reset()
    steps = round(episode / env.period)
    measured = round(window / env.period)
    speeds = [env.step([gait[0], gait[1], gait[2], 0.0])[1] for _ in range(steps)]
    speed = float(np.mean(speeds[-measured:]))
    return speed / (gait[1] * length), speed


class CmaEs:
    """(mu/mu_w, lambda)-CMA-ES on [0, 1]^n with the default strategy parameters of the
    tutorial (its Table 1), maximising; samples outside the box are clipped into it."""

    def __init__(self, n, rng, sigma=0.3):
        self.n, self.rng, self.sigma = n, rng, sigma
        self.mean = np.full(n, 0.5)
        self.lam = 4 + int(3 * math.log(n))
        self.mu = self.lam // 2
        w = math.log((self.lam + 1) / 2) - np.log(np.arange(1, self.mu + 1))
        self.weights = w / w.sum()
        self.mueff = 1.0 / np.sum(self.weights**2)
        self.cc = (4 + self.mueff / n) / (n + 4 + 2 * self.mueff / n)
        self.cs = (self.mueff + 2) / (n + self.mueff + 5)
        self.c1 = 2 / ((n + 1.3) ** 2 + self.mueff)
        self.cmu = min(1 - self.c1,
                       2 * (self.mueff - 2 + 1 / self.mueff) / ((n + 2) ** 2 + self.mueff))
        self.damps = 1 + 2 * max(0.0, math.sqrt((self.mueff - 1) / (n + 1)) - 1) + self.cs
        self.chi_n = math.sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n))
        self.pc, self.ps = np.zeros(n), np.zeros(n)
        self.C = np.eye(n)
        self.generation = 0

    def ask(self):
        eigenvalues, B = np.linalg.eigh(self.C)
        self.B, self.D = B, np.sqrt(np.maximum(eigenvalues, 1e-20))
        z = self.rng.standard_normal((self.lam, self.n))
        y = z @ np.diag(self.D) @ self.B.T
        return np.clip(self.mean + self.sigma * y, 0.0, 1.0)

    def tell(self, xs, scores):
        order = np.argsort(scores)[::-1][: self.mu]  # best first
        old = self.mean
        y = (xs[order] - old) / self.sigma
        self.mean = old + self.sigma * self.weights @ y
        yw = self.weights @ y
        c_half_inv = self.B @ np.diag(1 / self.D) @ self.B.T
        self.ps = (1 - self.cs) * self.ps + math.sqrt(self.cs * (2 - self.cs) * self.mueff) * (
            c_half_inv @ yw)
        self.generation += 1
        hsig = (np.linalg.norm(self.ps) / math.sqrt(1 - (1 - self.cs) ** (2 * self.generation))
                < (1.4 + 2 / (self.n + 1)) * self.chi_n)
        self.pc = (1 - self.cc) * self.pc + hsig * math.sqrt(
            self.cc * (2 - self.cc) * self.mueff) * yw
        rank_mu = sum(w * np.outer(v, v) for w, v in zip(self.weights, y))
        self.C = ((1 - self.c1 - self.cmu) * self.C
                  + self.c1 * (np.outer(self.pc, self.pc)
                               + (1 - hsig) * self.cc * (2 - self.cc) * self.C)
                  + self.cmu * rank_mu)
        self.sigma *= math.exp((self.cs / self.damps) * (np.linalg.norm(self.ps) / self.chi_n - 1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--world", default=None, help="default: worlds/amphibot_forward.sdf")
    parser.add_argument("--generations", type=int, default=8)
    parser.add_argument("--episode", type=float, default=2.5, help="s per evaluation")
    parser.add_argument("--window", type=float, default=1.5, help="s measured at the end")
    parser.add_argument("--threads", type=int, default=None)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", default="out/optimize_gait")
    args = parser.parse_args()
    if not 0 < args.window <= args.episode - 0.5:
        sys.exit("--window must be positive and leave the 0.5 s ramp out of the episode")

    env = SwimEnv(args.world, episode_time=args.episode, threads=args.threads)
    length = body_length(env)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    cma = CmaEs(3, np.random.default_rng(args.seed))
    best = (-math.inf, None, None)
    with open(out / "evaluations.csv", "w", newline="") as f:
        table = csv.writer(f)
        table.writerow(["generation", "evaluation", "amplitude_rad", "frequency_hz",
                        "wave_number", "speed_m_s", "body_lengths_per_cycle"])
        evaluation = 0
        for generation in range(args.generations):
            xs = cma.ask()
            scores = []
            for x in xs:
                gait = LOW + x * (HIGH - LOW)
                score, speed = evaluate(env, gait, args.episode, args.window, length)
                scores.append(score)
                table.writerow([generation, evaluation, *np.round(gait, 5), round(speed, 6),
                                round(score, 6)])
                f.flush()
                evaluation += 1
                if score > best[0]:
                    best = (score, gait, speed)
            cma.tell(xs, np.array(scores))
            print(f"generation {generation}: best of generation {max(scores):.4f}, best so far "
                  f"{best[0]:.4f} body lengths per cycle at amplitude {best[1][0]:.3f} rad, "
                  f"{best[1][1]:.3f} Hz, wave number {best[1][2]:.3f}", flush=True)
    score, gait, speed = best
    (out / "best.txt").write_text(
        f"amplitude {gait[0]:.4f} rad\nfrequency {gait[1]:.4f} Hz\nwave_number {gait[2]:.4f}\n"
        f"speed {speed:.5f} m/s\nbody_lengths_per_cycle {score:.5f}\nbody_length {length:.4f} m\n")
    print(f"best: {score:.4f} body lengths per cycle ({speed:.4f} m/s), written to {out}")


if __name__ == "__main__":
    main()
