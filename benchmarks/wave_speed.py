#!/usr/bin/env python3
"""Speed of the compaction (P) wave running down a column of grains, measured
from gmpm's particle output (particles.pvd and its particles-NNNNN.vtu).

    python3 benchmarks/wave_speed.py OUTPUT_DIR [--fraction F] [--density RHO]
        [--wave-speed C] [--velocity V] [--exclude-grain G]

e.g. after `gmpm compressed_grains.prm` (prm/compressed_grains.prm, where the
piston is grain 5 counting from 0; the defaults RHO = 1900 kg/m^3,
C = 2133 m/s (the bulk P-wave speed) and V = 10 m/s are that problem's):

    python3 benchmarks/wave_speed.py output/compressed_grains

The front of a frame is the lowest y of any material point, not of the
excluded (piston) grain, whose |stress_yy| exceeds F (default 0.05) times
rho c v, the stress amplitude of a plane wave driven at speed v (about 2 MPa
by default). The threshold is tied to rho c v, not to the largest stress,
because the contact peaks between grains are several times rho c v. stress_yy
rather than the principal stress difference: the compaction wave is a
vertical compression, and the principal stress difference also responds to
shear and lateral (Poisson) stress. Before the front first appears it counts
as being at the column top; the first arrival at a height is interpolated
linearly between the last frame with the front above it and the first frame
with the front at or below it.

The grains are ordered from the top by the material points of the first
frame; a grain's top and bottom are the extreme y of its points (half a
point spacing inside its edges). Printed: time and front per frame; per
grain the first arrivals at its top and bottom and the speed between them;
the speed of a least-squares line through front y against time over the
frames (marked '*') from the first in which the front point is in a grain
below the top one up to, not including, the first in which it is in the
lowest grain, i.e. while it crosses the middle grains; and the average speed
from the top of the second grain to the top of the lowest (0.03 m for five
disks). Both measures leave out the lowest grain: at its traction-free
bottom stress_yy vanishes, so the front stalls there and becomes noisy until
reflections reach it (the lowest grain's speed in the table is that stall,
not a wave speed). A threshold front lags the first arrival when the wave
rise is spread out, so the speeds fall as F grows.
"""
import argparse
import base64
import os
import struct
import xml.etree.ElementTree as ET
import zlib


def decode(array, count):
    """Values of a deal.II binary, zlib-compressed Float32 DataArray."""
    text = "".join(array.text.split())
    n_blocks = struct.unpack("<I", base64.b64decode(text[:8])[:4])[0]
    header_chars = 4 * -(-4 * (3 + n_blocks) // 3)
    sizes = struct.unpack("<%dI" % (3 + n_blocks), base64.b64decode(text[:header_chars]))[3:]
    data, raw, offset = b"", base64.b64decode(text[header_chars:]), 0
    for size in sizes:
        data += zlib.decompress(raw[offset:offset + size])
        offset += size
    values = struct.unpack("<%df" % (len(data) // 4), data)
    if len(values) != count:
        raise ValueError("%s: %d values, expected %d" % (array.get("Name"), len(values), count))
    return values


def read_frame(path, exclude):
    """(y, |stress_yy|, grain) of the material points not in grain `exclude`."""
    piece = ET.parse(path).getroot().find(".//Piece")
    n = int(piece.get("NumberOfPoints"))
    arrays = {a.get("Name"): a for a in piece.iter("DataArray")}
    y = decode(piece.find("Points/DataArray"), 3 * n)[1::3]
    grain = decode(arrays["grain"], n)
    stress = decode(arrays["stress_yy"], n)
    keep = [i for i in range(n) if round(grain[i]) != exclude]
    return [y[i] for i in keep], [abs(stress[i]) for i in keep], [round(grain[i]) for i in keep]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("output_dir", help="directory holding particles.pvd")
    parser.add_argument("--fraction", type=float, default=0.05,
                        help="threshold as a fraction of rho c v (default 0.05)")
    parser.add_argument("--density", type=float, default=1900, help="rho in kg/m^3 (default 1900)")
    parser.add_argument("--wave-speed", type=float, default=2133,
                        help="P-wave speed c in m/s (default 2133)")
    parser.add_argument("--velocity", type=float, default=10,
                        help="piston speed v in m/s (default 10)")
    parser.add_argument("--exclude-grain", type=int, default=5,
                        help="0-based index of the piston grain to ignore (default 5)")
    args = parser.parse_args()

    pvd = ET.parse(os.path.join(args.output_dir, "particles.pvd"))
    frames = sorted((float(d.get("timestep")), d.get("file")) for d in pvd.iter("DataSet"))
    times = [t for t, _ in frames]
    data = [read_frame(os.path.join(args.output_dir, f), args.exclude_grain) for _, f in frames]

    extent = {}
    for y, g in zip(data[0][0], data[0][2]):
        low, high = extent.get(g, (y, y))
        extent[g] = (min(low, y), max(high, y))
    grains = sorted(extent, key=lambda g: -extent[g][1])
    top = extent[grains[0]][1]
    stress_scale = args.density * args.wave_speed * args.velocity
    threshold = args.fraction * stress_scale

    hits = [min(((y, g) for y, s, g in zip(*frame) if s > threshold), default=(None, None))
            for frame in data]
    fronts, front_grains = [y for y, _ in hits], [g for _, g in hits]
    started = next((i for i, f in enumerate(fronts) if f is not None), len(fronts))
    position = [top] * started + fronts[started:]

    def arrival(level):
        """Interpolated time the front first reaches `level`, or None."""
        i = next((i for i, f in enumerate(position) if f is not None and f <= level), None)
        if i is None:
            return None
        if i == 0:
            return times[0]
        above = position[i - 1]
        return times[i - 1] + (times[i] - times[i - 1]) * (above - level) / (above - position[i])

    first = lambda reached: next((i for i, g in enumerate(front_grains) if reached(g)), None)
    i_leave = first(lambda g: g not in (None, grains[0]))
    i_enter = first(lambda g: g == grains[-1])
    end = len(frames) if i_enter is None else i_enter
    fit = [] if i_leave is None else [i for i in range(i_leave, end) if fronts[i] is not None]

    print("threshold |stress_yy| > %.4g MPa (%.3g x rho c v = %.4g MPa)"
          % (threshold / 1e6, args.fraction, stress_scale / 1e6))
    print("%10s  %10s  %14s" % ("t [us]", "front y [m]", "max|syy| [MPa]"))
    for i, (t, f) in enumerate(zip(times, fronts)):
        print("%10.3f  %10s  %14.1f %s" % (t * 1e6, "-" if f is None else "%.5f" % f,
                                          max(data[i][1]) / 1e6, "*" if i in fit else ""))

    show = lambda t: "-" if t is None else "%.3f" % (t * 1e6)
    print("%5s  %9s  %9s  %9s  %9s  %10s" % ("grain", "top y", "t [us]", "bottom y", "t [us]", "c [m/s]"))
    for g in grains:
        low, high = extent[g]
        t_high, t_low = arrival(high), arrival(low)
        speed = "-" if None in (t_high, t_low) else "%.4g" % ((high - low) / (t_low - t_high))
        print("%5d  %9.6f  %9s  %9.6f  %9s  %10s" % (g, high, show(t_high), low, show(t_low), speed))

    if len(fit) >= 3:
        ts, ys = [times[i] for i in fit], [fronts[i] for i in fit]
        tm, ym = sum(ts) / len(ts), sum(ys) / len(ys)
        stt = sum((t - tm) ** 2 for t in ts)
        slope = sum((t - tm) * (y - ym) for t, y in zip(ts, ys)) / stt
        rss = sum((y - ym - slope * (t - tm)) ** 2 for t, y in zip(ts, ys))
        error = (rss / (len(ts) - 2) / stt) ** 0.5
        print("fitted speed over the middle grains: %.4g m/s +- %.2g (standard error), "
              "%d frames, t = %.4g..%.4g us" % (-slope, error, len(ts), ts[0] * 1e6, ts[-1] * 1e6))
    else:
        print("fitted speed: too few frames with the front in the middle grains")
    upper, lower = extent[grains[1]][1], extent[grains[-1]][1]
    t_upper, t_lower = arrival(upper), arrival(lower)
    if None not in (t_upper, t_lower):
        print("average speed from y = %.6f to %.6f: %.4g m/s (arrivals t = %.4g and %.4g us)"
              % (upper, lower, (upper - lower) / (t_lower - t_upper), t_upper * 1e6, t_lower * 1e6))
    else:
        print("average speed: the front does not reach the top of the lowest grain")


if __name__ == "__main__":
    main()
