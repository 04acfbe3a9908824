name: mosaic_grayscale
kind: library
package: sbs://mosaic_grayscale.sbs
graph: mosaic_grayscale
label: Mosaic (Grayscale)
category: warp
doc: "Facets an image by warping it repeatedly up the slopes of an effect map."
note: >-
  Ours from the docs (a multi-pass Warp): the sample point climbs the Effect map's central-
  difference gradient (UV units) in Samples steps of 0.2 Intensity / Samples, re-reading the
  gradient each step, so slopes flow to their crests and break into flat facets. The step scale is
  ours [uncertain].
inputs:
  - {name: Source, type: gray, primary: true, doc: "Image to facet; unconnected reads as transparent black"}
  - {name: Effect, type: gray, doc: "Warp driver (a smooth gradient or height map; may be the same as Source); unconnected: no effect"}
outputs:
  - {name: Mosaic, type: gray, doc: "The faceted image"}
params:
  - {name: Samples, type: int, default: 8, min: 0, max: 16, hard_min: 0, hard_max: 64,
     doc: "Number of warp passes (quality); 0 passes the image through"}
  - {name: Intensity, type: float, default: 0.5, min: 0, max: 1,
     doc: "Strength of the effect (total travel)"}
versions:
  - id: shared_package
    package: sbs://mosaic.sbs
    source: >-
      grondag/Hard-Science-Old@aba48e58
      textures/procedural/scratch/PW_ConcreteWall001/PW_ConcreteWall001.sbs (format 1.1.0.15151, instance
      parameters and outputs)
