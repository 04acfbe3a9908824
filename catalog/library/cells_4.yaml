name: cells_4
kind: library
package: sbs://noise_cells_4.sbs
graph: cells_4
label: Cells 4
category: noise
doc: "Flat Voronoi cells, each filled with its own random gray."
note: >-
  The algorithm is ours (Substance's graph for it is not public). One feature point per cell of a
  scale x scale lattice; every pixel takes the uniform random gray of its nearest point. The
  documented colour modes (pseudo-random from a seed, sampled from an optional gray Input) are not
  implemented; the default scale is reconstructed [uncertain].
outputs:
  - {name: output, type: gray, doc: "The noise"}
params:
  - {name: scale, type: int, default: 8, min: 1, max: 256, hard_min: 1, hard_max: 1024,
     doc: "Grid subdivision: a higher value gives more, smaller features (integer, so the noise tiles)"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Turns every cell's point around its cell centre by this many turns; loops at 1"}
versions:
  - id: legacy_package
    package: sbs://cells_4.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library graphs)
    outputs: {Cells_4: output}
    params:
      Distance: {to: scale, scale: 2}
      Disorder: disorder
