name: gaussian_spots_1
kind: library
package: sbs://noise_gaussian_spots_1.sbs
graph: gaussian_spots_1
label: Gaussian Spots 1
category: noise
doc: "A few soft gaussian spots of random size and brightness on black."
note: >-
  The algorithm is ours (Substance's graph for it is not public). Half of the cells of a 4 scale
  lattice hold one gaussian stamp (radius 1.1 cells times 1 - 0.5 r, uniform brightness); overlaps
  keep the brightest. Legacy output Few_Gauss; the default scale is reconstructed [uncertain].
outputs:
  - {name: output, type: gray, doc: "The noise", aliases: [Few_Gauss]}
params:
  - {name: scale, type: int, default: 1, min: 1, max: 32, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision: a higher value gives more, smaller features (integer, so the noise tiles)"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Moves every ingredient on a closed loop by this many turns; loops at 1, used to animate"}
versions:
  - id: legacy_package
    package: sbs://gaussian_spots_1.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Few_Gauss: output}
    params:
      Disorder: disorder
