name: distance
kind: atomic
filter: distance
label: Distance
category: filter
doc: Distance from the white areas of a mask, as a falloff or spreading the colors of a source image.
note: >-
  The mask is binarised at > 0.5 and an exact wrap-around distance transform (linear time,
  separable lower envelopes) finds every pixel's nearest on-pixel and its distance d in pixels;
  D = distance x width / 256. Without source: clamp(1 - d/D). Combine: the source value at the
  nearest on-pixel times that falloff (color: RGB copied, alpha times the falloff). Only source:
  the nearest on-pixel's source where d < D, the pixel's own source elsewhere. An empty mask
  gives 0 (only source: the source). The distancemode index order (euclidean, manhattan,
  chebyshev) is inferred from the documentation's listing [uncertain].
mode: {param: colorswitch}
inputs:
  - {name: mask, type: gray, primary: true, doc: "Mask whose pixels above 0.5 are the seeds; unconnected is empty"}
  - {name: source, type: variant, doc: "Colors spread from the seeds; unconnected gives the plain distance falloff"}
outputs:
  - {name: output, type: variant}
params:
  - {name: colorswitch, type: bool, default: false, doc: "Output type: false grayscale, true color"}
  - {name: distance, type: float, default: 10, min: 0, max: 256, hard_min: 0,
     doc: "Maximum distance in pixels of a 256 px image (scaled with the size)"}
  - {name: combinedistance, type: bool, default: true,
     doc: "true combines the source with the distance falloff, false spreads the source only"}
  - {name: distancemode, type: enum, default: euclidean, enum: [euclidean, manhattan, chebyshev],
     doc: "Distance metric"}
