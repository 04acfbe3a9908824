name: hsl
kind: atomic
filter: hsl
label: HSL
category: adjustment
doc: Shifts hue, saturation and lightness of a color image; 0.5 leaves each unchanged.
note: >-
  RGB is clamped to [0, 1] before the conversion. hue' = frac(h + 2 hue - 1) (a full turn each
  way), saturation and lightness are additive offsets of 2 v - 1, clamped to [0, 1]. Alpha is kept.
inputs:
  - {name: input1, type: color, primary: true, doc: "Color image; unconnected reads as transparent black"}
outputs:
  - {name: output, type: color}
params:
  - {name: hue, type: float, default: 0.5, min: 0, max: 1,
     doc: "Hue shift: 0.5 none, 0.75 or 0.25 half a turn, 0 and 1 a full turn"}
  - {name: saturation, type: float, default: 0.5, min: 0, max: 1,
     doc: "Saturation offset: 0.5 none, 0 fully desaturated, 1 fully saturated"}
  - {name: luminosity, type: float, default: 0.5, min: 0, max: 1,
     doc: "Lightness offset: 0.5 none, 0 black, 1 white"}
