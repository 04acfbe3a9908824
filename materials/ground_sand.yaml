# Desert sand: wind ripples (a sine of a warped coordinate, drawn by a pixel processor), gentle
# dunes from a large noise, fine grain sparkle; pale golden sand.
# Exposed parameters: `ripples` (ripple count across the tile), `wind` (how bent and broken the
# ripples are), `dune` (height of the large dune shapes).
graph: ground_sand
params:
  ripples: {type: int, default: 24, min: 8, max: 48, widget: slider, label: Ripples}
  wind: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Wind}
  dune: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Dune}
nodes:
- {id: bend, type: perlin_noise, params: {scale: 3}}
- {id: ripple, type: pixelprocessor, in: {input: bend}, params: {colorswitch: false, perpixel: "=v1 = get_float2('$pos'); v2 = mod(mul(add(swizzle1(v1; 1), add(mul(sub(samplelum(v1; [0, 1]), 0.5), mul(get_float1('wind'), 0.25)), mul(swizzle1(v1; 0), 0.0))), tofloat(get_integer1('ripples'))), 1.0); mul(v2, v2)"}}
- {id: dunes, type: clouds_3, params: {scale: 2}}
- {id: dune_h, type: levels, in: {input1: dunes}, params: {leveloutlow: [0.2, 0.2, 0.2, 0.2], levelouthigh: [0.8, 0.8, 0.8, 0.8]}}
- {id: shaped, type: blend, in: {source: dune_h, destination: ripple}, params: {blendingmode: add_sub, opacitymult: "=get_float1('dune')"}}
- {id: grain, type: white_noise}
- {id: height_map, type: blend, in: {source: grain, destination: shaped}, params: {blendingmode: add_sub, opacitymult: 0.04}}
- {id: sand_col, type: gradient, in: {input1: dunes}, params: {gradientrgba: [[0, [0.7, 0.55, 0.36]], [1, [0.86, 0.72, 0.5]]]}}
- {id: ripple_shade, type: gradient, in: {input1: ripple}, params: {gradientrgba: [[0, 0.44], [1, 0.56]]}}
- {id: base_color, type: blend, in: {source: ripple_shade, destination: sand_col}, params: {blendingmode: overlay, opacitymult: 0.6}}
- {id: rough_map, type: levels, in: {input1: grain}, params: {leveloutlow: [0.82, 0.82, 0.82, 0.82], levelouthigh: [0.98, 0.98, 0.98, 0.98]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 3}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
