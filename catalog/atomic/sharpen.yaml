name: sharpen
kind: atomic
filter: sharpen
label: Sharpen
category: filter
doc: Sharpens an image by adding its 4-neighbour Laplacian, scaled by the intensity.
note: >-
  out = c + intensity (4c - left - right - up - down), all channels including alpha, neighbours
  wrapped along tiled axes and clamped to the edge otherwise. No resolution scaling.
inputs:
  - {name: input1, type: variant, primary: true, doc: "Image to sharpen; unconnected reads as black"}
outputs:
  - {name: output, type: variant}
params:
  - {name: intensity, type: float, default: 1, min: 0, max: 10, doc: "Strength of the sharpening"}
