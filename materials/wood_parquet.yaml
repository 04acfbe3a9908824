# Parquet floor: square blocks of four short oak strips, alternate blocks turned a quarter turn
# (checker), oak grain from stretched fibres, a satin varnish.
# Exposed parameters: `blocks` (blocks across the tile), `tone` (light oak to dark walnut),
# `varnish` (gloss of the finish).
graph: wood_parquet
params:
  blocks: {type: int, default: 4, min: 2, max: 8, widget: slider, label: Blocks}
  tone: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: Tone}
  varnish: {type: float, default: 0.6, min: 0, max: 1, widget: slider, label: Varnish}
nodes:
- {id: strips_h, type: tile_generator, params: {x_amount: "=get_integer1('blocks')", y_amount: "=mul(get_integer1('blocks'), 4)", pattern: square, interstice: [0.01, 0, 0.04, 0], luminance_random: 0.5}}
- {id: strips_v, type: tile_generator, params: {x_amount: "=mul(get_integer1('blocks'), 4)", y_amount: "=get_integer1('blocks')", pattern: square, interstice: [0.04, 0, 0.01, 0], luminance_random: 0.5}}
- {id: grain_h, type: anisotropic_noise, params: {X_Amount: 8, Y_Amount: 256}}
- {id: grain_v, type: anisotropic_noise, params: {X_Amount: 8, Y_Amount: 256, rotate: true}}
- {id: layout, type: checker, params: {Tiling: "=div(get_integer1('blocks'), 2)"}}
- {id: strips, type: blend, in: {source: strips_v, destination: strips_h, opacity: layout}}
- {id: grain, type: blend, in: {source: grain_v, destination: grain_h, opacity: layout}}
- {id: mask, type: levels, in: {input1: strips}, params: {levelinhigh: [0.02, 0.02, 0.02, 0.02]}}
- {id: wood_tone, type: blend, in: {source: grain, destination: strips}, params: {blendingmode: overlay, opacitymult: 0.8}}
- {id: height_map, type: blend, in: {source: grain, destination: mask}, params: {blendingmode: multiply, opacitymult: 0.12}}
- {id: oak_col, type: gradient, in: {input1: wood_tone}, params: {gradientrgba: [[0, [0.36, 0.22, 0.11]], [0.5, [0.58, 0.4, 0.22]], [1, [0.74, 0.56, 0.34]]]}}
- {id: walnut, type: uniform, params: {outputcolor: [0.35, 0.22, 0.14, 1]}}
- {id: toned, type: blend, in: {source: walnut, destination: oak_col}, params: {blendingmode: multiply, opacitymult: "=get_float1('tone')"}}
- {id: gap_col, type: uniform, params: {outputcolor: [0.1, 0.06, 0.03, 1]}}
- {id: base_color, type: blend, in: {source: toned, destination: gap_col, opacity: mask}}
- {id: rough_map, type: levels, in: {input1: grain}, params: {leveloutlow: "=sub(0.55, mul(get_float1('varnish'), 0.4))", levelouthigh: "=sub(0.75, mul(get_float1('varnish'), 0.4))"}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 2}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
