#!/bin/bash
# Write time and size of one particle frame of 10^6 material points as VTU
# and as HDF5/XDMF (Output/Format), and of a checkpoint of the same state:
# an elastic box filling 500 x 500 cells with 2 x 2 points per cell, one
# step, frames at t = 0 and at the end, a checkpoint at the end. Reports
# the 'output' and 'checkpoint' sections of the timing summary (two frames
# each; the stress histograms are switched on and included, but small) and
# the file sizes.
#
#   bash benchmarks/output_formats.sh [ranks]     (default 1)
set -e
top=$(cd "$(dirname "$0")/.." && pwd)
gmpm=$top/build/gmpm
ranks=${1:-1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for format in vtu hdf5; do
  cat > "$work/$format.prm" <<PRM
set Dimension = 2
subsection Geometry
  set Lower corner    = 0, 0
  set Upper corner    = 1, 1
  set Number of cells = 500, 500
end
subsection Grains
  set Number of grains = 1
  subsection Grain 1
    set Shape        = box
    set Lower corner = 0, 0
    set Upper corner = 1, 1
    set Velocity     = 1, 0
  end
end
subsection Time integration
  set End time          = 1e-6
  set Time step control = fixed
  set Time step         = 1e-6
end
subsection Output
  set Directory       = $work/$format
  set Format          = $format
  set Output interval = 1e-6
  set Write grid      = false
  set Write stress diagnostics = true
  set Progress interval = 0
end
subsection Checkpoint
  set Interval = 1e-6
end
PRM
  mpirun -np "$ranks" --oversubscribe "$gmpm" "$work/$format.prm" > "$work/$format.log"
  frame=$(du -cb "$work/$format"/particles-00001* | tail -1 | cut -f1)
  checkpoint=$(du -b "$work/$format"/checkpoint-*.h5 | cut -f1)
  output=$(grep "^| output " "$work/$format.log" | awk -F'|' '{print $4}')
  saved=$(grep "^| checkpoint " "$work/$format.log" | awk -F'|' '{print $4}')
  points=$(grep -o "[0-9]* material points" "$work/$format.log")
  echo "$format, $ranks rank(s), $points: 2 frames in$output, one frame $((frame / 1000000)) MB; checkpoint in$saved, $((checkpoint / 1000000)) MB"
done
