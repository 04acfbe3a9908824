name: blur_hq_grayscale
kind: library
package: sbs://blur_hq_grayscale.sbs
graph: blur_hq_grayscale
label: Blur HQ Grayscale
category: filter
doc: A smooth, Gaussian-looking blur of a gray image; Intensity is the blur radius in pixels at 256 px.
note: >-
  Built like Designer's graph: four atomic Directional Blurs (anti-aliased box of half-length
  0.66 x Intensity x width / 256 pixels) chained at 0, 1/8, 1/4 and 7/8 turn; Quality runs a
  second chain at 1/16, 7/16, 3/16 and 5/16 turn on the input and averages both 50/50
  (library_nodes.md §3). Each pass is O(1) per pixel in the radius. Wraps at the borders; alpha
  is blurred like the colour.
inputs:
  - {name: Source, type: gray, primary: true, doc: "Image to blur; unconnected reads as black"}
outputs:
  - {name: Blur_HQ, type: gray, doc: "The blurred image"}
params:
  - {name: Intensity, type: float, default: 10, min: 0, max: 16, hard_min: 0,
     doc: "Blur radius in pixels of a 256 px image (scaled with the size)"}
  - {name: Quality, type: bool, default: false,
     doc: "Adds a second chain of four directions for a rounder kernel (twice the cost)"}
versions:
  - id: shared_package
    package: sbs://blur_hq.sbs
    source: >-
      corpus: frugbug/sd-nodes-fj@b4245bec highpass_hq/highpass_hq.sbs; frugbug/sd-nodes-fj@b4245bec
      wood_grain/wood_grain.sbs
