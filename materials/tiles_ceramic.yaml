# Glazed ceramic wall tiles: a square grid of glossy tiles with slightly domed faces, white grout,
# subtle per-tile colour shifts and fine crazing in the glaze.
# Exposed parameters: `tiles` (tiles across the tile map), `grout` (grout line width),
# `color` (the glaze colour).
graph: tiles_ceramic
params:
  tiles: {type: int, default: 6, min: 2, max: 16, widget: slider, label: Tiles}
  grout: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Grout}
  color: {type: float4, default: [0.32, 0.52, 0.62, 1], min: 0, max: 1, widget: color, label: "Glaze colour"}
nodes:
- {id: grid, type: tile_generator, params: {x_amount: "=get_integer1('tiles')", y_amount: "=get_integer1('tiles')", pattern: square, interstice: "=vector4(vector2(add(mul(get_float1('grout'), 0.08), 0.03), 0.0), vector2(add(mul(get_float1('grout'), 0.08), 0.03), 0.0))", luminance_random: 0.25}}
- {id: mask, type: levels, in: {input1: grid}, params: {levelinhigh: [0.02, 0.02, 0.02, 0.02]}}
- {id: dome, type: blur_hq_grayscale, in: {Source: mask}, params: {Intensity: 1.5}}
- {id: face, type: levels, in: {input1: dome}, params: {levelinlow: [0.2, 0.2, 0.2, 0.2], levelinmid: [0.3, 0.3, 0.3, 0.3]}}
- {id: crazing, type: cells_3, params: {scale: 24, hardness: 0.9}}
- {id: craze_lines, type: invert_grayscale, in: {Source: crazing}}
- {id: craze_fine, type: levels, in: {input1: craze_lines}, params: {levelinlow: [0.7, 0.7, 0.7, 0.7]}}
- {id: height_map, type: blend, in: {source: craze_fine, destination: face}, params: {blendingmode: subtract, opacitymult: 0.04}}
- {id: glaze, type: uniform, params: {outputcolor: "=get_float4('color')"}}
- {id: tile_shift, type: gradient, in: {input1: grid}, params: {gradientrgba: [[0, 0.5], [0.7, 0.42], [1, 0.58]]}}
- {id: glaze_var, type: blend, in: {source: tile_shift, destination: glaze}, params: {blendingmode: overlay, opacitymult: 0.8}}
- {id: grout_col, type: uniform, params: {outputcolor: [0.86, 0.85, 0.82, 1]}}
- {id: base_color, type: blend, in: {source: glaze_var, destination: grout_col, opacity: face}}
- {id: rough_map, type: levels, in: {input1: face}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.06, 0.06, 0.06, 0.06], levelouthigh: [0.8, 0.8, 0.8, 0.8]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 3}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
