name: liquid
kind: library
package: sbs://noise_liquid.sbs
graph: liquid
label: Liquid
category: noise
doc: "Rippling liquid-like contour bands."
note: >-
  The algorithm is ours (Substance's graph for it is not public). A cosine of a warped value-noise
  fractal (3 bands over its spread): smooth concentric contours. The parameters are reconstructed
  [uncertain].
outputs:
  - {name: output, type: gray, doc: "The noise"}
params:
  - {name: scale, type: int, default: 1, min: 1, max: 32, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision: a higher value gives more, smaller features (integer, so the noise tiles)"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Moves every ingredient on a closed loop by this many turns; loops at 1, used to animate"}
versions:
  - id: legacy_package
    package: sbs://liquid.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library graphs)
    outputs: {Liquid_Thing: output}
    params:
      Disorder: disorder
