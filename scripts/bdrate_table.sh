#!/usr/bin/env bash
# edmc against Draco all-intra by Bjontegaard delta rate (D1 and D2 PSNR, and METRO RMSE) on
# every shared sequence: one command, re-run whenever the codec changes.
#
#   bash scripts/bdrate_table.sh [OUTDIR]          (default out/bdrate; ~20 min on 2 cores)
#
# For each sequence, both codecs are encoded at I-frame qp 8..12 (QPS): Draco all-intra
# (`edmc encode --intra`) and edmc at its defaults (GoF 10, 150 uniform nodes, residual auto,
# mode decision; EDMC_FLAGS adds flags), each evaluated with `edmc eval --mpeg` (D1/D2 PSNR on the
# V-DMC grid, peak = the sequence box's largest side). OUTDIR/<sequence>/{draco,edmc}.csv hold
# the RD points (one row per qp: bits, bpvf, d1_psnr, d2_psnr, rmse_seq_over_diag, ...) and
# `edmc bdrate` (pchip) gives the table, printed and written to OUTDIR/bdrate.md. Negative
# BD-rate = edmc needs fewer bits than Draco at equal quality.
#
# Environment: EDMC (the binary, default build/app/edmc), DATA (default ../shared/data),
# SEQUENCES, QPS, FRAMES (per sequence, default 20; dancer and basketball have 10), EDMC_FLAGS;
# RESUME=1 keeps the points already measured in OUTDIR (after an interrupted run).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/bdrate}"
EDMC="${EDMC:-build/app/edmc}"
DATA="${DATA:-../shared/data}"
SEQUENCES="${SEQUENCES:-tvm/dancer tvm/basketball_player samba samba_tvm cesiumman}"
QPS="${QPS:-8 9 10 11 12}"
FRAMES="${FRAMES:-20}"
EDMC_FLAGS="${EDMC_FLAGS:-}"
PY=/usr/bin/python3
[ -x "$EDMC" ] || { echo "bdrate_table: $EDMC not built (bash scripts/build.sh)" >&2; exit 1; }
mkdir -p "$out"

# One RD point: encode, evaluate, append a CSV row.
point() {  # codec qp seq_dir work csv [encode flags...]
  local codec=$1 qp=$2 seq=$3 work=$4 csv=$5
  shift 5
  local edm="$work/${codec}_qp$qp.edm" json="$work/${codec}_qp$qp.json"
  if [ -z "${RESUME:-}" ] || [ ! -s "$json" ]; then
    nice -n 10 "$EDMC" encode "$seq" -o "$edm" --frames ":$FRAMES" --qp "$qp" -y -q "$@"
    nice -n 10 "$EDMC" eval "$seq" "$edm" --mpeg --json "$json" -y -q >/dev/null
  fi
  "$PY" - "$json" "$codec" "$qp" >>"$csv" <<'EOF'
import json, sys
e = json.load(open(sys.argv[1]))
print(f"{sys.argv[2]},{sys.argv[3]},{e['frames']},{e['bits']},{e['bpvf']:.6f},{e['d1_psnr']:.6f},"
      f"{e['d2_psnr']:.6f},{e['rmse_seq_over_diag']:.6e}")
EOF
}

bd() {  # anchor test quality-flag column -> "BD-rate % | BD-PSNR dB" cells ("n/a": no shared interval)
  local r
  if r=$("$EDMC" bdrate "$1" "$2" "$3" "$4" --json - 2>&1); then
    "$PY" -c '
import json, sys
r = json.loads(sys.argv[1])
rate, psnr = r["bd_rate_percent"], r["bd_psnr_db"]
print(("%+.1f %%" % rate if rate is not None else "n/a") + " | " + ("%+.2f dB" % psnr if psnr is not None else "n/a (no shared rate)"))' "$r"
  else
    echo "n/a | ${r#edmc: error: }" | tr '\n' ' '
  fi
}

interval() {  # anchor test -> the D1 PSNR interval BD-rate D1 averages over
  "$EDMC" bdrate "$1" "$2" --quality d1_psnr --json - 2>/dev/null |
    "$PY" -c 'import json,sys; r=json.load(sys.stdin); print("%.1f-%.1f" % (r["quality_lo"], r["quality_hi"]))' || echo "-"
}

header="| sequence | frames | Draco bpvf (qp ${QPS// /,}) | edmc bpvf | D1 PSNR shared (dB) | BD-rate D1 | BD-PSNR D1 | BD-rate D2 | BD-PSNR D2 | BD-rate RMSE | BD-(-20 log10 RMSE) |"
table="$header"$'\n'"|---|---|---|---|---|---|---|---|---|---|---|"
for s in $SEQUENCES; do
  work="$out/${s//\//_}"
  mkdir -p "$work"
  for codec in draco edmc; do
    echo "label,qp,frames,bits,bpvf,d1_psnr,d2_psnr,rmse_seq_over_diag" >"$work/$codec.csv"
  done
  for qp in $QPS; do
    echo "bdrate_table: $s qp $qp" >&2
    point draco "$qp" "$DATA/$s" "$work" "$work/draco.csv" --intra
    # shellcheck disable=SC2086
    point edmc "$qp" "$DATA/$s" "$work" "$work/edmc.csv" $EDMC_FLAGS
  done
  frames=$(tail -n 1 "$work/edmc.csv" | cut -d, -f3)
  range() { "$PY" -c 'import csv,sys; r=[float(x["bpvf"]) for x in csv.DictReader(open(sys.argv[1]))]; print(f"{min(r):.2f}-{max(r):.2f}")' "$1"; }
  row="| $s | $frames | $(range "$work/draco.csv") | $(range "$work/edmc.csv") | $(interval "$work/draco.csv" "$work/edmc.csv") | $(bd "$work/draco.csv" "$work/edmc.csv" --quality d1_psnr) | $(bd "$work/draco.csv" "$work/edmc.csv" --quality d2_psnr) | $(bd "$work/draco.csv" "$work/edmc.csv" --distortion rmse_seq_over_diag) |"
  table+=$'\n'"$row"
done
{
  echo "Command: \`bash scripts/bdrate_table.sh $out\` (QPS=\"$QPS\" FRAMES=$FRAMES EDMC_FLAGS=\"$EDMC_FLAGS\")"
  echo
  echo "$table"
} | tee "$out/bdrate.md"
