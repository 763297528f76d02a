#!/usr/bin/env bash
# Round-trip stability on designs made by the operators (issue 11): 25 crossovers of exemplar pairs and 25 mutations
# of exemplars on the default body (fixed seeds, so the same 50 designs every run; a refused crossover or mutation is
# drawn again with other seeds), each regularised as the engine
# regularises its offspring, then N round trips each (default 100) with `stylevo-cli convert`, which ends with a
# table: panel and junction counts before / after, the change of trip 2 from trip 1, the drift, and the goal.
# Usage: scripts/operator-roundtrips.sh [BUILD_DIR] [ROUNDS] [OUT_DIR] [SEED_BASE]
#   (defaults: build/release 100 a temp dir 0). SEED_BASE > 0 draws another 50 designs (every seed + SEED_BASE): the
#   default 50 are the ones earlier work was measured on, so measure a change on a second set too.
set -euo pipefail
cd "$(dirname "$0")/.."
cli="${1:-build/release}/app/stylevo-cli"
rounds="${2:-100}"
out="${3:-$(mktemp -d)}"
base="${4:-0}"
[[ "$base" =~ ^[0-9]+$ ]] || { echo "operator-roundtrips: SEED_BASE must be a non-negative integer, not '$base'" >&2; exit 2; }
[ -x "$cli" ] || { echo "operator-roundtrips: no $cli (build the stylevo-cli target first)" >&2; exit 2; }
mkdir -p "$out"
exemplars=(side_seams princess_lines chest_yoke back_yoke raglan set_in_sleeves diagonal_wrap spiral_legs zip_line
  contrast_sides)
for i in $(seq 0 24); do
  a=${exemplars[$((i % 10))]}
  b=${exemplars[$(((i * 3 + 1) % 10))]}
  [ "$a" = "$b" ] && b=${exemplars[$(((i + 5) % 10))]}
  made=0
  for seed in $((base + i)) $((base + i + 100)) $((base + i + 200)) $((base + i + 300)); do
    if "$cli" crossover "assets/designs/$a.json" "assets/designs/$b.json" --seed "$seed" \
      -o "$out/crossover-$i-$a-$b.json" > "$out/crossover-$i.log" 2>&1; then
      made=1
      break
    fi
    echo "operator-roundtrips: crossover $i of $a and $b with seed $seed refused: $(tail -n 1 "$out/crossover-$i.log")" >&2
  done
  [ "$made" = 1 ] || { echo "operator-roundtrips: no crossover $i" >&2; exit 1; }
  # A mutation the operator refuses (e.g. one panel left: every side_seams mutation) is drawn again with the next
  # seeds, then from the next exemplar, so there are always 25.
  made=0
  for k in $(seq 0 9); do
    m=${exemplars[$(((i * 7 + 2 + k) % 10))]}
    for seed in $((base + i)) $((base + i + 100)) $((base + i + 200)); do
      if "$cli" mutate "assets/designs/$m.json" --seed "$seed" -o "$out/mutation-$i-$m.json" \
        > "$out/mutation-$i.log" 2>&1; then
        made=1
        break 2
      fi
      echo "operator-roundtrips: mutation $i of $m with seed $seed refused: $(tail -n 1 "$out/mutation-$i.log")" >&2
    done
  done
  [ "$made" = 1 ] || { echo "operator-roundtrips: no mutation $i" >&2; exit 1; }
done
echo "operator-roundtrips: 50 designs in $out, $rounds round trips each" >&2
"$cli" convert --roundtrips "$rounds" --every "$rounds" "$out"/crossover-*.json "$out"/mutation-*.json
