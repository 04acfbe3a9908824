name: fractal_sum_3
kind: library
package: sbs://noise_fractal_sum_3.sbs
graph: fractal_sum_3
label: Fractal Sum 3
category: noise
doc: "A smooth, large fractal noise around 50% gray (a preset of Fractal Sum Base)."
note: >-
  The algorithm is ours (Substance's graph for it is not public). Documented as a preset of
  Fractal Sum Base exposing only Disorder. Ours: a value-noise fractal of 4 octaves from a 3 x 3
  lattice at roughness 0.4 (the preset values are ours [uncertain]), expanded so every preset has
  the same contrast.
outputs:
  - {name: output, type: gray, doc: "The noise"}
params:
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Moves every ingredient on a closed loop by this many turns; loops at 1, used to animate"}
versions:
  - id: legacy_package
    package: sbs://fractal_sum_3.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Fractal_Sum_3: output}
    params:
      Disorder: disorder
