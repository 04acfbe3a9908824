name: anisotropic_noise
kind: library
package: sbs://noise_anisotropic_noise.sbs
graph: anisotropic_noise
label: Anisotropic Noise
category: noise
doc: A stack of horizontal (or, rotated, vertical) strips of random values that fade into one another.
note: >-
  The algorithm is ours (Substance's exact one is not public). As documented: Y_Amount strips
  (one per row of a Y grid, or one per pixel row with Y_Amount_By_Resolution), each holding
  X_Amount random values along its length; Smoothness is the fraction of a segment over which
  neighbouring values fade (0 hard steps, 1 over the whole length), Smoothness_Interpolation
  blends the linear fade with a smooth (Gaussian-like) curve; rotate turns the result by 90
  degrees. Each strip is shifted along its length by a random phase plus Disorder periods
  (animating Disorder slides the strips and loops at 1). The corpus confirms Y_Amount and rotate;
  the other identifiers and all defaults are reconstructed from the documentation labels
  [uncertain]. The output keeps its name Anisotropic_Noise.
outputs:
  - {name: Anisotropic_Noise, type: gray, doc: "The noise"}
params:
  - {name: X_Amount, type: int, default: 16, min: 1, max: 256, hard_min: 1, hard_max: 4096,
     doc: "Number of random values along each strip"}
  - {name: Y_Amount, type: int, default: 128, min: 1, max: 1024, hard_min: 1, hard_max: 8192,
     doc: "Number of strips across the image"}
  - {name: Y_Amount_By_Resolution, type: bool, default: false,
     doc: "Uses one strip per pixel row instead of Y_Amount"}
  - {name: rotate, type: bool, default: false,
     doc: "Rotates the noise by 90 degrees (vertical strips)"}
  - {name: Smoothness, type: float, default: 1, min: 0, max: 1, hard_min: 0, hard_max: 1,
     doc: "Fading between the values of a strip: 0 none, 1 over the whole segment"}
  - {name: Smoothness_Interpolation, type: float, default: 0, min: 0, max: 1, hard_min: 0, hard_max: 1,
     doc: "Fade curve: 0 linear, 1 smooth (Gaussian-like)"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Slides every strip along its length by this many periods; loops at 1"}
versions:
  - id: legacy_package
    package: sbs://anisotropic_noise.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library graphs)
    params:
      Y_By_Resolution: Y_Amount_By_Resolution
      Disorder: disorder
