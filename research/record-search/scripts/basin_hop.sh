#!/bin/bash
# Basin hopping for the records table: a short threshold-accepting run changes the
# combinatorics (bound_anneal, its last accepted state), minimax polishes, and the result
# replaces the best when it is strictly lower. Every value is exact (the programs evaluate with
# the branch-and-bound engine and re-check from scratch); this script only compares the printed
# decimals to decide which file to keep, and `edisc records --submit` re-evaluates the winner.
#
#   cargo build --release -p record-search
#   research/record-search/scripts/basin_hop.sh N BEST.txt SEED0 CYCLES ITERATIONS ROUNDS SLACK LEVEL [DIR]
#
# e.g. the N = 1024 record: basin_hop.sh 1024 best.txt 3100 40 20000 80 0.05 0.01
# BEST.txt is read at the start of every cycle and replaced when a cycle ends below it; each
# cycle's files and logs go to DIR (default: basin_hop_N), one line per cycle to DIR/hop.log.
# BEST.txt.value holds BEST's value; chains with different seeds and DIRs may share one BEST:
# each compares with the value at the end of its cycle, under a lock (flock).
# MINIMAX_KEYS adds options to every minimax run (e.g. MINIMAX_KEYS="--fo_iters=2500").
# RECORD_SEARCH is the binary (default: target/release/record-search).
set -euo pipefail
N=$1; BEST=$2; S=$3; C=$4; IT=$5; R=$6; SL=$7; LV=$8; DIR=${9:-basin_hop_$N}
BIN=${RECORD_SEARCH:-target/release/record-search}
mkdir -p "$DIR"
value() { grep -o ' D=[0-9.e-]* (' "$1" | head -1 | tr -d ' (' | cut -d= -f2; }
exec 9> "$BEST.lock"
flock 9
"$BIN" bound_anneal "$N" "file:$BEST" 0 1 | grep -o 'D=[0-9.e-]*' | cut -d= -f2 > "$BEST.value"
flock -u 9
for ((i = 0; i < C; i++)); do
  s=$((S + i))
  "$BIN" bound_anneal "$N" "file:$BEST" "$IT" "$s" "$DIR/anneal_$s.txt" --slack="$SL" --stages=2 \
    --reset=0 --step0=0.05 --step1=0.05 --aimed=0.95 --worst=0.8 --band=0.01 --threads=1 \
    > "$DIR/anneal_$s.log" 2> /dev/null
  "$BIN" minimax "$N" "file:$DIR/anneal_$s.txt.last" "$R" "$DIR/polish_$s.txt" --level="$LV" \
    --one_sided=1 --threads=1 ${MINIMAX_KEYS:-} > "$DIR/polish_$s.log" 2> "$DIR/polish_$s.err"
  new=$(value "$DIR/polish_$s.log")
  flock 9
  old=$(cat "$BEST.value")
  echo "seed $s polished $new, best $old" >> "$DIR/hop.log"
  if python3 -c "import sys; sys.exit(0 if float('$new') < float('$old') else 1)"; then
    cp "$DIR/polish_$s.txt" "$BEST.tmp" && mv "$BEST.tmp" "$BEST"
    echo "$new" > "$BEST.value"
    echo "  kept $new" >> "$DIR/hop.log"
  fi
  flock -u 9
done
