name: cells_2
kind: library
package: sbs://noise_cells_2.sbs
graph: cells_2
label: Cells 2
category: noise
doc: "A black-and-white cell mask: white cells separated by black walls of a set width."
note: >-
  The algorithm is ours (Substance's graph for it is not public). One feature point per cell of a
  scale x scale lattice (Worley); a pixel is wall when its distance to the bisector of its two
  nearest points, about (F2 - F1) / 2, is below half the Edge width (in cells, so independent of
  the resolution), antialiased over one pixel. The identifiers edge_width and invert and all
  defaults are reconstructed from the documentation [uncertain].
outputs:
  - {name: output, type: gray, doc: "The noise"}
params:
  - {name: scale, type: int, default: 4, min: 1, max: 32, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision: a higher value gives more, smaller features (integer, so the noise tiles)"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Turns every cell's point around its cell centre by this many turns; loops at 1"}
  - {name: edge_width, type: float, default: 0.1, min: 0, max: 1,
     doc: "Width of the walls, as a fraction of a cell"}
  - {name: invert, type: bool, default: false,
     doc: "Black cells and white walls instead"}
versions:
  - id: legacy_package
    package: sbs://cells_2.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library graphs)
    outputs: {Cells_2: output}
    params:
      Distance: {to: scale, scale: 2}
      Disorder: disorder
