name: white_noise
kind: library
package: sbs://noise_white_noise.sbs
graph: white_noise
label: White Noise
category: noise
doc: An independent uniform random value per pixel (changes with the resolution by nature).
note: >-
  The algorithm is ours (Substance's exact one is not public): a counter-based hash of the pixel
  coordinates and the seed, uniform in [0, 1). It tiles trivially. Older files use
  sbs://white_noise.sbs with output White_Noise; the histogram-shape options of newer versions are
  not implemented [uncertain identifiers].
outputs:
  - {name: output, type: gray, doc: "The noise", aliases: [White_Noise]}
versions:
  - id: legacy_package
    package: sbs://white_noise.sbs
    source: >-
      grondag/Hard-Science-Old@1217ff8e textures/procedural/Basalt_multi.sbs;
      mit-gfx/diffmat-legacy@6868c064 diffmat/sbs/japanese_temple_parquet.sbs (dependency)
    outputs: {White_Noise: output}
