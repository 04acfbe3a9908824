name: fractal_sum_2
kind: library
package: sbs://noise_fractal_sum_2.sbs
graph: fractal_sum_2
label: Fractal Sum 2
category: noise
doc: "A rough, detailed fractal noise around 50% gray (a preset of Fractal Sum Base)."
note: >-
  The algorithm is ours (Substance's graph for it is not public). Documented as a preset of
  Fractal Sum Base exposing only Disorder. Ours: a value-noise fractal of 9 octaves from a 2 x 2
  lattice at roughness 0.7 (the preset values are ours [uncertain]), expanded so every preset has
  the same contrast.
outputs:
  - {name: output, type: gray, doc: "The noise"}
params:
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Moves every ingredient on a closed loop by this many turns; loops at 1, used to animate"}
versions:
  - id: legacy_package
    package: sbs://fractal_sum_2.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Fractal_Sum_2: output}
    params:
      Disorder: disorder
