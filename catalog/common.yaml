# Common (base) parameters: every atomic filter, library instance and input node has them.
# `inherit` is the default inheritance (Substance's relativeTo): relative to the primary input,
# to the parent graph, or absolute. Sizes are log2 (8 = 256 px, 9 = 512 px, ... 13 = 8192 px).
common_params:
  - {name: outputsize, type: int2, default: [0, 0], inherit: relative_to_input,
     doc: "Output size as log2 offset (relative) or log2 value (absolute): 9 = 512 px"}
  - {name: format, type: enum, enum: [uint8, uint16, float16, float32], default: uint8,
     inherit: relative_to_parent,
     doc: "Pixel format; 8/16-bit formats clamp results to [0, 1], float formats keep HDR values"}
  - {name: pixelsize, type: float2, default: [1, 1], inherit: relative_to_parent,
     doc: "Physical size of a pixel (kept for round trips; does not change the image)"}
  - {name: pixelratio, type: enum, enum: [stretch, square], default: square,
     inherit: relative_to_parent, doc: "Pixel aspect handling for non-square sizes"}
  - {name: tiling, type: enum, enum: [none, horizontal, vertical, both], default: both,
     inherit: relative_to_parent, doc: "Axes along which the node wraps around when sampling"}
  - {name: quality, type: enum, enum: [very_low, low, medium, high, very_high], default: medium,
     doc: "Quality hint (kept for round trips)"}
  - {name: randomseed, type: int, default: 0, inherit: relative_to_parent,
     doc: "Random seed; relative to the parent it is added to the graph seed"}
