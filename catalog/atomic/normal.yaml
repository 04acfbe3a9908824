name: normal
kind: atomic
filter: normal
label: Normal
category: filter
doc: Computes a tangent-space normal map from a height map (DirectX or OpenGL convention).
note: >-
  Backward differences dx = h(x-1) - h(x), dy = h(y-1) - h(y) (wrapped along tiled axes) scaled
  by intensity x size / 256; n = normalize(dx, dy, 1), y negated for OpenGL; RGB = n / 2 + 0.5.
  The x/y signs follow the research code [uncertain]; the DirectX/OpenGL green flip is documented.
inputs:
  - {name: input1, type: gray, primary: true, doc: "Height map; unconnected is flat"}
outputs:
  - {name: output, type: color}
params:
  - {name: intensity, type: float, default: 1, min: 0, max: 100, doc: "Height scale (slopes at 256 px)"}
  - {name: inversedy, type: bool, default: false,
     doc: "Normal format: false DirectX (Y down), true OpenGL (green flipped)"}
  - {name: input2alpha, type: bool, default: true,
     doc: "Alpha channel: true copies the input height, false sets alpha to 1"}
