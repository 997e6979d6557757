#!/usr/bin/env bash
# subgrade's peer benchmark (`plate-load bench`) and LIGGGHTS 3.8 on the same packing, alternating:
# bench/side_by_side.sh with PROGRAMS="subgrade liggghts" (kept for existing users; every option,
# output and exit status is that script's, see its header).
#
#   bench/liggghts/side_by_side.sh PACKING L N_REPEATS OUTDIR [THREADS_LIST]
#   e.g. bench/liggghts/side_by_side.sh assets/bench/packing_14k_L0.5.txt 0.5 3 out/liggghts14k "1 2"
set -euo pipefail
PROGRAMS="subgrade liggghts" exec "$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/side_by_side.sh" "$@"
