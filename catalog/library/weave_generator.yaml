name: weave_generator
kind: library
package: sbs://weave_generator.sbs
graph: weave_generator
label: Weave Generator
category: pattern
doc: A basket weave height map of Tile X x Tile Y blocks of parallel stitches, alternating direction, with stitch count, shape and gaps.
note: >-
  The evaluation is ours, on Adobe's parameter list: a checker of tile_x x tile_y blocks, the
  stitches horizontal in one parity and vertical in the other, weave stitches stacked in each
  block; a stitch is a pillow ((1 - s²)(1 - l⁴))^e across s and along l inside its slot minus
  the gap fraction (gap x along X, y along Y), with e = 1 - 0.85 shape (0 rounded, 1 flat
  topped). The identifiers, package name, defaults and the profile are [uncertain]; Non Square
  Expansion is not implemented.
outputs:
  - {name: output, type: gray, doc: "The weave height"}
params:
  - {name: tile_x, type: int, default: 4, min: 1, max: 20, hard_min: 1, hard_max: 256,
     doc: "Number of blocks along X"}
  - {name: tile_y, type: int, default: 4, min: 1, max: 20, hard_min: 1, hard_max: 256,
     doc: "Number of blocks along Y"}
  - {name: shape, type: float, default: 0.5, min: 0, max: 1,
     doc: "Height profile of a stitch: 0 rounded, 1 flat-topped"}
  - {name: weave, type: int, default: 3, min: 1, max: 10, hard_min: 1, hard_max: 64,
     doc: "Number of parallel stitches per block"}
  - {name: gap, type: float2, default: [0.1, 0.1], min: 0, max: 1,
     doc: "Empty part of each stitch slot along X and Y (fractions)"}
versions:
  - id: designer_ids
    package: sbs://weave_generator.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids); code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library
      graphs)
    outputs: {Height: output}
  - id: pattern_package
    package: sbs://pattern_weave_generator.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
    outputs: {Height: output}
