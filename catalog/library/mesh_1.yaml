name: mesh_1
kind: library
package: sbs://pattern_mesh_1.sbs
graph: mesh_1
label: Mesh 1
category: pattern
doc: A plain-woven wire mesh height map (wires going over and under each other), Tiling cells per side.
note: >-
  The evaluation is ours: round wires of half-width 0.3 cell along both axes of a 2 Tiling x 2
  Tiling lattice of 2 x 2 wire units (the over-under order repeats every two wires); each wire rises and falls as a cosine so that it passes over one crossing and
  under the next (checker parity), and the higher wire wins. Rotate_45_Degrees lays the
  lattice along the diagonals (still periodic). Tiling and Rotate_45_Degrees are the corpus
  identifiers; the default Tiling of 4, the wire width and profile are [uncertain].
outputs:
  - {name: output, type: gray, doc: "The mesh height"}
params:
  - {name: Tiling, type: int, default: 4, min: 1, max: 16, hard_min: 1, hard_max: 256,
     doc: "Number of 2 x 2 wire weave units along each side"}
  - {name: Rotate_45_Degrees, type: bool, default: false,
     doc: "Turns the mesh by 45 degrees (wires along the diagonals)"}
versions:
  - id: legacy_package
    package: sbs://mesh_1.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Mesh: output}
