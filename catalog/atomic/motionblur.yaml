name: motionblur
kind: atomic
filter: motionblur
label: Motion Blur (obsolete)
category: filter
doc: Obsolete motion blur driven by the slope of a gradient input, kept for old files.
note: >-
  No Adobe documentation; formula of the research code [uncertain]: v = (h - h(x-1), h - h(y-1))
  x intensity x size / 768 in UV (wrapped differences), rotated by shiftangle turns; output =
  mean of 6 bilinear wrap-around samples at p + t v, t = -2.5, -1.5, ..., 2.5.
inputs:
  - {name: input1, type: variant, primary: true, doc: "Image to blur; unconnected reads as transparent black"}
  - {name: inputgradient, type: gray, doc: "Gradient (height) whose slope gives the motion; unconnected is flat (no blur)"}
outputs:
  - {name: output, type: variant}
params:
  - {name: intensity, type: float, default: 1, min: 0, max: 16, doc: "Length of the motion per unit of slope"}
  - {name: shiftangle, type: float, default: 0, min: 0, max: 1, doc: "Rotation of the motion vector in turns"}
