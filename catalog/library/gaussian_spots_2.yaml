name: gaussian_spots_2
kind: library
package: sbs://noise_gaussian_spots_2.sbs
graph: gaussian_spots_2
label: Gaussian Spots 2
category: noise
doc: "Dense soft gaussian spots, brighter and darker than 50% gray."
note: >-
  The algorithm is ours (Substance's graph for it is not public). One gaussian stamp per cell of
  an 8 scale lattice with normally distributed signed amplitudes, summed on 0.5. Legacy output
  Gauss_Spots; the default scale is reconstructed [uncertain].
outputs:
  - {name: output, type: gray, doc: "The noise", aliases: [Gauss_Spots]}
params:
  - {name: scale, type: int, default: 1, min: 1, max: 32, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision: a higher value gives more, smaller features (integer, so the noise tiles)"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Moves every ingredient on a closed loop by this many turns; loops at 1, used to animate"}
versions:
  - id: legacy_package
    package: sbs://gaussian_spots_2.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Gauss_Spots: output}
    params:
      Disorder: disorder
