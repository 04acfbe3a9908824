# Cobblestone street: rounded stones of irregular Voronoi shape, each with its own tone (flood
# fill), bulging tops, dark sandy joints and optional rain wetness darkening the gaps.
# Exposed parameters: `stones` (stones across the tile), `joints` (width of the sand joints),
# `wetness` (darker, glossier water in the joints).
graph: stone_cobblestone
params:
  stones: {type: int, default: 7, min: 3, max: 16, widget: slider, label: Stones}
  joints: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Joints}
  wetness: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: Wetness}
nodes:
- {id: cells, type: cells_1, params: {scale: "=get_integer1('stones')", disorder: 0.3}}
- {id: lumps, type: clouds_2, params: {scale: 4}}
- {id: wobble, type: warp, in: {input1: cells, inputgradient: lumps}, params: {intensity: 0.05}}
- {id: domes, type: levels, in: {input1: wobble}, params: {levelinlow: "=mul(get_float1('joints'), 0.25)", levelinmid: [0.6, 0.6, 0.6, 0.6], levelinhigh: [0.75, 0.75, 0.75, 0.75]}}
- {id: mask, type: histogram_scan, in: {Input_1: domes}, params: {Position: 0.08, Contrast: 0.95}}
- {id: fill, type: flood_fill, in: {mask: mask}}
- {id: tone, type: flood_fill_to_random_grayscale, in: {input: fill.output}}
- {id: grit, type: perlin_noise, params: {scale: 96}}
- {id: height_map, type: blend, in: {source: grit, destination: domes}, params: {blendingmode: add_sub, opacitymult: 0.08}}
- {id: stone_col, type: gradient, in: {input1: tone}, params: {gradientrgba: [[0, [0.3, 0.29, 0.28]], [0.4, [0.45, 0.42, 0.38]], [0.8, [0.55, 0.5, 0.44]], [1, [0.5, 0.47, 0.48]]]}}
- {id: grime, type: gradient, in: {input1: lumps}, params: {gradientrgba: [[0, 0.35], [0.5, 0.5], [1, 0.65]]}}
- {id: stones_col, type: blend, in: {source: grime, destination: stone_col}, params: {blendingmode: overlay, opacitymult: 0.7}}
- {id: sand_col, type: gradient, in: {input1: grit}, params: {gradientrgba: [[0, [0.24, 0.2, 0.16]], [1, [0.4, 0.35, 0.28]]]}}
- {id: dry_col, type: blend, in: {source: stones_col, destination: sand_col, opacity: mask}}
- {id: water, type: invert_grayscale, in: {Source: domes}}
- {id: wet_mask, type: levels, in: {input1: water}, params: {levelinlow: "=sub(1.0, mul(get_float1('wetness'), 0.6))"}}
- {id: wet_col, type: uniform, params: {outputcolor: [0.08, 0.07, 0.06, 1]}}
- {id: base_color, type: blend, in: {source: wet_col, destination: dry_col, opacity: wet_mask}, params: {blendingmode: multiply}}
- {id: dry_rough, type: levels, in: {input1: grit}, params: {leveloutlow: [0.6, 0.6, 0.6, 0.6], levelouthigh: [0.85, 0.85, 0.85, 0.85]}}
- {id: rough_map, type: blend, in: {source: wet_mask, destination: dry_rough}, params: {blendingmode: subtract, opacitymult: 0.7}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 5}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
