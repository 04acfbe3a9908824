name: edge_detect
kind: library
package: sbs://edge_detect.sbs
graph: edge_detect
label: Edge Detect
category: filter
doc: Turns the contrast edges of an image into a white line mask; feed it a high-contrast input.
note: >-
  Ours, on the documented behaviour (clean edge lines of a high-contrast input): the local
  contrast, max - min over a square of half-width one pixel of a 256 px image (at least one
  pixel), is ramped from 0.15 + 0.7 x tolerance to 0.1 above that, so a hard step gives a
  full-white line centred on it and a soft gradient (under about 0.075 per pixel at 256 px)
  gives none; grown by edge_width - 1 and rounded by a closing (grow then shrink) of
  ceil(edge_roundness), both in pixels of a 256 px image, with the exact Euclidean distance;
  invert flips the result. Wraps at the borders. diffmat's reconstruction (|x - box_blur(x)|
  with a threshold near 0.0001 at tolerance 0, library_nodes.md §5) marks every curved soft
  gradient as an edge, so it is not followed; the mapping of tolerance to the contrast
  threshold is [uncertain].
inputs:
  - {name: input, type: gray, primary: true, doc: "Image whose edges are detected; unconnected is black"}
outputs:
  - {name: output, type: gray, doc: "Edge mask (white lines)"}
params:
  - {name: invert, type: bool, default: false, doc: "Black lines on white instead"}
  - {name: edge_width, type: float, default: 2, min: 1, max: 16, hard_min: 0,
     doc: "Line thickness, in pixels of a 256 px image"}
  - {name: edge_roundness, type: float, default: 4, min: 0, max: 16, hard_min: 0,
     doc: "Rounds off the line corners and fills small gaps (closing radius, pixels at 256 px)"}
  - {name: tolerance, type: float, default: 0, min: 0, max: 1,
     doc: "Contrast a step needs to count as an edge: 0 takes steps of about a quarter of the range, 1 only full black-to-white steps"}
