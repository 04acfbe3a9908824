name: emboss
kind: atomic
filter: emboss
label: Emboss
category: filter
doc: Shades an image with a simple 2D light from a height map, tinting lit slopes and shadowed slopes.
note: >-
  The light travels along L = (cos 2 pi a, sin 2 pi a) in y-down pixel space, so at 0 it comes
  from the left and slopes rising to the right face it (DiffMat and Adobe's MATch code agree;
  shared/reference/atomic_nodes.md section 9); backward height differences dx, dy scaled by
  intensity x size / 256; w = dx Lx + dy Ly; out = in + max(w, 0) highlight + max(-w, 0)
  (shadow - 1) on RGB (gray: first components), alpha kept. The shading formula itself is ours
  [uncertain]: the two references disagree on it.
inputs:
  - {name: input1, type: variant, primary: true, doc: "Base (unshaded) image; unconnected reads as black"}
  - {name: inputgradient, type: gray, doc: "Height map, black low, white high; unconnected is flat"}
outputs:
  - {name: output, type: variant}
params:
  - {name: intensity, type: float, default: 5, min: 0, max: 50, doc: "Strength of the height map's slopes"}
  - {name: lightangle, type: float, default: 0, min: 0, max: 1,
     doc: "Direction the light travels, in turns: 0 comes from the left, 0.25 from above"}
  - {name: highlightcolor, type: float4, default: [1, 1, 1, 1], min: 0, max: 1,
     doc: "Color added on slopes facing the light"}
  - {name: shadowcolor, type: float4, default: [0, 0, 0, 0], min: 0, max: 1,
     doc: "Color of slopes facing away from the light (1 is no darkening)"}
