# Stylized toon stones: hand-painted, cel-shaded cobbles for a cartoon game; rounded stones from
# a cell noise, height quantized into flat tone bands, a thick dark outline around every stone,
# painted highlights on the tops and a flat matte finish.
# Exposed parameters: `stones` (stones across), `bands` (number of cel-shading tone steps),
# `outline` (outline thickness), `stone_color`.
graph: stylized_toon_stone
params:
  stones: {type: int, default: 5, min: 2, max: 12, widget: slider, label: Stones}
  bands: {type: int, default: 4, min: 2, max: 8, widget: slider, label: Bands}
  outline: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Outline}
  stone_color: {type: float4, default: [0.55, 0.6, 0.72, 1], widget: color, label: "Stone Color"}
nodes:
- {id: cobbles, type: cells_1, params: {scale: "=get_integer1('stones')", disorder: 0.3}}
- {id: lumpy, type: clouds_3, params: {scale: 3}}
- {id: lumpy_soft, type: blur, in: {input1: lumpy}, params: {intensity: 6}}
- {id: cobbles_warped, type: warp, in: {input1: cobbles, inputgradient: lumpy_soft}, params: {intensity: 0.2}}
- {id: stone_mask, type: levels, in: {input1: cobbles_warped}, params: {levelinlow: "=mul(get_float1('outline'), 0.45)", levelinhigh: "=add(mul(get_float1('outline'), 0.45), 0.02)"}}
- {id: domes, type: levels, in: {input1: cobbles_warped}, params: {levelinmid: [0.75, 0.75, 0.75, 0.75]}}
- {id: cel_bands, type: quantize_grayscale, in: {Input: domes}, params: {Quantize: "=get_integer1('bands')"}}
- {id: stone_height, type: blend, in: {source: domes, destination: stone_mask}, params: {blendingmode: multiply}}
- {id: height_map, type: blur, in: {input1: stone_height}, params: {intensity: 1}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 2}}
- {id: base, type: uniform, params: {outputcolor: "=get_float4('stone_color')"}}
- {id: tones, type: gradient, in: {input1: cel_bands}, params: {gradientrgba: [[0, 0.45], [0.5, 0.8], [1, 1.25]]}}
- {id: toned, type: blend, in: {source: tones, destination: base}, params: {blendingmode: multiply}}
- {id: stone_fill, type: flood_fill, in: {mask: stone_mask}}
- {id: hue_shift, type: flood_fill_to_random_grayscale, in: {input: stone_fill.output}}
- {id: stone_hues, type: gradient, in: {input1: hue_shift}, params: {gradientrgba: [[0, [0.9, 0.95, 1]], [0.33, [1, 0.95, 0.88]], [0.66, [0.92, 1, 0.92]]], interpmode: none}}
- {id: varied, type: blend, in: {source: stone_hues, destination: toned}, params: {blendingmode: multiply}}
- {id: outline_color, type: uniform, params: {outputcolor: [0.08, 0.07, 0.12, 1]}}
- {id: color_mix, type: blend, in: {source: varied, destination: outline_color, opacity: stone_mask}}
- {id: rough_map, type: uniform, params: {colorswitch: false, outputcolor: [0.85, 0.85, 0.85, 1]}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
