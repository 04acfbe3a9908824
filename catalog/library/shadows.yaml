name: shadows
kind: library
package: sbs://shadows.sbs
graph: shadows
label: Shadows
category: filter
doc: The raw cast shadow of a black and white shape (shadow white, shape and background black).
note: >-
  Ours after the documented behaviour: the max of Samples copies of the shape shifted away from
  the light (light_angle in turns, x right, y up) up to shadow_distance x size pixels, the k-th
  copy faded by 1 - edge_softness x k / Samples, then softened by Blur HQ of edge_softness x
  distance / 8; the shape itself is subtracted. Designer's graph is not public [uncertain].
  Wraps at the borders.
inputs:
  - {name: Input, type: gray, primary: true, doc: "Binary shape mask; unconnected is black"}
outputs:
  - {name: shadows, type: gray, doc: "The shadow only"}
params:
  - {name: shadow_distance, type: float, default: 0.3, min: 0, max: 1,
     doc: "Length of the shadow, as a fraction of the image"}
  - {name: light_angle, type: float, default: 0.13, min: 0, max: 1,
     doc: "Direction the light comes from, in turns; the shadow falls the other way"}
  - {name: edge_softness, type: float, default: 1, min: 0, max: 1,
     doc: "0 gives a hard, uniform shadow; 1 fades it with distance and softens its edges"}
  - {name: Samples, type: int, default: 8, min: 1, max: 16, hard_min: 1, hard_max: 64,
     doc: "Number of shifted copies: quality of the shadow's fade"}
versions:
  - id: designer_ids
    package: sbs://shadows.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
    params:
      edges_softness: edge_softness
