name: blur
kind: atomic
filter: blur
label: Blur
category: filter
doc: Box blur of a gray or color image; intensity is the box half-width in pixels at 256 px.
note: >-
  Anti-aliased box of half-width r = intensity x width / 256 pixels applied separably along x
  then y with wrap-around, exactly the research code's kernel (weights clamp(r + 0.5 - |k|, 0, 1),
  normalised by 2r), computed with running sums so the cost does not grow with r. r <= 0.5
  passes the input through. All channels, alpha included, are blurred. The filter always wraps;
  whether Designer's blur honours a disabled tiling is not known [uncertain].
inputs:
  - {name: input1, type: variant, primary: true, doc: "Image to blur; unconnected reads as transparent black"}
outputs:
  - {name: output, type: variant}
params:
  - {name: intensity, type: float, default: 10, min: 0, max: 256, hard_min: 0,
     doc: "Box half-width in pixels of a 256 px image (scaled with the size); large values average the whole image"}
