name: vector_warp_grayscale
kind: library
package: sbs://vector_warp_grayscale.sbs
graph: vector_warp_grayscale
label: Vector Warp (Grayscale)
category: warp
doc: "Displaces the image by the vectors of a colour vector (or normal) map."
note: >-
  From the research code: v = 2 RG - 1 (green flipped for OpenGL) moves the sample point by v |v|
  intensity in UV (so the shift grows with the square of the vector length); the docs' mention of
  red and blue is contradicted by the code. Wraps on tiled axes.
inputs:
  - {name: input, type: gray, primary: true, doc: "Image to warp; unconnected reads as transparent black"}
  - {name: vector_map, type: color, doc: "Vector map (RG = direction, 0.5 = none); unconnected: no warp"}
outputs:
  - {name: output, type: gray, doc: "The warped image"}
params:
  - {name: vector_format, type: int, enum: [dx, gl], default: dx,
     doc: "Convention of the vector map (OpenGL flips green)"}
  - {name: intensity, type: float, default: 1, min: 0, max: 1,
     doc: "Displacement per squared vector length, in UV"}
versions:
  - id: shared_package
    package: sbs://vector_warp.sbs
    source: >-
      corpus: grondag/Hard-Science-Old@1217ff8e textures/procedural/Basalt_multi.sbs;
      grondag/Hard-Science-Old@1217ff8e textures/procedural/fluid_vortex.sbs
