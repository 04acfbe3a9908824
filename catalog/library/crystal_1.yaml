name: crystal_1
kind: library
package: sbs://noise_crystal_1.sbs
graph: crystal_1
label: Crystal 1
category: noise
doc: A Worley/Voronoi-type noise with an angular (octagonal) distance metric, for angular and geometric looks.
note: >-
  The algorithm is ours (Substance's exact one is not public). As documented it is a Voronoi-type
  noise with a more angular metric: one feature point per cell of a scale x scale lattice, the
  octagonal norm max(|dx|, |dy|, (|dx| + |dy|)/sqrt 2), value 1 - F1/F2 (1 at the points, 0 on
  the cell borders). Disorder phase-shifts the points around their cell centres (loops at 1).
  The default scale is reconstructed [uncertain]; non-square expansion is not implemented.
outputs:
  - {name: output, type: gray, doc: "The noise"}
params:
  - {name: scale, type: int, default: 8, min: 1, max: 64, hard_min: 1, hard_max: 256,
     doc: "Global scale: the number of cells along each side"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Phase-shifts the feature points around their cells (in turns) for small variations"}
versions:
  - id: legacy_package
    package: sbs://crystal_1.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      grondag/Hard-Science-Old@aba48e58
      textures/procedural/scratch/PW_ConcreteWall001/PW_ConcreteWall001.sbs (format 1.1.0.15151, instance
      parameters and outputs); code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for
      old and new library graphs)
    outputs: {Crystal: output}
    params:
      Disorder: disorder
      Warp_Intensity:
        type: float
        default: 0
        ignored: "warps the legacy crystal cells; the current entry has no warp"
