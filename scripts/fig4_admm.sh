#!/usr/bin/env bash
# The paper's Fig. 4 on our data (docs/studio.md, "Optimised key nodes"): one tvm/dancer frame
# with 150, 70 and 50 ADMM key nodes (GoF 10, one GoF: --no-mode-decision), as headless studio pictures of the decoded view
# with the nodes coloured by their removal cost, and the count of nodes on head/torso against
# limbs (scripts/node_split.py; uniform nodes at the same counts for comparison).
#   bash scripts/fig4_admm.sh [DATA_DIR] [FRAME]
# Writes docs/images/fig4_admm_{150,70,50}.png and prints the counts; the CSVs go to out/fig4/.
set -euo pipefail
cd "$(dirname "$0")/.."
data=${1:-../shared/data/tvm/dancer}
frame=${2:-5}  # the GoF's key frame (the middle one): the frame the nodes were fitted to
studio=build/app/studio/edmc-studio
mkdir -p out/fig4 docs/images
obj=$(ls "$data"/*.obj | sort -V | sed -n "$((frame + 1))p")
csvs=()
for layout in admm uniform; do
  for n in 150 70 50; do
    csv=out/fig4/${layout}_${n}.csv
    shot=()
    [ "$layout" = admm ] && shot=(--screenshot "docs/images/fig4_admm_${n}.png" --view decoded)
    "$studio" "$data" --headless --encode --gof 10 --qp 10 --no-mode-decision --node-layout "$layout" --nodes "$n" \
      --frame "$frame" --size 2000x1125 "${shot[@]}" --nodes-csv "$csv" 2>/dev/null
    csvs+=("$csv")
    # A 192-colour palette keeps each picture near 55 kB instead of 360 kB (ffmpeg is installed by setup.sh).
    if [ "$layout" = admm ] && command -v ffmpeg >/dev/null; then
      ffmpeg -loglevel error -y -i "docs/images/fig4_admm_${n}.png" \
        -vf "split[a][b];[a]palettegen=max_colors=192:stats_mode=full[p];[b][p]paletteuse=dither=none" out/fig4/small.png
      mv out/fig4/small.png "docs/images/fig4_admm_${n}.png"
    fi
  done
done
python3 scripts/node_split.py "${csvs[0]}" "$obj" "${csvs[@]:1}"
