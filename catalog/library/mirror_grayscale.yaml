name: mirror_grayscale
kind: library
package: sbs://mirror_grayscale.sbs
graph: mirror_grayscale
label: Mirror (Grayscale)
category: transform
doc: "Mirrors one side of the image onto the other, or one quadrant into all four."
note: >-
  Follows the documented behaviour and the research code: x keeps the side left of axis_x and
  writes its reflection on the right (invert_x swaps the sides); y measures its axis as 1 - axis_y
  from the top and keeps the upper side; corner copies the chosen quadrant into the other three by
  flips. Reflections that leave the image wrap. Bilinear sampling at the reflected pixel centres,
  so axis 0.5 is an exact flip.
inputs:
  - {name: input, type: gray, primary: true, doc: "Image to mirror; unconnected reads as transparent black"}
outputs:
  - {name: output, type: gray, doc: "The mirrored image"}
params:
  - {name: mirror_type, type: int, enum: [x, y, corner], default: x,
     doc: "x: mirror across a vertical axis; y: across a horizontal axis; corner: copy one quadrant into the others"}
  - {name: corner_type, type: int, enum: [tl, tr, bl, br], default: tl,
     doc: "Quadrant copied in corner mode (top-left, top-right, bottom-left, bottom-right)"}
  - {name: axis_x, type: float, default: 0.5, min: 0, max: 1,
     doc: "Position of the vertical mirror axis (0 left, 1 right)"}
  - {name: axis_y, type: float, default: 0.5, min: 0, max: 1,
     doc: "Position of the horizontal mirror axis (0 bottom, 1 top)"}
  - {name: invert_x, type: bool, default: false,
     doc: "Keep the right side and reflect it onto the left instead"}
  - {name: invert_y, type: bool, default: false,
     doc: "Keep the lower side and reflect it onto the upper instead"}
versions:
  - id: shared_package
    package: sbs://mirror.sbs
    source: "corpus: i-yam-jeremy/sd-l-system@18d89068 L-System.sbs"
