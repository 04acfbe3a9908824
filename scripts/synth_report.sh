#!/usr/bin/env bash
# Regenerates docs/synthesis_report.md and the table of docs/inverse.md:
#  1. N (default 100) unconditional generations with the embedded model and the tree search:
#     validity, NER, repair percentages, time;
#  2. the same with --no-tree-search: whole graphs sampled per valid graph, samples and time;
#  3. inverse generation for the held-out starter materials (materials/split.yaml; without it,
#     the first 10 materials, and the page says so): distance of the guided result's render to
#     the target against the mean over unconditional samples (generate --beam 0).
# Usage: scripts/synth_report.sh [BUILD_DIR]   (default build/release; N=... to change N)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build/release}
MM="$BUILD/multimat"
N=${N:-100}
INV_UNCOND=${INV_UNCOND:-5}   # unconditional samples per target
SIZE=${SIZE:-256}             # size of the written maps and renders
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
[ -x "$MM" ] || { echo "synth_report: $MM not found (build first)" >&2; exit 1; }

# The model must not have seen the inverse targets: refuse a model trained on a held-out material
# (e.g. one the build trained before materials/split.yaml existed).
MODEL="$BUILD/models/default_model.json"
[ -f "$MODEL" ] || { echo "synth_report: $MODEL not found (build the default_model target)" >&2; exit 1; }
if [ -f materials/split.yaml ]; then
  python3 - "$MODEL" <<'PY' || exit 1
import json, re, sys
text = open("materials/split.yaml").read()
m = re.search(r"^held[_-]?out\s*:\s*\n((?:\s*-\s*.*\n?)*)", text, re.M)
held = {x.strip("'\"").removesuffix(".yaml") for x in re.findall(r"-\s*([^\s#]+)", m.group(1))} if m else set()
seen = {s.split("#")[0].removesuffix(".yaml") for s in json.load(open(sys.argv[1])).get("sources", [])}
bad = sorted(held & seen)
if bad:
    sys.exit(f"synth_report: {sys.argv[1]} was trained on held-out materials {bad}; rebuild it")
PY
fi

echo "synth_report: $N generations with the tree search" >&2
"$MM" generate -q --mode text --num "$N" --seed 1 --size "$SIZE" -o "$WORK/tree" || true
echo "synth_report: $N generations without the tree search" >&2
"$MM" generate -q --mode text --num "$N" --seed 1 --size "$SIZE" --no-tree-search \
  --time-limit "${BASE_LIMIT:-20}" -o "$WORK/base" || true

# Held-out materials.
SPLIT_NOTE=""
TARGETS=()
if [ -f materials/split.yaml ]; then
  while IFS= read -r m; do [ -n "$m" ] && TARGETS+=("$m"); done < <(python3 - <<'PY'
import re
text = open("materials/split.yaml").read()
# The held-out list: items under a key containing "held" (held_out / heldout), names or files.
m = re.search(r"^held[_-]?out\s*:\s*\n((?:\s*-\s*.*\n?)*)", text, re.M)
items = re.findall(r"-\s*([^\s#]+)", m.group(1)) if m else []
for it in items[:10]:
    it = it.strip("'\"")
    print(it if it.endswith(".yaml") else it + ".yaml")
PY
)
fi
if [ ${#TARGETS[@]} -eq 0 ]; then
  SPLIT_NOTE="materials/split.yaml did not exist (or listed no held-out materials) when this page was generated: the table uses the first 10 starter materials in name order, which the embedded model may have been trained on."
  while IFS= read -r f; do TARGETS+=("$(basename "$f")"); done < <(ls materials/*.yaml | grep -v split.yaml | sort | head -10)
fi

mkdir -p "$WORK/inv"
for t in "${TARGETS[@]}"; do
  name=${t%.yaml}
  src="materials/$t"
  [ -f "$src" ] || { echo "synth_report: $src missing, skipped" >&2; continue; }
  echo "synth_report: inverse $name" >&2
  "$MM" render -q "$src" --size 512 -o "$WORK/inv/$name/target" >/dev/null || continue
  [ -f "$WORK/inv/$name/target/render.png" ] || continue
  "$MM" generate -q --mode mixed --target "$WORK/inv/$name/target/render.png" --num 1 --seed 7 \
    --size "$SIZE" -o "$WORK/inv/$name/guided" || true
  "$MM" generate -q --mode mixed --target "$WORK/inv/$name/target/render.png" --beam 0 \
    --num "$INV_UNCOND" --seed 7 --size "$SIZE" -o "$WORK/inv/$name/uncond" || true
done

python3 - "$WORK" "$N" "$SPLIT_NOTE" "$(git rev-parse --short HEAD)" <<'PY'
import json, os, sys, statistics as st
work, n, note, rev = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
def load(d):
    p = os.path.join(work, d, "summary.json")
    return json.load(open(p)) if os.path.exists(p) else []
tree, base = load("tree"), load("base")
def mean(xs): return st.mean(xs) if xs else float("nan")
def agg(rows):
    v = [r for r in rows if r["valid"]]
    return dict(n=len(rows), valid=len(v),
                ner=mean([r["ner"] for r in rows]),
                dele=mean([r["repaired_deletion_pct"] for r in rows]),
                conv=mean([r["repaired_conversion_pct"] for r in rows]),
                nodes=mean([r["nodes"] for r in v]),
                samples=mean([r["samples"] for r in rows]),
                graphs=mean([r["graphs_sampled"] for r in rows]),
                secs=mean([r["seconds"] for r in rows]),
                backtracks=mean([r["backtracks"] for r in rows]))
T, B = agg(tree), agg(base)
# Per valid graph: everything spent (valid and failed runs) divided by the valid graphs.
def per_valid(rows, key):
    v = sum(1 for r in rows if r["valid"])
    return sum(r[key] for r in rows) / v if v else float("inf")
lines = []
lines.append("# Synthesis report\n")
lines.append(f"Generated by `scripts/synth_report.sh` at commit {rev} with the embedded model "
             f"(text mode, seeds from 1, maps at 256²; the search executes at 256²; the model "
             "was checked not to contain any held-out material). "
             "Definitions in docs/synthesis.md.\n")
lines.append("## Unconditional generation\n")
lines.append("| | tree search | no tree search |")
lines.append("|---|---|---|")
lines.append(f"| runs | {T['n']} | {B['n']} |")
lines.append(f"| valid materials (execute, five PBR outputs) | {T['valid']} | {B['valid']} |")
lines.append(f"| NER (discarded / generated nodes), mean | {T['ner']:.3f} | {B['ner']:.3f} |")
lines.append(f"| nodes repaired by deletion, % | {T['dele']:.2f} | – (no repair) |")
lines.append(f"| nodes repaired by conversion, % | {T['conv']:.2f} | – (no repair) |")
lines.append(f"| backtracks per run, mean | {T['backtracks']:.2f} | – |")
lines.append(f"| nodes per valid graph, mean | {T['nodes']:.1f} | {B['nodes']:.1f} |")
lines.append(f"| whole graphs sampled per run, mean | 1 | {B['graphs']:.2f} |")
lines.append(f"| model samples per valid graph | {per_valid(tree,'samples'):.1f} | {per_valid(base,'samples'):.1f} |")
lines.append(f"| seconds per valid graph | {per_valid(tree,'seconds'):.2f} | {per_valid(base,'seconds'):.2f} |")
lines.append("")
win = T["valid"] >= B["valid"] and per_valid(tree, "samples") <= per_valid(base, "samples")
lines.append(("The tree search wins: " if win else "The tree search does **not** win here: ") +
             f"{T['valid']}/{T['n']} valid against {B['valid']}/{B['n']}, "
             f"{per_valid(tree,'samples'):.1f} against {per_valid(base,'samples'):.1f} samples per valid graph.\n")
fails = [r for r in tree if not r["valid"]]
if fails:
    lines.append("Failed tree-search runs:\n")
    for r in fails: lines.append(f"- {r['sample']}: {r['failure']}")
    lines.append("")
open("docs/synthesis_report.md", "w").write("\n".join(lines) + "\n")

# Inverse table.
rows = []
inv = os.path.join(work, "inv")
for name in sorted(os.listdir(inv)) if os.path.isdir(inv) else []:
    g = load(os.path.join("inv", name, "guided"))
    u = load(os.path.join("inv", name, "uncond"))
    gd = [r.get("distance_512") for r in g if r.get("distance_512") is not None]
    ud = [r.get("distance_512") for r in u if r.get("distance_512") is not None]
    rows.append((name, gd[0] if gd else None, mean(ud) if ud else None, min(ud) if ud else None,
                 g[0]["nodes"] if g else 0))
table = ["| target | guided (beam 3) | unconditional, mean | unconditional, best | guided nodes |",
         "|---|---|---|---|---|"]
closer = 0
for name, gd, um, ub, nodes in rows:
    f = lambda x: "failed" if x is None else f"{x:.3f}"
    if gd is not None and um is not None and gd < um: closer += 1
    table.append(f"| {name} | {f(gd)} | {f(um)} | {f(ub)} | {nodes} |")
table.append("")
table.append(f"Guided closer than the unconditional mean for {closer} of {len(rows)} targets "
             f"(commit {rev}; {os.environ.get('INV_UNCOND','5')} unconditional samples per target).")
if note: table.append("\n" + note)
doc = open("docs/inverse.md").read()
begin, end = "<!-- inverse-table -->", "<!-- /inverse-table -->"
i, j = doc.find(begin), doc.find(end)
if i >= 0 and j > i:
    doc = doc[:i + len(begin)] + "\n" + "\n".join(table) + "\n" + doc[j:]
    open("docs/inverse.md", "w").write(doc)
print("\n".join(lines))
print("\n".join(table))
PY
