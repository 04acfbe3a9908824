name: grunge_map_006
kind: library
package: sbs://noise_grunge_map_006.sbs
graph: grunge_map_006
label: Grunge Map 006
category: noise
doc: "Corrosion: ridged relief pitted with dark holes."
note: >-
  The algorithm is ours (Substance's graph for it is not public). A ridged gradient fractal minus
  scattered paraboloid pits. It is seeded; there is no Disorder. Balance, Contrast and Invert act
  as y = clamp(0.5 + k (x - 0.5 + balance - 0.5)) with k = 1 / (1 - 0.95 contrast), then 1 - y
  when inverted; identifiers and defaults are reconstructed from the documentation and corpus
  [uncertain].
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
    package: sbs://grunge_map_006.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
