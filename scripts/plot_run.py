#!/usr/bin/env python3
"""Plots of one run's statistics, to look at instead of reading columns.

    python3 scripts/plot_run.py output/RUN [--statistics statistics.csv] [--out DIR]

Reads RUN/statistics.csv (gmpm's CSV statistics table) and writes, into
RUN/plots/ (or DIR):

  energy.png     kinetic (particle and grid), strain and total energy; the
                 terms of the energy ledger of Eq. (85) (work of the
                 corrections, bonds, gravity and drivers; each dissipation)
                 and the balance E + dissipated - work - E0 in E_s
  momentum.png   each momentum component
  time_step.png  the time step and the halvings of each step
  solver.png     Newton and linear iterations and residual evaluations per
                 step (implicit runs)
  contact.png    the grain and wall contact nodes, bonded pairs

and prints the file names. The plots show only the columns the table has.
"""
import argparse
import os
import sys

import numpy as np

from study import read_csv


LEDGER = [("normal_contact_work", "+", "normal contact/wall work (79)"),
          ("bond_work", "+", "bond work"),
          ("gravity_work", "+", "gravity work"),
          ("driven_grain_work", "+", "driver work"),
          ("friction_dissipation", "-", "friction (82)"),
          ("theta_dissipation", "-", "theta - 1/2 (85)"),
          ("lumped_mass_dissipation", "-", "lumped mass (84)"),
          ("plastic_dissipation", "-", "plastic (83)"),
          ("damping_dissipation", "-", "damping"),
          ("leapfrog_dissipation", "-", "leapfrog update")]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run", help="the run's output directory")
    parser.add_argument("--statistics", default="statistics.csv",
                        help="name of the statistics table (Output/Statistics file)")
    parser.add_argument("--out", help="directory for the PNGs (default RUN/plots)")
    args = parser.parse_args()
    path = os.path.join(args.run, args.statistics)
    if not os.path.isfile(path):
        sys.exit("plot_run.py: no statistics table %s" % path)
    try:
        s = read_csv(path)
    except ValueError as e:
        sys.exit("plot_run.py: %s" % e)
    out = args.out or os.path.join(args.run, "plots")
    os.makedirs(out, exist_ok=True)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = s["time"]
    written = []

    def save(fig, name):
        fig.tight_layout()
        fig.savefig(os.path.join(out, name), dpi=110)
        plt.close(fig)
        written.append(os.path.join(out, name))

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for c in ("particle_kinetic_energy", "grid_kinetic_energy", "strain_energy",
              "total_energy"):
        if c in s:
            top.plot(t, s[c], label=c)
    top.set_ylabel("energy [J; J/m in 2D]")
    top.legend(fontsize=8)
    top.grid(alpha=0.3)
    E0 = s["total_energy"][0]
    scale = E0 if E0 > 0 else max(np.abs(s["total_energy"]).max(), 1e-300)
    for c, sign, label in LEDGER:
        if c in s and np.abs(s[c]).max() > 0:
            bottom.plot(t, (1 if sign == "+" else -1) * s[c] / scale, label=sign + " " + label)
    bottom.plot(t, (s["total_energy"] - E0) / scale, "k", lw=2, label="E - E0")
    if "energy_balance" in s:
        bottom.plot(t, s["energy_balance"], "k--", label="balance (unaccounted)")
    bottom.set_ylabel("change of E [E_s]")
    bottom.set_xlabel("t [s]")
    bottom.legend(fontsize=7, ncol=2)
    bottom.grid(alpha=0.3)
    save(fig, "energy.png")

    def columns_plot(columns, ylabel, name, style="-"):
        """The columns of @p columns the table has, against time."""
        fig, ax = plt.subplots(figsize=(8, 4))
        for c in columns:
            if c in s:
                ax.plot(t, s[c], style, label=c)
        ax.set_xlabel("t [s]")
        ax.set_ylabel(ylabel)
        ax.legend()
        ax.grid(alpha=0.3)
        save(fig, name)

    columns_plot(("momentum_x", "momentum_y", "momentum_z"),
                 "momentum [kg m/s; kg/s in 2D]", "momentum.png")

    fig, ax = plt.subplots(figsize=(8, 4))
    ax.semilogy(t[1:], s["dt"][1:], label="dt")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("dt [s]")
    ax.grid(alpha=0.3)
    if "dt_halvings" in s and s["dt_halvings"].max() > 0:
        twin = ax.twinx()
        twin.plot(t, s["dt_halvings"], "C3.", label="halvings")
        twin.set_ylabel("halvings in the step", color="C3")
    save(fig, "time_step.png")

    if "newton_iterations" in s and s["newton_iterations"].max() > 0:
        columns_plot(("newton_iterations", "linear_iterations", "residual_evaluations"),
                     "per step", "solver.png", ".")
    columns_plot(("contact_nodes", "wall_nodes", "bonded_pairs"), "count", "contact.png")
    print("\n".join(written))


if __name__ == "__main__":
    main()
