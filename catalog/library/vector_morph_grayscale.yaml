name: vector_morph_grayscale
kind: library
package: sbs://vector_morph_grayscale.sbs
graph: vector_morph_grayscale
label: Vector Morph (Grayscale)
category: warp
doc: "Makes the image flow along a vector field (advected warp)."
note: >-
  From the research code: the sample point is advected in 16 steps of (RG - 0.5) amount / 16
  through the vector field (re-read at every step, bilinear, wrapping), then the input is sampled
  there.
inputs:
  - {name: input, type: gray, primary: true, doc: "Image to morph; unconnected reads as transparent black"}
  - {name: vector_field, type: color, doc: "Vector field (RG, 0.5 = still); unconnected: no morph"}
outputs:
  - {name: output, type: gray, doc: "The morphed image"}
params:
  - {name: amount, type: float, default: 1, min: 0, max: 1,
     doc: "Total advection length in UV per unit of field"}
versions:
  - id: shared_package
    package: sbs://vector_morph.sbs
    source: "corpus: i-yam-jeremy/sd-l-system@18d89068 L-System.sbs"
