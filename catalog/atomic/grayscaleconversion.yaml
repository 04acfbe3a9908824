name: grayscaleconversion
kind: atomic
filter: grayscaleconversion
label: Grayscale Conversion
category: color
doc: Converts a color image to grayscale as a weighted sum of its channels, optionally flattened on a matte.
inputs:
  - {name: input1, type: color, primary: true, doc: "Color image; unconnected reads as transparent black"}
outputs:
  - {name: output, type: gray}
params:
  - {name: channelsweights, type: float4, default: [0.33, 0.33, 0.33, 0], min: 0, max: 1,
     doc: "Weights of R, G, B and A (plain multipliers, not normalised)"}
  - {name: alphamult, type: bool, default: false,
     doc: "Flatten alpha: blend the weighted sum over the matte level by the input alpha"}
  - {name: mattelevel, type: float, default: 1, min: 0, max: 1,
     doc: "Background value shown where alpha is transparent (with alphamult)"}
