name: swirl_grayscale
kind: library
package: sbs://swirl_grayscale.sbs
graph: swirl_grayscale
label: Swirl (Grayscale)
category: transform
doc: "Twists the image around a movable centre."
note: >-
  From the docs and the research code: in the space s = matrix22 (p - centre), a point at distance
  d turns by amount 2 pi max(0.5 - d, 0)^2 and is mapped back; the default 2x matrix gives a
  twisted disc of radius 0.25 UV. Wraps on tiled axes. The exact radius profile is [uncertain].
inputs:
  - {name: input, type: gray, primary: true, doc: "Image to twist; unconnected reads as transparent black"}
outputs:
  - {name: output, type: gray, doc: "The twisted image"}
params:
  - {name: amount, type: float, default: 8, min: -16, max: 16,
     doc: "Twist strength: turns at the centre are amount / 4; negative twists the other way"}
  - {name: offset, type: float2, default: [0, 0], min: -1, max: 1,
     doc: "Moves the swirl centre from the image centre (UV)"}
  - {name: matrix22, type: float4, default: [2, 0, 0, 2], min: -16, max: 16,
     doc: "Space of the swirl (column-major 2x2): 2 0 0 2 makes a disc of radius 0.25; non-uniform values make it elliptic"}
versions:
  - id: shared_package
    package: sbs://swirl.sbs
    source: >-
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids)
