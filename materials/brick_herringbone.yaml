# Herringbone brick paving: bricks laid at right angles in a zig-zag, drawn by a pixel processor
# (brick cell, bevel and a per-brick random tone sampled from white noise); sand joints, scuffed faces.
# Exposed parameters: `blocks` (pattern repeats across the tile), `joint` (joint width),
# `variation` (brick-to-brick colour variation).
graph: brick_herringbone
params:
  blocks: {type: int, default: 2, min: 1, max: 4, widget: slider, label: Blocks}
  joint: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: "Joint width"}
  variation: {type: float, default: 0.6, min: 0, max: 1, widget: slider, label: Variation}
nodes:
- {id: ids, type: white_noise}
- {id: pattern, type: pixelprocessor, in: {"input:1": ids}, params: {perpixel: "=v1 = get_float2('$pos'); v2 = mul(tofloat(get_integer1('blocks')), 8.0); v3 = mul(swizzle1(v1; 0), v2); v4 = mul(swizzle1(v1; 1), v2); v5 = floor(v3); v6 = floor(v4); v7 = sub(v5, v6); v8 = mod(v7, 4.0); v9 = floor(div(v7, 4.0)); v10 = lr(v8, 2.0); v11 = div(sub(v3, ifelse(v10, add(mul(v9, 4.0), v6), v5)), 2.0); v12 = sub(v4, v6); v13 = sub(v3, v5); v14 = ifelse(eq(v8, 2.0), div(add(sub(v4, v6), 1.0), 2.0), div(sub(v4, v6), 2.0)); v15 = mod(ifelse(eq(v8, 3.0), add(v6, 1.0), v6), v2); v16 = mod(v9, div(v2, 4.0)); vector4(vector2(min(max(div(sub(ifelse(v10, min(min(mul(v11, 2.0), mul(sub(1.0, v11), 2.0)), min(v12, sub(1.0, v12))), min(min(v13, sub(1.0, v13)), min(mul(v14, 2.0), mul(sub(1.0, v14), 2.0)))), mul(get_float1('joint'), 0.12)), 0.16), 0.0), 1.0), samplelum(vector2(mod(add(add(mul(v16, 0.379), mul(v15, 0.1173)), ifelse(v10, 0.0, 0.5)), 1.0), mod(add(mul(v15, 0.0713), mul(v16, 0.2291)), 1.0)); [1, 0])), vector2(0.0, 1.0))"}}
- {id: channels, type: rgba_split, in: {RGBA: pattern}}
- {id: bevel, type: levels, in: {input1: channels.R}, params: {levelinmid: [0.35, 0.35, 0.35, 0.35]}}
- {id: scuffs, type: clouds_3, params: {scale: 6}}
- {id: speckle, type: perlin_noise, params: {scale: 128}}
- {id: surface, type: blend, in: {source: speckle, destination: scuffs}, params: {blendingmode: overlay, opacitymult: 0.6}}
- {id: height_map, type: blend, in: {source: surface, destination: bevel, opacity: channels.R}, params: {blendingmode: add_sub, opacitymult: 0.12}}
- {id: tone, type: blend, in: {source: channels.G, destination: surface}, params: {opacitymult: "=get_float1('variation')"}}
- {id: brick_col, type: gradient, in: {input1: tone}, params: {gradientrgba: [[0, [0.42, 0.18, 0.12]], [0.5, [0.6, 0.3, 0.2]], [1, [0.74, 0.48, 0.34]]]}}
- {id: sand_col, type: gradient, in: {input1: speckle}, params: {gradientrgba: [[0, [0.46, 0.42, 0.36]], [1, [0.66, 0.6, 0.5]]]}}
- {id: base_color, type: blend, in: {source: brick_col, destination: sand_col, opacity: bevel}}
- {id: rough_map, type: levels, in: {input1: surface}, params: {leveloutlow: [0.66, 0.66, 0.66, 0.66], levelouthigh: [0.9, 0.9, 0.9, 0.9]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
