name: dirt_1
kind: library
package: sbs://noise_dirt_1.sbs
graph: dirt_1
label: Dirt 1
category: noise
doc: "Fine grain gathered in soft patches. A dirt mask (white is dirt)."
note: >-
  The algorithm is ours (Substance's graph for it is not public). A grain fractal (lattice 32
  scale) masked by a soft threshold of a low-frequency gradient fractal. Documented only as a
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
    package: sbs://dirt_1.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Dirt: output}
    params:
      Disorder: disorder
