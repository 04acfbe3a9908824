# Glass mosaic: small square tesserae set slightly irregularly (random jitter and rotation), in a
# palette of blues and turquoise picked per tessera by a gradient map; glossy glass over grey grout.
# Exposed parameters: `density` (tesserae across the tile), `irregularity` (hand-set jitter and
# rotation), `palette_shift` (moves the palette from deep blue towards green).
graph: tiles_mosaic
params:
  density: {type: int, default: 20, min: 8, max: 40, widget: slider, label: Density}
  irregularity: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Irregularity}
  palette_shift: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: "Palette shift"}
nodes:
- {id: tesserae, type: tile_generator, params: {x_amount: "=get_integer1('density')", y_amount: "=get_integer1('density')", pattern: square, size_mode: scale, pattern_size: [0.84, 0.84], position_random: "=vector2(mul(get_float1('irregularity'), 0.06), mul(get_float1('irregularity'), 0.06))", rotation_random: "=mul(get_float1('irregularity'), 0.03)", luminance_random: 0.95}}
- {id: mask, type: levels, in: {input1: tesserae}, params: {levelinhigh: [0.01, 0.01, 0.01, 0.01]}}
- {id: edges, type: blur, in: {input1: mask}, params: {intensity: 0.7}}
- {id: ripple, type: perlin_noise, params: {scale: 48}}
- {id: height_map, type: blend, in: {source: ripple, destination: edges, opacity: mask}, params: {blendingmode: add_sub, opacitymult: 0.06}}
- {id: palette_pos, type: levels, in: {input1: tesserae}, params: {leveloutlow: "=mul(get_float1('palette_shift'), 0.5)", levelouthigh: "=add(0.5, mul(get_float1('palette_shift'), 0.5))"}}
- {id: glass_col, type: gradient, in: {input1: palette_pos}, params: {gradientrgba: [[0, [0.05, 0.12, 0.4]], [0.2, [0.1, 0.25, 0.6]], [0.4, [0.15, 0.45, 0.7]], [0.6, [0.2, 0.6, 0.62]], [0.8, [0.3, 0.62, 0.45]], [0.92, [0.85, 0.88, 0.9]]], interpmode: none}}
- {id: grout_col, type: uniform, params: {outputcolor: [0.5, 0.5, 0.48, 1]}}
- {id: base_color, type: blend, in: {source: glass_col, destination: grout_col, opacity: edges}}
- {id: rough_map, type: levels, in: {input1: edges}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.05, 0.05, 0.05, 0.05], levelouthigh: [0.85, 0.85, 0.85, 0.85]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 3}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
