name: emboss
kind: atomic
filter: emboss
label: Emboss
category: filter
doc: Shades an image with a simple 2D light from a height map, tinting lit slopes and shadowed slopes.
note: >-
  Our formula, a guess until compared with Designer [uncertain]: light direction
  L = (cos 2 pi a, sin 2 pi a) towards the light in y-down pixel space; backward height
  differences scaled by intensity x size / 256; w = -(dx Lx + dy Ly); out = in + max(w, 0)
  highlight + max(-w, 0) (shadow - 1) on RGB (gray: first components), alpha kept.
inputs:
  - {name: input1, type: variant, primary: true, doc: "Base (unshaded) image; unconnected reads as black"}
  - {name: inputgradient, type: gray, doc: "Height map, black low, white high; unconnected is flat"}
outputs:
  - {name: output, type: variant}
params:
  - {name: intensity, type: float, default: 5, min: 0, max: 50, doc: "Strength of the height map's slopes"}
  - {name: lightangle, type: float, default: 0, min: 0, max: 1,
     doc: "Direction towards the light in turns: 0 from the right (+x), 0.25 from below"}
  - {name: highlightcolor, type: float4, default: [1, 1, 1, 1], min: 0, max: 1,
     doc: "Color added on slopes facing the light"}
  - {name: shadowcolor, type: float4, default: [0, 0, 0, 0], min: 0, max: 1,
     doc: "Color of slopes facing away from the light (1 is no darkening)"}
