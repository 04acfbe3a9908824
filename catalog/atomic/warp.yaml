name: warp
kind: atomic
filter: warp
label: Warp
category: filter
doc: Pushes pixels along the slope of a gradient input, away from its bright areas.
note: >-
  out(p) = in(p + d), d = intensity / 256 x (W (h(x) - h(x-1)), H (h(y) - h(y-1))) in UV
  (backward differences of the gradient input, about intensity / 256 x grad h: resolution
  independent), bilinear; wraps on tiled axes, clamps to the edge on the others. The newer
  input-filtering option is not modelled (id unknown) [uncertain].
inputs:
  - {name: input1, type: variant, primary: true, doc: "Image to warp; unconnected reads as transparent black"}
  - {name: inputgradient, type: gray, doc: "Gradient (height) map whose slope drives the warp; unconnected is flat (no warp)"}
outputs:
  - {name: output, type: variant}
params:
  - {name: intensity, type: float, default: 1, min: 0, max: 16,
     doc: "Warp strength: UV shift per unit of gradient slope, times 256"}
