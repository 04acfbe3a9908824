name: weave_2
kind: library
package: sbs://pattern_weave_2.sbs
graph: weave_2
label: Weave 2
category: pattern
doc: A hopsack weave height map (pairs of threads over and under) whose stitches Disorder shifts and flattens at random, up to a noise.
note: >-
  The evaluation is ours: a checker of 2 Tiling x 2 Tiling blocks of two parallel stitches,
  horizontal in one parity and vertical in the other; each stitch is a flattened pillow
  (exponent 0.35) in its slot minus gaps of 0.06 along and 0.18 across. Disorder / 100 lowers
  each stitch by up to that fraction and shifts it along its length by up to half that, with
  per-stitch random draws from the node's seed. Rotate_45_Degrees lays the lattice along the
  diagonals. The package name, identifiers, the hopsack layout, the default Tiling of 4 and
  Disorder of 0 are [uncertain]; Non Square Expansion is not implemented.
outputs:
  - {name: output, type: gray, doc: "The weave height"}
params:
  - {name: Tiling, type: int, default: 4, min: 1, max: 16, hard_min: 1, hard_max: 256,
     doc: "Number of 2 x 2 weave units along each side"}
  - {name: Disorder, type: float, default: 0, min: 0, max: 100,
     doc: "Random shift and flattening of each stitch, in percent"}
  - {name: Rotate_45_Degrees, type: bool, default: false,
     doc: "Turns the weave by 45 degrees (threads along the diagonals)"}
versions:
  - id: legacy_package
    package: sbs://weave_2.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Weave_2: output}
  - id: designer_ids
    package: sbs://pattern_weave_2.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids); code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library
      graphs)
    params:
      rotate_45_degrees: Rotate_45_Degrees
