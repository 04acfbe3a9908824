# End-grain wood blocks: a grid of sawn log ends showing concentric growth rings (a pixel
# processor draws rings around each block's own offset centre, wobbled by noise), radial
# checks, honey-coloured wood.
# Exposed parameters: `blocks` (blocks across the tile), `rings` (growth rings per block),
# `checks` (radial drying cracks).
graph: wood_end_grain
params:
  blocks: {type: int, default: 3, min: 2, max: 6, widget: slider, label: Blocks}
  rings: {type: float, default: 10, min: 4, max: 20, widget: slider, label: Rings}
  checks: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Checks}
nodes:
- {id: wobble, type: perlin_noise, params: {scale: 16}}
- {id: ring_map, type: pixelprocessor, in: {input: wobble}, params: {colorswitch: false, perpixel: "=v1 = get_float2('$pos'); v2 = mulscalar(v1, tofloat(get_integer1('blocks'))); v3 = floor(v2); v4 = sub(sub(sub(v2, v3), [0.5, 0.5]), mulscalar(vector2(sin(add(mul(swizzle1(v3; 0), 2.1), mul(swizzle1(v3; 1), 1.3))), cos(add(mul(swizzle1(v3; 0), 1.7), mul(swizzle1(v3; 1), 2.9)))), 0.18)); min(mul(abs(sub(mul(mod(mul(add(sqrt(dot(v4, v4)), mul(sub(samplelum(v1; [0, 1]), 0.5), 0.04)), get_float1('rings')), 1.0), 2.0), 1.0)), 1.6), 1.0)"}}
- {id: block_grid, type: tile_generator, params: {x_amount: "=get_integer1('blocks')", y_amount: "=get_integer1('blocks')", pattern: square, interstice: [0.02, 0, 0.02, 0]}}
- {id: cracks, type: grunge_map_003, params: {contrast: 0.7}}
- {id: crack_lines, type: invert_grayscale, in: {Source: cracks}}
- {id: faces, type: blend, in: {source: ring_map, destination: block_grid}, params: {blendingmode: multiply, opacitymult: 0.25}}
- {id: height_map, type: blend, in: {source: crack_lines, destination: faces}, params: {blendingmode: subtract, opacitymult: "=mul(get_float1('checks'), 0.6)"}}
- {id: wood_col, type: gradient, in: {input1: ring_map}, params: {gradientrgba: [[0, [0.42, 0.24, 0.1]], [0.6, [0.68, 0.46, 0.24]], [1, [0.76, 0.56, 0.32]]]}}
- {id: dark_col, type: uniform, params: {outputcolor: [0.12, 0.07, 0.03, 1]}}
- {id: checked, type: blend, in: {source: dark_col, destination: wood_col, opacity: crack_lines}, params: {opacitymult: "=get_float1('checks')"}}
- {id: base_color, type: blend, in: {source: checked, destination: dark_col, opacity: block_grid}}
- {id: rough_map, type: levels, in: {input1: ring_map}, params: {leveloutlow: [0.55, 0.55, 0.55, 0.55], levelouthigh: [0.8, 0.8, 0.8, 0.8]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 3}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
