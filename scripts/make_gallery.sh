#!/usr/bin/env bash
# Regenerates the material gallery: for every materials/*.yaml a plane and a sphere render
# (256², maps evaluated at 256²) and a graph picture (SVG) in docs/images/gallery/, the overview
# grid docs/images/gallery/grid.png (shown by the README and the gallery page) and the page
# docs/gallery.md (per material: name, family, header text, exposed parameters, renders, links).
#   scripts/make_gallery.sh                      builds the release multimat first
#   MULTIMAT=build/x/multimat scripts/make_gallery.sh   uses that binary instead
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${MULTIMAT:-}" ]; then
  cmake --preset release >/dev/null
  cmake --build --preset release -j"$(nproc)" --target multimat
  MULTIMAT=build/release/multimat
fi
out=docs/images/gallery
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
rm -f "$out"/*.png "$out"/*.svg  # materials may have been renamed or removed

names=()
for f in materials/*.yaml; do
  n=$(basename "$f" .yaml)
  [ "$n" = split ] && continue
  names+=("$n")
  echo "gallery: $n" >&2
  for scene in plane sphere; do
    "$MULTIMAT" render -q "$f" -s 256 --render "$scene" --render-size 256 -o "$tmp/$n-$scene"
    python3 scripts/gallery_grid.py compact "$tmp/$n-$scene/render.png" "$out/${n}_$scene.png"
  done
  "$MULTIMAT" viz -q "$f" --svg --no-previews -o "$out/${n}_graph.svg"
done

grid_args=()
for n in "${names[@]}"; do grid_args+=("$n=$out/${n}_plane.png"); done
python3 scripts/gallery_grid.py grid "$tmp/grid.png" 10 96 "${grid_args[@]}"
python3 scripts/gallery_grid.py compact "$tmp/grid.png" "$out/grid.png"

python3 - "${names[@]}" >docs/gallery.md <<'EOF'
import re
import sys

names = sys.argv[1:]
families = {}
for n in names:
    families.setdefault(n.split("_")[0], []).append(n)

def info(name):
    lines = open(f"materials/{name}.yaml").read().split("\n")
    header, params, in_params = [], [], False
    for line in lines:
        if line.startswith("#"):
            header.append(line.lstrip("#").strip())
            continue
        if line.startswith("params:"):
            in_params = True
            continue
        if in_params and line.startswith("  "):
            pid, rest = line.strip().split(":", 1)
            fields = dict(re.findall(r"(\w+): (\[[^\]]*\]|\"[^\"]*\"|[^,}]+)", rest))
            params.append((pid, fields))
        elif in_params:
            in_params = False
    return " ".join(header), params

out = ["# Material gallery", "",
       f"The {len(names)} starter materials of [`materials/`](../materials/README.md), rendered at "
       "their default parameters: a plane (the tile seen head-on under a point light) and a sphere "
       "(two repeats around it, procedural sky), 256 x 256 px, maps evaluated at 256², and the "
       "graph picture of each. Regenerate everything with `scripts/make_gallery.sh`.", "",
       "![all materials, plane renders](images/gallery/grid.png)", ""]
for fam in sorted(families):
    out.append(f"- **{fam}**: " + ", ".join(f"[{n}](#{n})" for n in families[fam]))
out.append("")
for fam in sorted(families):
    out += [f"## {fam}", ""]
    for n in families[fam]:
        header, params = info(n)
        out += [f"### {n}", "", f"Family `{fam}`. {header}", ""]
        if params:
            out.append("Exposed parameters: " + "; ".join(
                f"`{pid}` ({f.get('label', pid)}, {f.get('type', '?')}, default "
                f"{f.get('default', '0')}"
                + (f", {f['min']} to {f['max']}" if "min" in f and "max" in f else "") + ")"
                for pid, f in params) + ".")
            out.append("")
        out += ["| plane | sphere |", "|---|---|",
                f"| ![{n} plane](images/gallery/{n}_plane.png) | "
                f"![{n} sphere](images/gallery/{n}_sphere.png) |", "",
                f"[graph picture](images/gallery/{n}_graph.svg) · "
                f"[CompactSBS](../materials/{n}.yaml)", ""]
print("\n".join(out).rstrip("\n"))
EOF
echo "gallery: ${#names[@]} materials; docs/gallery.md, $out/" >&2
