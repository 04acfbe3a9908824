name: grunge_map_001
kind: library
package: sbs://grunge_map_001.sbs
graph: grunge_map_001
label: Grunge Map 001
category: noise
doc: "Mottled grime: clouds darkened by clumps of speckles."
note: >-
  The algorithm is ours (Substance's graph for it is not public). A gradient fractal (7 octaves)
  darkened by scattered discs of random size. It is seeded; there is no Disorder. Balance,
  Contrast and Invert act as y = clamp(0.5 + k (x - 0.5 + balance - 0.5)) with k = 1 / (1 - 0.95
  contrast), then 1 - y when inverted; identifiers and defaults are reconstructed from the
  documentation and corpus [uncertain].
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
  - id: noise_package
    package: sbs://noise_grunge_map_001.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      leegoonz/MaterialX_batchInstall@3acb02e4 sdmatxplugin/data/samples/Floor/Floor.sbs
