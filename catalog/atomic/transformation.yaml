name: transformation
kind: atomic
filter: transformation
label: Transformation 2D
category: transform
doc: Scales, rotates, shears and offsets the image with a 2x2 matrix, tiling or over a matte color.
note: >-
  Inverse mapping: out(p) = in(M (p - c) + c + offset), c = (0.5, 0.5), M = [[m0, m2], [m1, m3]]
  from matrix22 (so 2 0 0 2 shrinks to half size). Non-tiled axes show mattecolor outside the
  image (bilinear taps outside read the matte, so edges fade into it). Automatic mip level =
  number of i in 0..11 with max row length of M >= 2^(i + 0.5), one less for power-of-two scalings
  (or their 90 degree variants) with a whole-pixel offset; mip levels are 2x2 box reductions.
  Designer's exact mip filter is not known [uncertain]. filtering 0 = bilinear follows the research
  code, one toolkit listing says the opposite [uncertain]. Gray mode uses mattecolor's first component.
inputs:
  - {name: input1, type: variant, primary: true, doc: "Image to transform; unconnected reads as transparent black"}
outputs:
  - {name: output, type: variant}
params:
  - {name: matrix22, type: float4, default: [1, 0, 0, 1], min: -16, max: 16,
     doc: "Inverse 2x2 matrix (m0 m1 m2 m3, column-major) from output to source UV"}
  - {name: offset, type: float2, default: [0, 0], min: -1, max: 1,
     doc: "Translation added to the source UV (the content moves by minus M^-1 offset)"}
  - {name: filtering, type: enum, default: bilinear, enum: [bilinear, nearest], doc: "Sampling filter"}
  - {name: mipmapmode, type: enum, default: automatic, enum: [automatic, manual],
     doc: "Mip level choice when minifying: automatic from the matrix, or manualmiplevel"}
  - {name: manualmiplevel, type: int, default: 0, min: 0, max: 10, hard_min: 0, hard_max: 13,
     doc: "Mip level (halvings of the input) sampled in manual mode"}
  - {name: mattecolor, type: float4, default: [0, 0, 0, 0], min: 0, max: 1,
     doc: "Color shown where the image does not cover the output (non-tiled axes)"}
