# Quilted (diamond-tufted) leather upholstery: a pixel processor lays out puffy diamond cushions
# on a 45-degree grid (an integer count so it tiles), a second one draws the dashed stitching
# along the seams; smooth grain on top, deeper dye and more roughness in the seams.
# Exposed parameters: `quilts` (diamonds across), `puffiness` (cushion relief), `stitch_length`
# (dashes per diamond edge), `leather_color`.
graph: leather_quilted
params:
  quilts: {type: int, default: 4, min: 1, max: 12, widget: slider, label: Quilts}
  puffiness: {type: float, default: 0.6, min: 0.125, max: 1, widget: slider, label: Puffiness}
  stitch_length: {type: int, default: 10, min: 4, max: 24, widget: slider, label: "Stitches per Edge"}
  leather_color: {type: float4, default: [0.3, 0.05, 0.06, 1], widget: color, label: "Leather Color"}
nodes:
- {id: cushions, type: pixelprocessor, params: {colorswitch: false, perpixel: "=v1 = get_float2('$pos'); v2 = tofloat(get_integer1('quilts')); v3 = mul(add(swizzle1(v1; 0), swizzle1(v1; 1)), v2); v4 = mul(sub(swizzle1(v1; 0), swizzle1(v1; 1)), v2); v5 = sub(v3, floor(v3)); v6 = sub(v4, floor(v4)); exp(mul(log(mul(mul(4.0, mul(v5, sub(1.0, v5))), mul(4.0, mul(v6, sub(1.0, v6))))), get_float1('puffiness')))"}}
- {id: stitches, type: pixelprocessor, params: {colorswitch: false, perpixel: "=v1 = get_float2('$pos'); v2 = tofloat(get_integer1('quilts')); v3 = mul(add(swizzle1(v1; 0), swizzle1(v1; 1)), v2); v4 = mul(sub(swizzle1(v1; 0), swizzle1(v1; 1)), v2); v5 = abs(sub(sub(v3, floor(v3)), 0.5)); v6 = abs(sub(sub(v4, floor(v4)), 0.5)); v7 = tofloat(get_integer1('stitch_length')); max(ifelse(and(gt(v5, 0.44), lr(v5, 0.47)), ifelse(gt(sin(mul(v4, mul(v7, 6.2831855))), 0.0), 1.0, 0.0), 0.0), ifelse(and(gt(v6, 0.44), lr(v6, 0.47)), ifelse(gt(sin(mul(v3, mul(v7, 6.2831855))), 0.0), 1.0, 0.0), 0.0))"}}
- {id: grain, type: cells_3, params: {scale: 32, hardness: 0.3}}
- {id: wrinkles, type: directional_noise, params: {scale: 16, angle_random: 1}}
- {id: surface, type: blend, in: {source: grain, destination: cushions}, params: {blendingmode: add_sub, opacitymult: 0.02}}
- {id: wrinkled, type: blend, in: {source: wrinkles, destination: surface}, params: {blendingmode: add_sub, opacitymult: 0.04}}
- {id: height_map, type: blend, in: {source: stitches, destination: wrinkled}, params: {blendingmode: subtract, opacitymult: 0.08}}
- {id: height_soft, type: blur, in: {input1: height_map}, params: {intensity: 0.5}}
- {id: normal_map, type: normal, in: {input1: height_soft}, params: {intensity: 5}}
- {id: hide, type: uniform, params: {outputcolor: "=get_float4('leather_color')"}}
- {id: seam_shade, type: gradient, in: {input1: cushions}, params: {gradientrgba: [[0, 0.25], [0.4, 0.8], [1, 1.15]]}}
- {id: shaded, type: blend, in: {source: seam_shade, destination: hide}, params: {blendingmode: multiply}}
- {id: thread, type: uniform, params: {outputcolor: [0.75, 0.68, 0.55, 1]}}
- {id: color_mix, type: blend, in: {source: thread, destination: shaded, opacity: stitches}}
- {id: rough_cushion, type: levels, in: {input1: cushions}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.35, 0.35, 0.35, 0.35], levelouthigh: [0.65, 0.65, 0.65, 0.65]}}
- {id: rough_map, type: blend, in: {source: stitches, destination: rough_cushion}, params: {blendingmode: max, opacitymult: 0.85}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_soft}}
