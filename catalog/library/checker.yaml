name: checker
kind: library
package: sbs://pattern_checker_1.sbs
graph: checker_1
label: Checker 1
category: pattern
doc: A plain black-and-white checkerboard; Tiling is the number of 2 x 2 black/white pairs per side.
note: >-
  The formula is ours, written from the documented behaviour: a checkerboard of 2 x Tiling
  squares per side, top-left square black, box-filtered over one pixel (exact on pixel-aligned
  edges). Whether Tiling counts squares or 2 x 2 pairs, the default, and the corner colour are
  [uncertain]; the Rotate 45 degrees switch of newer versions is not implemented (its identifier
  is unknown).
outputs:
  - {name: output, type: gray, doc: "The checkerboard"}
params:
  - {name: Tiling, type: int, default: 4, min: 1, max: 16, hard_min: 1, hard_max: 256,
     doc: "Number of 2 x 2 black/white pairs along each side"}
versions:
  - id: legacy_package
    package: sbs://checker_1.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Checker: output}
