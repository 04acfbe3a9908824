name: dirt_gradient
kind: library
package: sbs://noise_dirt_gradient.sbs
graph: dirt_gradient
label: Dirt Gradient
category: noise
doc: "Dirt whose density grows towards the bottom of the tile."
note: >-
  The algorithm is ours (Substance's graph for it is not public). A value fractal thresholded
  against a ramp that rises towards v = 0.85; the ramp is a periodic bump (cos^2) so the tile
  still wraps, where Substance's likely ramps once from top to bottom [uncertain]. Identifiers and
  defaults are reconstructed [uncertain].
outputs:
  - {name: output, type: gray, doc: "The noise"}
params:
  - {name: scale, type: int, default: 1, min: 1, max: 16, hard_min: 1, hard_max: 64,
     doc: "Grid subdivision: a higher value gives more, smaller features (integer, so the noise tiles)"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Moves every ingredient on a closed loop by this many turns; loops at 1, used to animate"}
versions:
  - id: legacy_package
    package: sbs://dirt_gradient.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Dirt_Gradient: output}
    params:
      Disorder: disorder
