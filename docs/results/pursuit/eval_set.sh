#!/bin/bash
# The grid's 20 policies (sweeps/grid, sweeps/grid2 of docs/results/README.md) evaluated with the start
# heading held (task.path_lookahead=0, as they were trained) and with path pursuit (2 m), on the screening
# episodes 500-502 and on the protocol's 1000-1002. `aprl eval --set` prints its result and writes nothing
# into the run. Run from the folder that holds sweeps/; the results go to evals/.
BIN=${BIN:-build/aprl}
here=$(dirname "$0")
for S in 500 1000; do for L in 0 2; do
  out=$here/evals/set_e${S}_L${L}; mkdir -p $out
  for R in sweeps/grid/aprl_s{0..4} sweeps/grid/non_adaptive_s{0..4} sweeps/grid2/no_reg_s{0..4} sweeps/grid2/restricted_s{0..4}; do
    $BIN eval --run $R --json --set task.path_lookahead=$L eval.seed=$S > $out/$(basename $R).json || echo "failed $R $S $L"
  done
done; done
