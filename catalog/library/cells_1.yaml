name: cells_1
kind: library
package: sbs://noise_cells_1.sbs
graph: cells_1
label: Cells 1
category: noise
doc: A walled cellular noise; bright cells separated by dark walls, Scale cells per side.
note: >-
  The algorithm is ours (Substance's exact one is not public). It matches the documented
  behaviour of the walled Cells family: one feature point per cell of a scale x scale lattice
  (inside a disc of radius 0.45 around the cell centre), value sqrt(clamp(1.6 (F2 - F1))), which
  is 0 on the walls between cells and brightest near the points. Disorder turns every point
  around its cell centre (loops at 1). The legacy package cells_1.sbs outputs Cells. The v2
  parameters (pattern, pattern size/scale, luminance random, angle, disorder speed/anisotropy,
  tile offset) are not implemented [uncertain identifiers]; the default scale is reconstructed
  [uncertain].
outputs:
  - {name: output, type: gray, doc: "The noise", aliases: [Cells]}
params:
  - {name: scale, type: int, default: 4, min: 1, max: 32, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision: the number of cells along each side"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Turns every cell's point around its cell centre by this many turns; loops at 1"}
versions:
  - id: legacy_package
    package: sbs://cells_1.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      grondag/Hard-Science-Old@1217ff8e textures/procedural/Basalt.sbs; code index file 72639237868
      (MaterialCraft sbs_adapters.rs: adapters for old and new library graphs)
    outputs: {Cells: output}
    params:
      Distance: {to: scale, scale: 2}
      Disorder: disorder
