# Stylized candy: a peppermint-style swirl of coloured and white sugar bands (stripes twisted by
# a swirl transform), slightly raised glossy bands, sugar crystal sparkle and a soft hand-painted
# shading ramp.
# Exposed parameters: `bands` (number of stripes), `twist` (how much the swirl turns),
# `candy_color`.
graph: stylized_candy
params:
  bands: {type: int, default: 8, min: 2, max: 24, widget: slider, label: Bands}
  twist: {type: float, default: 4, min: 0, max: 12, widget: slider, label: Twist}
  candy_color: {type: float4, default: [0.85, 0.1, 0.25, 1], widget: color, label: "Candy Color"}
nodes:
- {id: stripes_base, type: stripes, params: {Stripes: "=get_integer1('bands')", Softness: 0.4, Shift: 0}}
- {id: swirled, type: swirl_grayscale, in: {input: stripes_base}, params: {amount: "=get_float1('twist')", matrix22: [1, 0, 0, 1]}}
- {id: band_soft, type: blur, in: {input1: swirled}, params: {intensity: 1}}
- {id: sugar, type: white_noise}
- {id: sparkle, type: levels, in: {input1: sugar}, params: {levelinlow: [0.96, 0.96, 0.96, 0.96]}}
- {id: wobble, type: perlin_noise, params: {scale: 8}}
- {id: candy_body, type: blend, in: {source: wobble, destination: band_soft}, params: {blendingmode: add_sub, opacitymult: 0.1}}
- {id: height_map, type: levels, in: {input1: candy_body}, params: {leveloutlow: [0.35, 0.35, 0.35, 0.35], levelouthigh: [0.65, 0.65, 0.65, 0.65]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 3}}
- {id: candy, type: uniform, params: {outputcolor: "=get_float4('candy_color')"}}
- {id: cream, type: uniform, params: {outputcolor: [0.97, 0.93, 0.9, 1]}}
- {id: bands_color, type: blend, in: {source: candy, destination: cream, opacity: band_soft}}
- {id: paint_ramp, type: gradient, in: {input1: wobble}, params: {gradientrgba: [[0, 0.85], [1, 1.05]]}}
- {id: painted, type: blend, in: {source: paint_ramp, destination: bands_color}, params: {blendingmode: multiply}}
- {id: sparkle_color, type: uniform, params: {outputcolor: [1, 1, 1, 1]}}
- {id: color_mix, type: blend, in: {source: sparkle_color, destination: painted, opacity: sparkle}, params: {opacitymult: 0.6}}
- {id: rough_map, type: levels, in: {input1: band_soft}, params: {leveloutlow: [0.12, 0.12, 0.12, 0.12], levelouthigh: [0.2, 0.2, 0.2, 0.2]}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
