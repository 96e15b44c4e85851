#!/usr/bin/env bash
# Builds the seed corpora of the fuzz targets from the shared data, into
# fuzz/corpus/<target>/ (git-ignored: the corpora are rebuilt, not kept).
# Usage: fuzz/seed.sh [DATA_DIR]   (default: $FOON_DATA, else ../shared/foon)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
data=${1:-${FOON_DATA:-$here/../../shared/foon}}
[ -f "$data/FOON.txt" ] || { echo "no FOON.txt in $data" >&2; exit 2; }
c=$here/corpus
mkdir -p "$c/foon_text" "$c/search" "$c/json_objects" "$c/lists"

# FOON text: the universal FOON cut into pieces of 6 units (libFuzzer works
# best with small inputs), and every FOON-111 subgraph (ID'd dialect, CRLF).
awk -v dir="$c/foon_text" '
  /^\/\// { n++; if (n % 6 == 0) { close(f); k++ } }
  { f = sprintf("%s/plain-%04d.txt", dir, k); print > f }
' "$data/FOON.txt"
for s in "$data"/subgraphs/FOON-111/*.txt; do
  cp "$s" "$c/foon_text/ided-$(basename "$s")"
done
# The search target gets the small pieces only.
find "$c/foon_text" -size -3k -exec cp {} "$c/search/" \;

# JSON object lists: the goal lists whole, the kitchen in lists of 4 objects.
cp "$data/goal_nodes.json" "$data/paper_goals.json" "$c/json_objects/"
awk -v dir="$c/json_objects" '
  function flush() { if (n) { k++; f = sprintf("%s/kitchen-%04d.json", dir, k); printf "[\n%s\n]\n", buf > f; close(f); buf = ""; n = 0 } }
  /^    \{/ { obj = "" }
  /^    / { line = $0; if (line ~ /^    \},?$/) sub(/,$/, "", line); obj = obj (obj == "" ? "" : "\n") line }
  /^    \}/ { buf = buf (n ? ",\n" : "") obj; n++; if (n == 4) flush() }
  END { flush() }
' "$data/kitchen.json"

# Line lists.
cp "$data/motion.txt" "$c/lists/motion.txt"
cp "$data/utensils.txt" "$c/lists/utensils.txt"
split -l 10 "$data/motion.txt" "$c/lists/motion-part-"
echo "seeded: $(ls "$c/foon_text" | wc -l) foon_text, $(ls "$c/search" | wc -l) search, $(ls "$c/json_objects" | wc -l) json_objects, $(ls "$c/lists" | wc -l) lists"
