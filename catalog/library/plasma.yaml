name: plasma
kind: library
package: sbs://plasma.sbs
graph: plasma
label: Plasma
category: noise
doc: "Bright plasma-like noise crossed by long dark valleys."
note: >-
  The algorithm is ours (Substance's graph for it is not public). Turbulence of a gradient-noise
  fractal (|g|, 6 octaves from a Distance x Distance lattice, roughness 0.5), under a square root:
  the valleys are where the noise crosses zero. Legacy package plasma.sbs (parameter Distance,
  output Plasma); the newer node calls it Scale. The disorder parameter and the defaults are
  reconstructed [uncertain].
outputs:
  - {name: Plasma, type: gray, doc: "The noise", aliases: [output]}
params:
  - {name: Distance, type: int, default: 8, min: 1, max: 128, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision: a higher value gives more, thinner valleys"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Moves every ingredient on a closed loop by this many turns; loops at 1, used to animate"}
versions:
  - id: noise_package
    package: sbs://noise_plasma.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
    outputs: {output: Plasma}
    params:
      scale: Distance
  - id: legacy_disorder
    package: sbs://plasma.sbs
    source: >-
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library graphs)
    params:
      Disorder: disorder
