name: bitmap
kind: atomic
filter: bitmap
label: Bitmap
category: input
doc: An image file (a resource of the package) stretched to the node's size.
note: >-
  The file is loaded by the host through EvalOptions::load_resource (the engine has no file I/O).
  Smooth stretch: area average when shrinking, bilinear (wrapping) when enlarging; nearest stretch
  picks the source pixel under each output pixel centre. Gray mode from a color file uses the
  mean of RGB. No color-space conversion is applied to the loaded values [uncertain].
mode: {param: colorswitch}
# it needs an image resource file (docs/constrained_decoding.md)
generate: no
inputs: []
outputs:
  - {name: output, type: variant}
params:
  - {name: colorswitch, type: bool, default: true, doc: "Output type: true color, false grayscale"}
  - {name: bitmapresourcepath, type: string, default: "",
     doc: "Resource path of the image (pkg:///name?dependency=uid, or a file path)"}
  - {name: resizemethod, type: enum, default: smooth_stretch, enum: [smooth_stretch, nearest_stretch],
     doc: "How the image is fitted to the output size"}
