name: dirt_3
kind: library
package: sbs://noise_dirt_3.sbs
graph: dirt_3
label: Dirt 3
category: noise
doc: "Stains with bright rims and faint centres, over faint grain. A dirt mask (white is dirt)."
note: >-
  The algorithm is ours (Substance's graph for it is not public). Paraboloid stamps (4 scale
  lattice) mapped to a rim profile, with warped outlines, plus faint grain. Documented only as a
  grainy dirt noise with the common noise parameters; identifiers and defaults are reconstructed
  [uncertain].
outputs:
  - {name: output, type: gray, doc: "The noise"}
params:
  - {name: scale, type: int, default: 1, min: 1, max: 16, hard_min: 1, hard_max: 64,
     doc: "Grid subdivision: a higher value gives more, smaller features (integer, so the noise tiles)"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Moves every ingredient on a closed loop by this many turns; loops at 1, used to animate"}
versions:
  - id: legacy_package
    package: sbs://dirt_3.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Dirt_3: output}
    params:
      Disorder: disorder
  - id: legacy_film_dust
    package: sbs://dirt_3.sbs
    source: >-
      grondag/Hard-Science-Old@aba48e58
      textures/procedural/scratch/PW_ConcreteWall001/PW_ConcreteWall001.sbs (format 1.1.0.15151, instance
      parameters and outputs)
    outputs: {Film_Dust: output}
    params:
      Disorder: disorder
