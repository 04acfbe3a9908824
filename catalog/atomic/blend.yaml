name: blend
kind: atomic
filter: blend
label: Blend
category: blending
doc: Blends a foreground over a background with one of 12 blending modes, an opacity mask and alpha handling.
note: >-
  Soft Light follows the newer research code (B + (2F-1)(sqrt(B)-B) above 0.5, B - (1-2F)B(1-B)
  below) [uncertain]. The straight and premultiplied alpha modes are a guess: W3C-style
  compositing of the mode result over the background with source coverage opacity x alpha
  [uncertain]. Switch always lerps all four channels. Results are not clamped by the node; 8/16-bit
  formats clamp.
inputs:
  - {name: source, type: variant, doc: "Foreground; unconnected reads as transparent black"}
  - {name: destination, type: variant, primary: true, doc: "Background; unconnected reads as transparent black"}
  - {name: opacity, type: gray, doc: "Opacity mask multiplied with opacitymult; unconnected reads as 1"}
outputs:
  - {name: output, type: variant}
params:
  - {name: blendingmode, type: enum, default: copy,
     enum: [copy, add, subtract, multiply, add_sub, max, min, switch, divide, overlay, screen, soft_light],
     doc: "Blending mode applied to foreground F and background B, weighted by the opacity"}
  - {name: opacitymult, type: float, default: 1, min: 0, max: 1,
     doc: "Global opacity multiplied with the mask (clamped to [0, 1])"}
  - {name: colorblending, type: enum, default: use_source_alpha,
     enum: [use_source_alpha, ignore_alpha, straight, premultiplied],
     doc: "Alpha blending: source alpha scales the opacity, is ignored, or straight/premultiplied compositing (color only)"}
  - {name: alphablending, type: bool, default: false,
     doc: "Legacy alpha-blending switch of some older files; kept for round trips, colorblending decides the result"}
  - {name: maskrectangle, type: float4, default: [0, 1, 0, 1], min: 0, max: 1,
     doc: "Cropping area (left, right, top, bottom) in UV; outside it the background shows unchanged"}
