name: mesh_2
kind: library
package: sbs://pattern_mesh_2.sbs
graph: mesh_2
label: Mesh 2
category: pattern
doc: A perforated plate height map, one rounded square hole per cell with bevelled rims.
note: >-
  The evaluation is ours: every cell of a Tiling x Tiling lattice has a rounded square hole
  (half-size 0.32 cell, corner radius 0.12) at 0; the plate is 1 with a smooth bevel 0.08 cell
  wide along the rim. Parameters are those of Mesh 1; the look of Substance's Mesh 2, its
  package name and its identifiers are [uncertain].
outputs:
  - {name: output, type: gray, doc: "The plate height"}
params:
  - {name: Tiling, type: int, default: 4, min: 1, max: 16, hard_min: 1, hard_max: 256,
     doc: "Number of holes along each side"}
  - {name: Rotate_45_Degrees, type: bool, default: false,
     doc: "Turns the grid of holes by 45 degrees"}
versions:
  - id: legacy_package
    package: sbs://mesh_2.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Mesh_2: output}
