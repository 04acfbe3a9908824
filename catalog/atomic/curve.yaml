name: curve
kind: atomic
filter: curve
label: Curve
category: adjustment
doc: Remaps values through Bezier curves (a luminance curve plus per-channel red, green, blue and alpha curves).
note: >-
  Segments are cubic Beziers (key, its right handle, the next key's left handle, next key) solved
  for x; a broken handle is collapsed onto its key as in the research code [uncertain]. In color
  mode each RGB channel goes through its own curve first, then the luminance curve [uncertain
  order]; alpha uses the alpha curve only. Curves are tabulated in 4097 entries with linear
  interpolation (accurate to about 1e-5 for smooth curves). A curve without keys is the identity.
inputs:
  - {name: input1, type: variant, primary: true, doc: "Image to remap; unconnected reads as black"}
outputs:
  - {name: output, type: variant}
params:
  - {name: curveluminance, type: curve, default: [],
     doc: "Curve applied to the gray value, or to R, G and B in color mode"}
  - {name: curvered, type: curve, default: [], doc: "Curve of the red channel (color mode)"}
  - {name: curvegreen, type: curve, default: [], doc: "Curve of the green channel (color mode)"}
  - {name: curveblue, type: curve, default: [], doc: "Curve of the blue channel (color mode)"}
  - {name: curvealpha, type: curve, default: [], doc: "Curve of the alpha channel (color mode)"}
  - {name: addressingrepeat, type: bool, default: false,
     doc: "Inputs outside [0, 1]: false clamps them, true wraps them into [0, 1]"}
  - {name: exposecurve, type: bool, default: false,
     doc: "Designer UI option to expose the curve; kept for round trips, no effect on the image"}
