name: bnw_spots_2
kind: library
package: sbs://bnw_spots_2.sbs
graph: bnw_spots_2
label: BnW Spots 2
category: noise
doc: "Rounded black and white spots with soft edges, for masks and splotchy breakup."
note: >-
  The algorithm is ours (Substance's graph for it is not public). A gradient-noise fractal (5
  octaves from a 4 scale lattice, roughness 0.45) cut by a soft threshold at its mean, so about
  half the area is white. Legacy package bnw_spots_2.sbs, output BnW_Spots_2; the default scale is
  reconstructed [uncertain].
outputs:
  - {name: BnW_Spots_2, type: gray, doc: "The noise", aliases: [output]}
params:
  - {name: scale, type: int, default: 1, min: 1, max: 32, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision: a higher value gives more, smaller features (integer, so the noise tiles)"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Moves every ingredient on a closed loop by this many turns; loops at 1, used to animate"}
versions:
  - id: noise_package
    package: sbs://noise_bnw_spots_2.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
    outputs: {output: BnW_Spots_2}
  - id: legacy_disorder
    package: sbs://bnw_spots_2.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library graphs)
    params:
      Disorder: disorder
