name: dirt_4
kind: library
package: sbs://noise_dirt_4.sbs
graph: dirt_4
label: Dirt 4
category: noise
doc: "Grainy clumps of dirt. A dirt mask (white is dirt)."
note: >-
  The algorithm is ours (Substance's graph for it is not public). Rounded blobs around Worley
  points (6 scale lattice) with random strength, warped and broken up by grain. Documented only as
  a grainy dirt noise with the common noise parameters; identifiers and defaults are reconstructed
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
    package: sbs://dirt_4.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Dirt_4: output}
    params:
      Disorder: disorder
