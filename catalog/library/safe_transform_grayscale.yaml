name: safe_transform_grayscale
kind: library
package: sbs://safe_transform_grayscale.sbs
graph: safe_transform_grayscale
label: Safe Transform (Grayscale)
category: transform
doc: "Tiles, rotates, flips and offsets an image while keeping it seamless and crisp."
note: >-
  Our implementation of the documented behaviour, following the research code's reading of the
  graph: symmetry flips first; safe rotation rounds the angle to the nearest eighth of a turn and,
  on odd eighths, scales by sqrt 2 so the matrix tile R(angle) has integer entries (the result
  tiles); offsets snap to whole pixels and the tile lattice is aligned with the output's corner (a
  half-tile shift for even tiles, as Designer does). The result is sampled bilinearly, wrapping,
  from the mip level log2(scale) rounded (automatic) or manualmiplevel; mip levels are 2x2 box
  reductions. The sense of rotation and the random offset draw are not Designer's [uncertain].
inputs:
  - {name: input, type: gray, primary: true, doc: "Image to transform; unconnected reads as transparent black"}
outputs:
  - {name: output, type: gray, doc: "The transformed image"}
params:
  - {name: tile, type: int, default: 1, min: 1, max: 16, hard_min: 1, hard_max: 256,
     doc: "Number of repetitions of the image per side (an integer, so the result tiles)"}
  - {name: tile_safe_rotation, type: bool, default: true,
     doc: "Snap the rotation to eighths of a turn (scaled by sqrt 2 on odd eighths) so the result still tiles"}
  - {name: symmetry, type: int, enum: [none, X, Y, X+Y], default: none,
     doc: "Flip the image horizontally (X), vertically (Y) or both before the transform"}
  - {name: mipmapmode, type: int, enum: [auto, manual], default: auto,
     doc: "Mip level choice when the image shrinks: automatic from the tile count, or manualmiplevel"}
  - {name: manualmiplevel, type: int, default: 0, min: 0, max: 12, hard_min: 0, hard_max: 13,
     doc: "Mip level (halvings of the input) sampled in manual mode; higher is blurrier"}
  - {name: offset_mode, type: int, enum: [manual, random], default: manual,
     doc: "Offset from the offset parameter, or a random one drawn from the seed"}
  - {name: offset, type: float2, default: [0, 0], min: -1, max: 1,
     doc: "Translation in UV, snapped to whole pixels so the image stays crisp"}
  - {name: rotation, type: float, default: 0, min: -1, max: 1,
     doc: "Rotation in turns (snapped when tile_safe_rotation is on)"}
versions:
  - id: shared_package
    package: sbs://safe_transform.sbs
    source: >-
      corpus: RedpathN/SDTemplate@362bc0d6 GameMaskPacker.sbs; RedpathN/SDTemplate@362bc0d6
      Templates/CustomDefault.sbs
