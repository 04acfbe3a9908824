name: crystal_2
kind: library
package: sbs://noise_crystal_2.sbs
graph: crystal_2
label: Crystal 2
category: noise
doc: "Angular, crease-like streaks for cloth and marble."
note: >-
  Follows the known structure of the node: half-bell patterns with signed random amplitudes on
  0.5, elongated 1:4 and turned within 0.07 turn of horizontal, at three depths (our lattices 8,
  16 and 32 scale) weighted by roughness 0.18. Stamp sizes and jitter are ours.
outputs:
  - {name: output, type: gray, doc: "The noise"}
params:
  - {name: scale, type: int, default: 1, min: 1, max: 16, hard_min: 1, hard_max: 64,
     doc: "Grid subdivision: a higher value gives more, smaller features (integer, so the noise tiles)"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Moves every ingredient on a closed loop by this many turns; loops at 1, used to animate"}
versions:
  - id: legacy_package
    package: sbs://crystal_2.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Crystal_2: output}
    params:
      Disorder: disorder
