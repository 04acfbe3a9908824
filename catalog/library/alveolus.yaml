name: alveolus
kind: library
package: sbs://pattern_alveolus.sbs
graph: alveolus
label: Alveolus
category: pattern
doc: A honeycomb of round domed cells separated by dark walls, like a hive or alveolar tissue.
note: >-
  The evaluation is ours: cell centres on a hexagonal lattice of Tiling columns and an even
  number of rows (the even count nearest Tiling / (sqrt3 / 2), rows spaced by sqrt3 / 2 and every other row
  moved by half a cell, so the pattern tiles); each pixel takes the exact distance to the wall
  between its two nearest centres; walls of half width 0.12 x Interstice_Width cell are black and
  each cell rises from its wall to its centre as a quarter-circle dome. Tiling and
  Interstice_Width are corpus identifiers; the defaults, the wall scale and the dome profile are
  [uncertain].
outputs:
  - {name: output, type: gray, doc: "The cells (height-like)"}
params:
  - {name: Tiling, type: int, default: 8, min: 1, max: 32, hard_min: 1, hard_max: 256,
     doc: "Number of cells along X"}
  - {name: Interstice_Width, type: float, default: 0.5, min: 0, max: 1,
     doc: "Width of the dark walls between cells"}
versions:
  - id: legacy_package
    package: sbs://alveolus.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Alveolus: output}
