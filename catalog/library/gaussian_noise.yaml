name: gaussian_noise
kind: library
package: sbs://noise_gaussian_noise.sbs
graph: gaussian_noise
label: Gaussian Noise
category: noise
doc: A smooth noise of soft blobs whose values follow a normal distribution around 50% gray.
note: >-
  The algorithm is ours (Substance's exact one is not public). As documented it is a smooth noise
  made of gradients with normally distributed values: a scale x scale lattice of wide bell stamps
  (radius 1.6 cells) with standard-normal amplitudes, 0.5 + 0.22 x sum, clamped. Disorder turns
  the displacement of every stamp. The default scale is reconstructed [uncertain].
outputs:
  - {name: output, type: gray, doc: "The noise"}
params:
  - {name: scale, type: int, default: 10, min: 1, max: 64, hard_min: 1, hard_max: 1024,
     doc: "Grid subdivision: a higher value gives more, smaller blobs"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Turns the displacement of every blob by this many turns; loops at 1"}
