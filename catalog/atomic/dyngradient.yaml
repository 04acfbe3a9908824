name: dyngradient
kind: atomic
filter: dyngradient
label: Gradient Map (Dynamic)
category: adjustment
doc: Maps a grayscale input through one row or column of a gradient image.
note: >-
  Horizontal: out = G(u = v, w = coordinate); vertical: out = G(u = coordinate, w = v), v the
  input value, bilinear with corner alignment (0 is the first pixel centre, 1 the last) as in the
  research code; the other published variant uses edge alignment [uncertain].
inputs:
  - {name: input1, type: gray, primary: true, doc: "Lookup value; unconnected reads as 0"}
  - {name: input2, type: variant, doc: "Gradient image; its type decides the output; unconnected reads as transparent black"}
outputs:
  - {name: output, type: variant}
params:
  - {name: uvselector, type: enum, default: horizontal, enum: [horizontal, vertical],
     doc: "Read a row (horizontal) or a column (vertical) of the gradient image"}
  - {name: coordinate, type: float, default: 0, min: 0, max: 1,
     doc: "Position of the row (horizontal) or column (vertical) that is read, in [0, 1]"}
  - {name: addressingrepeat, type: bool, default: false,
     doc: "Input values outside [0, 1]: false clamps, true repeats"}
