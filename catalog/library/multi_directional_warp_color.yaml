name: multi_directional_warp_color
kind: library
package: sbs://multi_directional_warp_color.sbs
graph: multi_directional_warp_color
label: Multi Directional Warp
category: warp
doc: "Warps the image along several opposite directions at once, keeping it centred."
note: >-
  From the docs and the research code: Directional Warp out(p) = in(p + m(p) d) with |d| =
  intensity / 256 UV; the input is warped both ways along every axis (so the image stays centred)
  and the copies are averaged, or combined by max/min (with 4 directions then only the diagonal
  pair); chain warps through the eight directions k/8 turn in sequence. Mode stores the blend
  numbers 0, 5, 6, 10.
inputs:
  - {name: input, type: color, primary: true, doc: "Image to warp; unconnected reads as transparent black"}
  - {name: intensity_input, type: gray, doc: "Per-pixel warp strength (required in Designer); unconnected: no warp"}
outputs:
  - {name: output, type: color, doc: "The warped image"}
params:
  - {name: mode, type: int, enum: [average, max, min, chain], enum_values: [0, 5, 6, 10], default: average,
     doc: "How the directions combine: average, max, min, or chain (warp through all eight in turn)"}
  - {name: directions, type: int, default: 4, min: 1, max: 4, hard_min: 1, hard_max: 4,
     doc: "Number of warp axes: 1 (the angle), 2 (plus its perpendicular) or 4 (plus the diagonals)"}
  - {name: intensity, type: float, default: 10, min: 0, max: 20,
     doc: "Warp distance in pixels of a 256 px image (times the intensity map)"}
  - {name: warp_angle, type: float, default: 0, min: 0, max: 1,
     doc: "Direction of the first axis, in turns"}
versions:
  - id: shared_package
    package: sbs://multi_directional_warp.sbs
    source: >-
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library
      graphs); code index file 79793595384 (JSON dump of the current Designer library: packages, ports,
      parameter ids)
