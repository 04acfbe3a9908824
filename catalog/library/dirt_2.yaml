name: dirt_2
kind: library
package: sbs://noise_dirt_2.sbs
graph: dirt_2
label: Dirt 2
category: noise
doc: "Bright speckles of random size scattered through cloudy areas. A dirt mask (white is dirt)."
note: >-
  The algorithm is ours (Substance's graph for it is not public). Small discs of random size and
  brightness on a 20 scale lattice (60% of cells) gated by a cloud mask. Documented only as a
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
    package: sbs://dirt_2.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      grondag/Hard-Science-Old@aba48e58
      textures/procedural/scratch/PW_ConcreteWall001/PW_ConcreteWall001.sbs (format 1.1.0.15151, instance
      parameters and outputs)
    outputs: {Dirt_2: output}
    params:
      Disorder: disorder
