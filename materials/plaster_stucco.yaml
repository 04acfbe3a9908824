# Troweled stucco: a warm off-white lime plaster with the overlapping smears of a trowel (noise
# smeared along its own slopes by a slope blur), soft ridges and fine sand grain.
# Exposed parameters: `smear` (length of the trowel smears), `grain` (sand grain), `color`
# (the plaster tint).
graph: plaster_stucco
params:
  smear: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Smear}
  grain: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Grain}
  color: {type: float4, default: [0.86, 0.8, 0.7, 1], min: 0, max: 1, widget: color, label: Colour}
nodes:
- {id: blobs, type: moisture_noise, params: {scale: 6}}
- {id: flow, type: clouds_2, params: {scale: 3}}
- {id: smeared, type: slope_blur_grayscale, in: {Source: blobs, Effect: flow}, params: {Samples: 6, mode: max, Intensity: "=mul(get_float1('smear'), 8.0)"}}
- {id: sand, type: white_noise}
- {id: sand_soft, type: blur, in: {input1: sand}, params: {intensity: 0.3}}
- {id: height_map, type: blend, in: {source: sand_soft, destination: smeared}, params: {blendingmode: add_sub, opacitymult: "=mul(get_float1('grain'), 0.15)"}}
- {id: tint, type: uniform, params: {outputcolor: "=get_float4('color')"}}
- {id: shade, type: gradient, in: {input1: height_map}, params: {gradientrgba: [[0, 0.38], [0.5, 0.5], [1, 0.6]]}}
- {id: base_color, type: blend, in: {source: shade, destination: tint}, params: {blendingmode: overlay, opacitymult: 0.6}}
- {id: rough_map, type: levels, in: {input1: smeared}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.55, 0.55, 0.55, 0.55], levelouthigh: [0.85, 0.85, 0.85, 0.85]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 3}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
