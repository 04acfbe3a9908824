# Lichen on rock: grey granular stone (clouds and fine grain, with a few cracks) crusted with
# lichen colonies; colonies grow from spot noise thresholded by the coverage, their lobed rims
# lighter and slightly raised, with darker fruiting dots inside.
# Exposed parameters: `coverage` (share of the rock covered), `lichen_color` (yellow-green,
# orange, grey), `rock_tone` (light or dark stone).
graph: organic_lichen
params:
  coverage: {type: float, default: 0.35, min: 0, max: 1, widget: slider, label: Coverage}
  lichen_color: {type: float4, default: [0.62, 0.62, 0.3, 1], widget: color, label: "Lichen Color"}
  rock_tone: {type: float, default: 0.45, min: 0.125, max: 0.75, widget: slider, label: "Rock Tone"}
nodes:
- {id: rock_shape, type: clouds_2, params: {scale: 2}}
- {id: rock_grain, type: white_noise}
- {id: cracks, type: grunge_map_010, params: {cracks: 0.3}}
- {id: rock_relief, type: blend, in: {source: rock_grain, destination: rock_shape}, params: {blendingmode: add_sub, opacitymult: 0.1}}
- {id: rock, type: blend, in: {source: cracks, destination: rock_relief}, params: {blendingmode: multiply, opacitymult: 0.3}}
- {id: colonies, type: bnw_spots_3, params: {scale: 3}}
- {id: colony_edges, type: perlin_noise, params: {scale: 24}}
- {id: colony_field, type: blend, in: {source: colony_edges, destination: colonies}, params: {blendingmode: add_sub, opacitymult: 0.25}}
- {id: lichen_mask, type: levels, in: {input1: colony_field}, params: {levelinlow: "=sub(0.95, mul(get_float1('coverage'), 0.7))", levelinhigh: "=sub(1.0, mul(get_float1('coverage'), 0.7))"}}
- {id: rim, type: edge_detect, in: {input: lichen_mask}, params: {edge_width: 3}}
- {id: fruit, type: gaussian_spots_2, params: {scale: 8}}
- {id: fruit_dots, type: levels, in: {input1: fruit}, params: {levelinlow: [0.75, 0.75, 0.75, 0.75]}}
- {id: crust, type: blend, in: {source: rim, destination: lichen_mask}, params: {blendingmode: add, opacitymult: 0.5}}
- {id: lichen_height, type: blend, in: {source: fruit_dots, destination: crust, opacity: lichen_mask}, params: {blendingmode: subtract, opacitymult: 0.4}}
- {id: height_map, type: blend, in: {source: lichen_height, destination: rock}, params: {blendingmode: add, opacitymult: 0.25}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 5}}
- {id: stone, type: gradient, in: {input1: rock}, params: {gradientrgba: [[0, 0.3], [1, 0.62]]}}
- {id: stone_tone, type: uniform, params: {outputcolor: "=v1 = mul(get_float1('rock_tone'), 2.0); vector4(vector3(vector2(v1, v1), v1), 1.0)"}}
- {id: stone_color, type: blend, in: {source: stone_tone, destination: stone}, params: {blendingmode: multiply}}
- {id: lichen, type: uniform, params: {outputcolor: "=get_float4('lichen_color')"}}
- {id: lichen_shade, type: gradient, in: {input1: lichen_height}, params: {gradientrgba: [[0, 0.45], [0.5, 0.8], [1, 1.15]]}}
- {id: lichen_shaded, type: blend, in: {source: lichen_shade, destination: lichen}, params: {blendingmode: multiply}}
- {id: color_mix, type: blend, in: {source: lichen_shaded, destination: stone_color, opacity: lichen_mask}}
- {id: rough_map, type: levels, in: {input1: lichen_mask}, params: {leveloutlow: [0.7, 0.7, 0.7, 0.7], levelouthigh: [0.92, 0.92, 0.92, 0.92]}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
