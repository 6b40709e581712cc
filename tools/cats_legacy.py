#!/usr/bin/env python3
"""Writes combinatorial auctions of the classic "legacy" bid distributions in the CATS text
format (docs/outputs.md, "Combinatorial auctions as input"), for benchmarking the winner
solvers against CBC on instances of the kind the auction literature uses (docs/performance.md,
"Combinatorial auctions"). Our own generator, in the manner of the distributions the CATS paper
lists under their legacy names; not the CATS program's output.

  python3 tools/cats_legacy.py --out DIR [--goods 100] [--bids 1000] [--seed 1]
                               [--dist L2,L3,L4,L6,L7] [--per-bidder 1] [--count 1]

Distributions (each bid's goods are distinct, drawn uniformly):
  L2 weighted random  number of goods uniform in 1..goods, price uniform in [0, number]
  L3 uniform          3 goods, price uniform in [0, 1]
  L4 decay            1 good, then one more while a coin of 0.55 says so, price in [0, number]
  L6 exponential      number g with chance proportional to exp(-g / 5), price in [0, number]
  L7 binomial         each good with chance 0.2 (at least one), price in [0, number]
With --per-bidder K > 1, every K consecutive bids are one bidder's, who wins at most one of
them: they share a dummy good, numbered from `goods` on, as CATS writes it.
Files: DIR/<dist>-g<goods>-b<bids>[-x<K>]-s<seed>.txt. Exit status 2 on bad arguments.
"""
import argparse
import math
import os
import random
import sys

DISTS = ("L2", "L3", "L4", "L6", "L7")


def draw_goods(rng, goods, count):
    chosen = set()
    while len(chosen) < count:
        chosen.add(rng.randrange(goods))
    return sorted(chosen)


def one_bid(rng, dist, goods):
    if dist == "L2":
        n = rng.randrange(1, goods + 1)
        return draw_goods(rng, goods, n), rng.random() * n
    if dist == "L3":
        return draw_goods(rng, goods, min(3, goods)), rng.random()
    if dist == "L4":
        n = 1
        while n < goods and rng.random() < 0.55:
            n += 1
        return draw_goods(rng, goods, n), rng.random() * n
    if dist == "L6":
        weights = [math.exp(-g / 5.0) for g in range(1, goods + 1)]
        pick = rng.random() * sum(weights)
        n = 1
        for g, w in enumerate(weights, start=1):
            pick -= w
            if pick <= 0:
                n = g
                break
        return draw_goods(rng, goods, n), rng.random() * n
    # L7
    chosen = [g for g in range(goods) if rng.random() < 0.2]
    if not chosen:
        chosen = [rng.randrange(goods)]
    return chosen, rng.random() * len(chosen)


def write(path, dist, goods, bids, per_bidder, seed):
    rng = random.Random(f"{dist}-{goods}-{bids}-{per_bidder}-{seed}")
    dummy = (bids + per_bidder - 1) // per_bidder if per_bidder > 1 else 0
    lines = [
        f"%% {dist} legacy distribution, {goods} goods, {bids} bids, {per_bidder} a bidder, seed {seed}",
        "%% written by tools/cats_legacy.py (mrtasim)",
        "",
        f"goods {goods}",
        f"bids {bids}",
        f"dummy {dummy}",
        "",
    ]
    for b in range(bids):
        chosen, price = one_bid(rng, dist, goods)
        if per_bidder > 1:
            chosen = chosen + [goods + b // per_bidder]
        lines.append("\t".join([str(b), f"{price * 1000.0:.3f}"] + [str(g) for g in chosen] + ["#"]))
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, path)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", required=True)
    p.add_argument("--goods", type=int, default=100)
    p.add_argument("--bids", type=int, default=1000)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--count", type=int, default=1, help="instances per distribution (seeds seed, seed+1, ...)")
    p.add_argument("--dist", default=",".join(DISTS))
    p.add_argument("--per-bidder", type=int, default=1)
    a = p.parse_args()
    dists = [d.strip() for d in a.dist.split(",") if d.strip()]
    for d in dists:
        if d not in DISTS:
            print(f"error: --dist: unknown distribution '{d}' (known: {', '.join(DISTS)})", file=sys.stderr)
            return 2
    for name, v, low in (("--goods", a.goods, 1), ("--bids", a.bids, 0), ("--count", a.count, 1),
                         ("--per-bidder", a.per_bidder, 1)):
        if v < low:
            print(f"error: {name}: must be >= {low}, got {v}", file=sys.stderr)
            return 2
    os.makedirs(a.out, exist_ok=True)
    for d in dists:
        for k in range(a.count):
            seed = a.seed + k
            tag = f"-x{a.per_bidder}" if a.per_bidder > 1 else ""
            write(os.path.join(a.out, f"{d}-g{a.goods}-b{a.bids}{tag}-s{seed}.txt"), d, a.goods, a.bids,
                  a.per_bidder, seed)
    return 0


if __name__ == "__main__":
    sys.exit(main())
