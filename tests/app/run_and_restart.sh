#!/usr/bin/env bash
# The output contract on a small case:
#  - a run writes summary.json, timeseries.csv, fields (.h5 + .xmf) and checkpoint.h5;
#  - N steps in one go equal N/2 steps, checkpoint, restart, N/2 steps (bitwise:
#    the monitor series are compared as text written with 17 digits);
#  - 2 MPI ranks give the same series as 1.
set -euo pipefail
velarium="$1"; case_file="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
"$velarium" run "$case_file" --out "$work/full"
for f in summary.json timeseries.csv checkpoint.h5 fields/fluid.xmf; do
  [[ -s "$work/full/$f" ]] || { echo "missing $f"; exit 1; }
done
ls "$work/full/fields/"*.h5 > /dev/null
# No temporary file may be left behind.
if find "$work/full" -name '*.tmp*' | grep -q .; then echo "temporary files left"; exit 1; fi

"$velarium" run "$case_file" --out "$work/half" --set time.end=1.0
"$velarium" run --restart "$work/half/checkpoint.h5" --set time.end=2.0
diff "$work/full/timeseries.csv" "$work/half/timeseries.csv"

mpirun --oversubscribe -n 2 "$velarium" run "$case_file" --out "$work/np2"
diff "$work/full/timeseries.csv" "$work/np2/timeseries.csv"
echo "run, restart and 2-rank series identical"
