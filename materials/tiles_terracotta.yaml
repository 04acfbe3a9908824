# Terracotta floor tiles: large handmade square clay tiles with uneven, rounded edges (warped
# tile mask), orange-red clay with darker firing blotches, wide cement grout, waxed sheen.
# Exposed parameters: `tiles` (tiles across the tile map), `blotches` (darker firing marks),
# `wax` (gloss of the waxed surface).
graph: tiles_terracotta
params:
  tiles: {type: int, default: 3, min: 2, max: 8, widget: slider, label: Tiles}
  blotches: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Blotches}
  wax: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Wax}
nodes:
- {id: grid, type: tile_generator, params: {x_amount: "=get_integer1('tiles')", y_amount: "=get_integer1('tiles')", pattern: square, interstice: [0.06, 0, 0.06, 0], luminance_random: 0.3}}
- {id: wobble_noise, type: perlin_noise, params: {scale: 8}}
- {id: handmade, type: warp, in: {input1: grid, inputgradient: wobble_noise}, params: {intensity: 0.05}}
- {id: mask, type: levels, in: {input1: handmade}, params: {levelinhigh: [0.02, 0.02, 0.02, 0.02]}}
- {id: rounded, type: blur_hq_grayscale, in: {Source: mask}, params: {Intensity: 2.5}}
- {id: clay_relief, type: clouds_3, params: {scale: 5}}
- {id: height_map, type: blend, in: {source: clay_relief, destination: rounded, opacity: mask}, params: {blendingmode: add_sub, opacitymult: 0.1}}
- {id: clay_col, type: gradient, in: {input1: handmade}, params: {gradientrgba: [[0, [0.5, 0.22, 0.12]], [0.7, [0.66, 0.32, 0.18]], [1, [0.76, 0.42, 0.26]]]}}
- {id: fire_marks, type: bnw_spots_2, params: {scale: 3}}
- {id: fire_col, type: uniform, params: {outputcolor: [0.3, 0.14, 0.08, 1]}}
- {id: fired, type: blend, in: {source: fire_col, destination: clay_col, opacity: fire_marks}, params: {opacitymult: "=mul(get_float1('blotches'), 0.6)"}}
- {id: grout_col, type: uniform, params: {outputcolor: [0.55, 0.52, 0.47, 1]}}
- {id: base_color, type: blend, in: {source: fired, destination: grout_col, opacity: rounded}}
- {id: rough_map, type: levels, in: {input1: rounded}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: "=sub(0.75, mul(get_float1('wax'), 0.45))", levelouthigh: [0.9, 0.9, 0.9, 0.9]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
