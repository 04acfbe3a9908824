#!/usr/bin/env bash
# The development set of real photographs for inverse generation (docs/inverse.md), built from
# Debian's openarena-081-textures package (GPL-2+; the licence is kept with the cache). Nothing
# of it is committed: the set lives in a cache folder.
#   scripts/photos.sh [CACHE_DIR]   (default: $MM_PHOTOS, else ~/.cache/multimat/photos)
# Writes CACHE_DIR/set/<name>.png (512 x 512, tiled from the texture where it is smaller),
# CACHE_DIR/set/<name>_crop_a.png and _crop_b.png (two disjoint corners, 45% a side, of the
# original texture, for the calibration of the texture distance), CACHE_DIR/set/index.tsv (name, family,
# source path, original size) and CACHE_DIR/copyright (the package's licence).
set -euo pipefail
cache="${1:-${MM_PHOTOS:-$HOME/.cache/multimat/photos}}"
mkdir -p "$cache"
deb=$(ls "$cache"/openarena-081-textures_*.deb 2>/dev/null | head -1 || true)
if [[ -z "$deb" ]]; then
  (cd "$cache" && apt-get download openarena-081-textures)
  deb=$(ls "$cache"/openarena-081-textures_*.deb | head -1)
fi
if [[ ! -d "$cache/pk" ]]; then
  rm -rf "$cache/x"
  dpkg-deb -x "$deb" "$cache/x"
  mkdir -p "$cache/pk"
  /usr/bin/python3 -c 'import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])' \
    "$cache/x/usr/share/games/openarena/baseoa/pak4-textures.pk3" "$cache/pk"
  cp "$cache/x/usr/share/doc/openarena-081-textures/copyright" "$cache/copyright"
fi
# Photographic textures of 24 materials (chosen by looking at the package's textures: no
# decals, symbols, skies or lights).
/usr/bin/python3 - "$cache" <<'PY'
import os, sys
from PIL import Image
cache = sys.argv[1]
SET = [
    ("brick_pink", "brick", "textures/gothic_floor/q1metal7_97.jpg"),
    ("brick_brown", "brick", "textures/gothic_wall/proto_brik.jpg"),
    ("brick_grey", "brick", "textures/oquartz/gray_brick.jpg"),
    ("stone_blocks", "stone", "textures/cosmo_block/ancient_bricks2.jpg"),
    ("stone_floor", "stone", "textures/e7/e7brickfloor01.jpg"),
    ("cobbles", "stone", "textures/oquartz/rock.jpg"),
    ("stone_tiles", "tiles", "textures/proto2/xfloor02.jpg"),
    ("scratched_tiles", "tiles", "textures/clown/scratch_tile.jpg"),
    ("rock_grey", "rock", "textures/stone/pjrock1.jpg"),
    ("rock_pale", "rock", "textures/stone/pjrock21.jpg"),
    ("roots_moss", "ground", "textures/acc_dm5/roots_moss.jpg"),
    ("marble_green", "marble", "textures/proto2/xfloor01.jpg"),
    ("granite_red", "marble", "textures/skin/skin6thrust.jpg"),
    ("wood_panels", "wood", "textures/e7/e7panelwood.jpg"),
    ("wood_dark", "wood", "textures/gothic_trim/wood2.jpg"),
    ("metal_plate", "metal", "textures/base_floor/clang_floor.jpg"),
    ("rusty_blocks", "metal", "textures/gothic_floor/blocks17floor3.jpg"),
    ("metal_mesh", "metal", "textures/mc-oa-dm02/hfloor3_grey_lite.jpg"),
    ("concrete", "concrete", "textures/cmp1-dm8/e8crete03.jpg"),
    ("mud_cracked", "ground", "textures/acc_dm5/mud02.jpg"),
    ("dirt", "ground", "textures/organics/dirt.tga"),
    ("grass", "grass", "textures/czest3ctf/grass_lush.tga"),
    ("sand", "sand", "textures/cosmo_floor/sand01.jpg"),
    ("roof_slate", "tiles", "textures/gothic_wall/slateroofc.jpg"),
]
out = os.path.join(cache, "set")
os.makedirs(out, exist_ok=True)
rows = []
for name, family, rel in SET:
    im = Image.open(os.path.join(cache, "pk", rel)).convert("RGB")
    w, h = im.size
    s = min(w, h)
    im = im.crop(((w - s) // 2, (h - s) // 2, (w - s) // 2 + s, (h - s) // 2 + s))
    if s >= 512:
        big = im.resize((512, 512), Image.LANCZOS) if s > 512 else im
    else:
        big = Image.new("RGB", (512, 512))
        for y in range(0, 512, s):
            for x in range(0, 512, s):
                big.paste(im, (x, y))
    big.save(os.path.join(out, name + ".png"))

    part = s * 45 // 100
    im.crop((0, 0, part, part)).save(os.path.join(out, name + "_crop_a.png"))
    im.crop((s - part, s - part, s, s)).save(os.path.join(out, name + "_crop_b.png"))
    rows.append(f"{name}\t{family}\t{rel}\t{s}")
with open(os.path.join(out, "index.tsv"), "w") as f:
    f.write("name\tfamily\tsource\tsize\n" + "\n".join(rows) + "\n")
print(f"photos: {len(rows)} textures in {out}")
PY
