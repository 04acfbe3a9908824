name: grunge_map_007
kind: library
package: sbs://noise_grunge_map_007.sbs
graph: grunge_map_007
label: Grunge Map 007
category: noise
doc: "Ring stains like dried drops."
note: >-
  The algorithm is ours (Substance's graph for it is not public). Overlapping crescents (rings) of
  random size and angle on a 5 x 5 lattice, slightly warped, over a dim fractal. It is seeded;
  there is no Disorder. Balance, Contrast and Invert act as y = clamp(0.5 + k (x - 0.5 + balance -
  0.5)) with k = 1 / (1 - 0.95 contrast), then 1 - y when inverted; identifiers and defaults are
  reconstructed from the documentation and corpus [uncertain].
outputs:
  - {name: output, type: gray, doc: "The noise"}
params:
  - {name: balance, type: float, default: 0.5, min: 0, max: 1,
     doc: "Brightness shift: above 0.5 brightens the map, below darkens it"}
  - {name: contrast, type: float, default: 0, min: 0, max: 1,
     doc: "Steepens the map around middle gray; 1 is nearly a black-and-white cut"}
  - {name: invert, type: bool, default: false,
     doc: "Inverts the result (after Balance and Contrast)"}
versions:
  - id: legacy_package
    package: sbs://grunge_map_007.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
