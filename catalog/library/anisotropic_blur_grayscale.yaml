name: anisotropic_blur_grayscale
kind: library
package: sbs://anisotropic_blur_grayscale.sbs
graph: anisotropic_blur_grayscale
label: Anisotropic Blur Grayscale
category: filter
doc: A blur stretched along one direction (Angle); Anisotropy 1 blurs only along it, 0 is round.
note: >-
  Ours (Designer's graph is not public): two directional box blurs along Angle with half-length
  0.66 x Intensity x width / 256 / sqrt(2) and two across it shortened by (1 - Anisotropy),
  alternating; Quality uses three of each (closer to a Gaussian ellipse). Wraps at the borders.
  Identifiers and defaults from the reference yaml; the ranges are [uncertain].
inputs:
  - {name: Source, type: gray, primary: true, doc: "Image to blur; unconnected reads as black"}
outputs:
  - {name: Anisotropic_Blur, type: gray, doc: "The blurred image"}
params:
  - {name: Intensity, type: float, default: 10, min: 0, max: 16, hard_min: 0,
     doc: "Blur length along Angle, in pixels of a 256 px image"}
  - {name: Anisotropy, type: float, default: 0.5, min: 0, max: 1,
     doc: "0 blurs as much across Angle as along it; 1 blurs only along Angle"}
  - {name: Angle, type: float, default: 0, min: 0, max: 1,
     doc: "Direction of the long axis, in turns"}
  - {name: Quality, type: bool, default: false,
     doc: "Three passes per axis instead of two: a smoother, more Gaussian ellipse"}
versions:
  - id: shared_package
    package: sbs://anisotropic_blur.sbs
    source: "corpus: frugbug/sd-nodes-fj@b4245bec wood_grain/wood_grain.sbs"
