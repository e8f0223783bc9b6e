#!/usr/bin/env python3
"""Strong and weak scaling of sphFoam -parallel to 64 nodes: a model (doc/parallel.md section 3).

A step of one rank costs its compute, (owned + halo) particles x the measured cost of a
particle-step, plus its communication: the halo refresh (one message to each rank it exchanges
with, alpha each, and the halo's records over the bandwidth beta) and the step's reductions
(about 7 allreduces of log2(P) latencies). Subdomains are the boxes of RCB on a cube of
particles at spacing dx; a rank's halo is every particle within the selection radius
R = (2h + skin) + skin = 3.64 dx (h = 1.3 dx, skin 0.2 x 2h: parallelRun.cpp) outside its
internal faces (6.77 dx, two passes, before 2026-12-25). The slowest rank (the most internal faces) sets the step. Python's standard
library only; prints the tables that doc/parallel.md section 3 quotes.
"""
import math

# Exchange schemes: (label, halo selection radius in dx, halo refreshes a step, all pairs).
# Today: the halo of one pass, refreshed at the step's start and with the predicted state
# before its second evaluation, between neighbours only (Communicator::exchangeKnown):
# R = (2h + skin) + skin = 3.64 dx, two refreshes. Until 2026-12-25: a halo two passes deep
# (the step's two evaluations), R = 2 (2h + skin) + skin = 6.77 dx, refreshed once a step, a
# message between every pair of ranks (empty ones too), then between neighbours only.
SCHEMES = [("2 passes deep, all pairs (before)", 6.77, 1, True),
           ("2 passes deep, neighbours only (before)", 6.77, 1, False),
           ("today: 1 pass deep, twice a step, neighbours only", 3.64, 2, False)]
RECORD = {2: 40, 3: 56}  # bytes a halo particle's refresh sends: position, velocity, density
REDUCTIONS = 7        # allreduces a step (3 limits, breakdown, displacement, counts, power)
# Measured on this machine (doc/parallel.md 2.4, one thread): seconds per particle-step.
COST = {2: 6.45 / (15571 * 1409), 3: 8.06 / (29464 * 469)}
CORES, THREAD_EFFICIENCY = 16, 0.8   # a node: one rank of 16 threads at 80% of 16 cores
NETWORKS = {"InfiniBand (alpha 1.5 us, beta 10 GB/s)": (1.5e-6, 10e9),
            "10 GbE (alpha 30 us, beta 1.1 GB/s)": (30e-6, 1.1e9)}


def grid(p, dim):
    """RCB on a cube: p = 2^k boxes, cut in turn along each axis (the longest first)."""
    counts = [1] * dim
    k = int(round(math.log2(p)))
    for i in range(k):
        counts[i % dim] *= 2
    return counts


def halo_of_worst_rank(n_per_rank, p, dim, R):
    """Particles within R of the internal faces of the rank with the most of them."""
    if p == 1:
        return 0.0
    side = n_per_rank ** (1.0 / dim)  # in dx
    counts = grid(p, dim)
    grown = 1.0
    for c in counts:  # an interior box: both sides internal along an axis cut more than once
        sides = 0 if c == 1 else (1 if c == 2 else 2)
        grown *= side + sides * R
    return grown - side ** dim


def neighbours_of_worst_rank(p, dim):
    counts = grid(p, dim)
    return math.prod(min(c, 3) for c in counts) - 1


def step_time(n_total, p, dim, network, scheme):
    _, R, refreshes, all_pairs = scheme
    alpha, beta = network
    n = n_total / p
    halo = halo_of_worst_rank(n, p, dim, R)
    compute = (n + halo) * COST[dim] / (CORES * THREAD_EFFICIENCY)
    if p == 1:
        return compute, 0.0
    messages = p - 1 if all_pairs else neighbours_of_worst_rank(p, dim)
    comm = refreshes * (messages * alpha + halo * RECORD[dim] / beta) + REDUCTIONS * alpha * math.log2(p)
    return compute + comm, halo / n


def efficiency(n_total, p, dim, network, scheme):
    t1, _ = step_time(n_total, 1, dim, network, scheme)
    tp, _ = step_time(n_total, p, dim, network, scheme)
    return t1 / (p * tp)


def smallest_paying(p, dim, network, scheme, target=0.5):
    """Particles per node below which P nodes run at less than `target` efficiency."""
    lo, hi = 1e2, 1e10
    for _ in range(100):
        mid = math.sqrt(lo * hi)
        if efficiency(mid * p, p, dim, network, scheme) >= target:
            hi = mid
        else:
            lo = mid
    return hi


def main():
    nodes = [1, 2, 4, 8, 16, 32, 64]
    cases = [("damBreak3D at dx = 0.006 m", 5.0e6, 3), ("damBreak3D at dx = 0.02 m", 1.6e5, 3),
             ("2D wet bed at dx = 0.0005 m", 3.6e5, 2)]
    for name, (alpha, beta) in NETWORKS.items():
        print(f"\n## Strong scaling, {name}: efficiency (halo / owned) at P nodes\n")
        print("| case | exchange | " + " | ".join(f"P = {p}" for p in nodes[1:]) + " |")
        print("|---|---|" + "---|" * (len(nodes) - 1))
        for case, n, dim in cases:
            for scheme in SCHEMES:
                cells = []
                for p in nodes[1:]:
                    _, ratio = step_time(n, p, dim, (alpha, beta), scheme)
                    cells.append(f"{efficiency(n, p, dim, (alpha, beta), scheme):.2f} ({ratio:.2f})")
                print(f"| {case} | {scheme[0]} | " + " | ".join(cells) + " |")
        print(f"\n## Weak scaling, {name}: efficiency at 64 nodes, and where a node stops paying\n")
        print("| dim | exchange | 1e5 per node | 1e6 per node | 1e7 per node | "
              "particles per node at 50% on 64 nodes |")
        print("|---|---|---|---|---|---|")
        for dim in (2, 3):
            for scheme in SCHEMES:
                cells = [f"{efficiency(per * 64, 64, dim, (alpha, beta), scheme):.2f}"
                         for per in (1e5, 1e6, 1e7)]
                paying = smallest_paying(64, dim, (alpha, beta), scheme)
                print(f"| {dim}D | {scheme[0]} | " + " | ".join(cells) + f" | {paying:.3g} |")


if __name__ == "__main__":
    main()
