name: dirmotionblur
kind: atomic
filter: dirmotionblur
label: Directional Blur
category: filter
doc: Blurs along one direction with a box of half-length intensity (pixels at 256 px).
note: >-
  Kernel: a line of half-length r = intensity x width / 256 pixels along (cos 2 pi a, sin 2 pi a)
  in y-down pixel space, anti-aliased box ends, wrap-around. Multiples of 0.125 turn are exact.
  Other angles shear the image so the line becomes a row (linear interpolation across rows, the
  slope rounded so that it wraps onto whole rows: at most 0.5 px of drift over the image width),
  run the same running-sum box as blur along the wrapped rows and shear back; the two
  interpolations add a cross-line smoothing of at most [1/4, 1/2, 1/4]. Designer's exact
  sub-pixel kernel for oblique angles is not known [uncertain].
inputs:
  - {name: input1, type: variant, primary: true, doc: "Image to blur; unconnected reads as transparent black"}
outputs:
  - {name: output, type: variant}
params:
  - {name: intensity, type: float, default: 10, min: 0, max: 256, hard_min: 0,
     doc: "Half-length of the blur in pixels of a 256 px image (scaled with the size)"}
  - {name: mblurangle, type: float, default: 0, min: 0, max: 1,
     doc: "Blur direction in turns clockwise from +x (0 horizontal, 0.25 vertical); the line is symmetric"}
