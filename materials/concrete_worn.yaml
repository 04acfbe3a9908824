# Worn concrete floor: eroded cement with exposed aggregate stones (a Voronoi grain revealed
# where the wear mask is high), hairline cracks and oil stains.
# Exposed parameters: `wear` (how much aggregate is exposed), `cracks` (hairline crack amount),
# `oil` (dark oily stains).
graph: concrete_worn
params:
  wear: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Wear}
  cracks: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Cracks}
  oil: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: Oil}
nodes:
- {id: aggregate, type: cells_4, params: {scale: 40}}
- {id: stones, type: cells_1, params: {scale: 32}}
- {id: wear_noise, type: fractal_sum_base, params: {min_level: 1, max_level: 6}}
- {id: wear_mask, type: histogram_scan, in: {Input_1: wear_noise}, params: {Position: "=sub(0.8, mul(get_float1('wear'), 0.5))", Contrast: 0.6}}
- {id: exposed, type: blend, in: {source: stones, destination: wear_noise, opacity: wear_mask}, params: {opacitymult: 0.6}}
- {id: crack_map, type: grunge_map_003, params: {contrast: 0.8}}
- {id: crack_lines, type: invert_grayscale, in: {Source: crack_map}}
- {id: height_map, type: blend, in: {source: crack_lines, destination: exposed}, params: {blendingmode: subtract, opacitymult: "=mul(get_float1('cracks'), 0.5)"}}
- {id: cement_col, type: gradient, in: {input1: wear_noise}, params: {gradientrgba: [[0, [0.45, 0.44, 0.42]], [1, [0.62, 0.61, 0.58]]]}}
- {id: stone_col, type: gradient, in: {input1: aggregate}, params: {gradientrgba: [[0, [0.3, 0.28, 0.26]], [0.5, [0.52, 0.48, 0.42]], [1, [0.7, 0.66, 0.6]]]}}
- {id: floor_col, type: blend, in: {source: stone_col, destination: cement_col, opacity: wear_mask}, params: {opacitymult: 0.8}}
- {id: oil_spots, type: dirt_3, params: {scale: 2}}
- {id: oil_col, type: uniform, params: {outputcolor: [0.1, 0.09, 0.08, 1]}}
- {id: oiled, type: blend, in: {source: oil_col, destination: floor_col, opacity: oil_spots}, params: {opacitymult: "=mul(get_float1('oil'), 0.8)"}}
- {id: base_color, type: blend, in: {source: oil_col, destination: oiled, opacity: crack_lines}, params: {opacitymult: "=mul(get_float1('cracks'), 0.8)"}}
- {id: rough_base, type: levels, in: {input1: wear_mask}, params: {leveloutlow: [0.7, 0.7, 0.7, 0.7], levelouthigh: [0.9, 0.9, 0.9, 0.9]}}
- {id: rough_map, type: blend, in: {source: oil_spots, destination: rough_base}, params: {blendingmode: subtract, opacitymult: "=mul(get_float1('oil'), 0.5)"}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
