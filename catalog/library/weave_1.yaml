name: weave_1
kind: library
package: sbs://pattern_weave_1.sbs
graph: weave_1
label: Weave 1
category: pattern
doc: A plain-woven fabric height map, threads passing over and under each other, Tiling weave units per side.
note: >-
  The evaluation is ours: a checker of 2 Tiling x 2 Tiling cells whose stitch runs horizontally
  in one parity and vertically in the other (the over-under order repeats every two threads);
  each stitch is a pillow, ((1 - s²)(1 - l⁴))^0.5 across s and along l, inside its cell minus a
  gap of 0.12 cell. Rotate_45_Degrees lays the lattice along the diagonals (still periodic).
  The package name, the identifiers (taken from Mesh 1 / Adobe's parameter list), the default
  Tiling of 4 and the stitch profile are [uncertain]; Non Square Expansion is not implemented
  (sizes are square here).
outputs:
  - {name: output, type: gray, doc: "The weave height"}
params:
  - {name: Tiling, type: int, default: 4, min: 1, max: 16, hard_min: 1, hard_max: 256,
     doc: "Number of 2 x 2 weave units along each side"}
  - {name: Rotate_45_Degrees, type: bool, default: false,
     doc: "Turns the weave by 45 degrees (threads along the diagonals)"}
versions:
  - id: legacy_package
    package: sbs://weave_1.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Weave: output}
  - id: designer_ids
    package: sbs://pattern_weave_1.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
    params:
      rotate_45_degrees: Rotate_45_Degrees
