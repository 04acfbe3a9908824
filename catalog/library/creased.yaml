name: creased
kind: library
package: sbs://creased.sbs
graph: creased
label: Creased
category: noise
doc: "Crumpled, creased relief: sharp bright folds between smooth slopes, for paper and cloth."
note: >-
  The algorithm is ours (Substance's graph for it is not public). A ridged gradient-noise fractal
  (1 - |g| per octave, 6 octaves from a 2 scale lattice, roughness 0.55) under a soft domain warp,
  squared. Legacy package creased.sbs, output Creased; its parameters are not documented, scale
  and disorder are ours [uncertain].
outputs:
  - {name: Creased, type: gray, doc: "The noise", aliases: [output]}
params:
  - {name: scale, type: int, default: 1, min: 1, max: 32, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision: a higher value gives more, smaller features (integer, so the noise tiles)"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Moves every ingredient on a closed loop by this many turns; loops at 1, used to animate"}
versions:
  - id: noise_package
    package: sbs://noise_creased.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {output: Creased}
  - id: legacy_disorder
    package: sbs://creased.sbs
    source: >-
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library
      graphs); grondag/Hard-Science-Old@1217ff8e textures/procedural/stone.sbs (1.1.0.15151)
    params:
      Disorder: disorder
