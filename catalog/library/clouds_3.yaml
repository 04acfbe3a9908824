name: clouds_3
kind: library
package: sbs://noise_clouds_3.sbs
graph: clouds_3
label: Clouds 3
category: noise
doc: "Billowy clouds: soft rounded puffs with fine detail, around 50% gray."
note: >-
  The algorithm is ours (Substance's graph for it is not public). A gradient-noise fractal of
  folded octaves (|g|, 8 octaves from a 2 scale lattice, roughness 0.55), inverted so the billows
  are bright, expanded around 0.5. The default scale is reconstructed [uncertain].
outputs:
  - {name: output, type: gray, doc: "The noise"}
params:
  - {name: scale, type: int, default: 1, min: 1, max: 32, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision: a higher value gives more, smaller features (integer, so the noise tiles)"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Moves every ingredient on a closed loop by this many turns; loops at 1, used to animate"}
versions:
  - id: legacy_package
    package: sbs://clouds_3.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      grondag/Hard-Science-Old@aba48e58
      textures/procedural/scratch/PW_ConcreteWall001/PW_ConcreteWall001.sbs (format 1.1.0.15151, instance
      parameters and outputs)
    outputs: {Clouds_3: output}
    params:
      Disorder: disorder
