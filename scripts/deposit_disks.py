#!/usr/bin/env python3
"""A random packing of touching disks at rest, by ballistic deposition
(Visscher & Bolsterli 1972): each disk, of a radius drawn uniformly from
[rmin, rmax], falls at a random x into a box of the given width and rolls
down over the disks it meets until it rests on the floor, on two disks, or
on a disk and a side wall. Unlike the sequential random addition of
'Grains/Grain set/Type = random packing', whose disks are apart, every disk
of this packing carries load: a piston on top compresses a contact network
from the first micrometre. Writes the CSV of 'Grains/Grain set/File' (x, y,
radius, material, v_x, v_y; m) and prints the height of the packing.

    python3 scripts/deposit_disks.py --width 8e-3 --count 36 --rmin 5e-4
        --rmax 7e-4 --seed 1 --material photoelastic --out FILE
"""
import argparse
import math
import random


def overlaps(disks, x, y, r, skip, width):
    """Whether a disk at (x, y) of radius r crosses the floor, a side wall
    or a disk of @p disks other than those in @p skip."""
    if y < r or x < r or x > width - r:
        return True
    return any(k not in skip and math.hypot(x - xk, y - yk) < r + rk
               for k, (xk, yk, rk) in enumerate(disks))


def drop(disks, x, r, below):
    """Fall from height @p below at abscissa x: the resting height and the
    support (a disk index, or None for the floor)."""
    y, support = r, None
    for k, (xk, yk, rk) in enumerate(disks):
        dx = abs(x - xk)
        if dx < r + rk:
            contact = yk + math.sqrt((r + rk) ** 2 - dx ** 2)
            if y < contact <= below + 1e-15:
                y, support = contact, k
    return y, support


def roll(disks, x, y, r, j, width):
    """Roll the disk at (x, y), resting on disk j, down around j until it
    meets something: returns (x, y, next support or None when at rest,
    fell) with fell when it ran off j's side."""
    xj, yj, rj = disks[j]
    R = r + rj
    phi = math.atan2(y - yj, x - xj)
    direction = -1 if x > xj or (x == xj and random.random() < 0.5) else 1
    end = 0 if direction < 0 else math.pi
    step = 1e-3 * direction

    def position(angle):
        return xj + R * math.cos(angle), yj + R * math.sin(angle)

    while (phi - end) * direction < 0:
        trial = phi + step
        if (trial - end) * direction > 0:
            trial = end
        if overlaps(disks, *position(trial), r, {j}, width):
            low, high = phi, trial  # low free, high blocked
            for _ in range(60):
                middle = 0.5 * (low + high)
                if overlaps(disks, *position(middle), r, {j}, width):
                    high = middle
                else:
                    low = middle
            x, y = position(low)
            x_h, y_h = position(high)
            # What blocked the roll: floor and walls hold the disk; a disk
            # k holds it if its centre lies beyond x (two supports).
            if y_h < r or x_h < r or x_h > width - r:
                return x, y, None, False
            k = min((k for k in range(len(disks)) if k != j),
                    key=lambda k: math.hypot(x - disks[k][0], y - disks[k][1]) -
                    r - disks[k][2])
            if (disks[k][0] - x) * (x - xj) > 0:
                return x, y, None, False
            return x, y, k, False
        phi = trial
    x, y = position(end)
    return x, y, None, True


def deposit(width, count, rmin, rmax, seed):
    random.seed(seed)
    disks = []
    for _ in range(count):
        r = random.uniform(rmin, rmax)
        x = random.uniform(r, width - r)
        y, support = drop(disks, x, r, math.inf)
        while support is not None:
            x, y, support, fell = roll(disks, x, y, r, support, width)
            if fell:
                y, support = drop(disks, x, r, y)
        disks.append((x, y, r))
    return disks


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--width", type=float, required=True)
    parser.add_argument("--count", type=int, required=True)
    parser.add_argument("--rmin", type=float, required=True)
    parser.add_argument("--rmax", type=float, required=True)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--material", default="grain")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    disks = deposit(args.width, args.count, args.rmin, args.rmax, args.seed)
    with open(args.out, "w") as out:
        out.write("# scripts/deposit_disks.py --width %g --count %d --rmin %g --rmax %g "
                  "--seed %d\n" % (args.width, args.count, args.rmin, args.rmax, args.seed))
        out.write("# x, y, radius, material, v_x, v_y (m, m, m, -, m/s, m/s)\n")
        for x, y, r in disks:
            out.write("%.15g, %.15g, %.15g, %s, 0, 0\n" % (x, y, r, args.material))
    top = max(y + r for x, y, r in disks)
    fraction = sum(math.pi * r * r for _, _, r in disks) / (args.width * top)
    print("%d disks, top at %.6g m, area fraction below it %.3f" % (len(disks), top, fraction))


if __name__ == "__main__":
    main()
