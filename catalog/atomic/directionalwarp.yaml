name: directionalwarp
kind: atomic
filter: directionalwarp
label: Directional Warp
category: filter
doc: Shifts the image along one direction by an amount read from an intensity map.
note: >-
  out(p) = in(p + d), d = intensity x width / 256 x m(p) x (cos 2 pi a, sin 2 pi a) pixels (y
  down), bilinear; wraps on tiled axes and clamps to the edge on the others. Angle 0 moves the
  content left. The newer input-filtering and intensity-offset options are not modelled (ids
  unknown) [uncertain].
inputs:
  - {name: input1, type: variant, primary: true, doc: "Image to warp; unconnected reads as transparent black"}
  - {name: inputintensity, type: gray, doc: "Intensity map m scaling the shift per pixel; unconnected is 0 (no warp)"}
outputs:
  - {name: output, type: variant}
params:
  - {name: intensity, type: float, default: 10, min: 0, max: 64,
     doc: "Shift in pixels of a 256 px image where the intensity map is white"}
  - {name: warpangle, type: float, default: 0, min: 0, max: 1,
     doc: "Direction in turns clockwise from +x along which the image is sampled"}
