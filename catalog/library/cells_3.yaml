name: cells_3
kind: library
package: sbs://cells_3.sbs
graph: cells_3
label: Cells 3
category: noise
doc: "Cells with thin dark walls whose softness changes from cell to cell."
note: >-
  The algorithm is ours (Substance's graph for it is not public). Worley cells on a scale x scale
  lattice; each cell ramps from black on its walls to white over (F2 - F1) divided by a per-cell
  softness drawn in [0.05, 0.6] cells, narrowed by Hardness, under a square root. The documented
  pattern size / scale / angle parameters are not implemented; the identifiers hardness and invert
  and all defaults are reconstructed [uncertain]. Legacy package cells_3.sbs, output Cells_3.
outputs:
  - {name: Cells_3, type: gray, doc: "The noise", aliases: [output]}
params:
  - {name: scale, type: int, default: 4, min: 1, max: 32, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision: a higher value gives more, smaller features (integer, so the noise tiles)"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Turns every cell's point around its cell centre by this many turns; loops at 1"}
  - {name: hardness, type: float, default: 0.5, min: 0, max: 1,
     doc: "Sharper, thinner walls towards 1"}
  - {name: invert, type: bool, default: false,
     doc: "Dark cells and bright walls instead"}
versions:
  - id: noise_package
    package: sbs://noise_cells_3.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
    outputs: {output: Cells_3}
  - id: legacy_distance
    package: sbs://cells_3.sbs
    source: >-
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library
      graphs); grondag/Hard-Science-Old@1217ff8e textures/procedural/Basalt.sbs
    params:
      Distance: {to: scale, scale: 2}
      Disorder: disorder
