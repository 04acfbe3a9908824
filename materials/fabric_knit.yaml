# Knitted wool: stockinette V stitches (two tile generators of leaning yarn loops, one per leg of
# each V), plied-yarn fibres and a soft fuzz, in a single yarn colour with per-stitch tension
# variation.
# Exposed parameters: `stitches` (stitches across; rows follow), `lean` (how far each leg of the
# V leans), `fuzz` (stray fibres), `yarn_color`.
graph: fabric_knit
params:
  stitches: {type: int, default: 8, min: 4, max: 48, widget: slider, label: Stitches}
  lean: {type: float, default: 0.07, min: 0, max: 0.125, widget: slider, label: Lean}
  fuzz: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Fuzz}
  yarn_color: {type: float4, default: [0.62, 0.12, 0.12, 1], widget: color, label: "Yarn Color"}
nodes:
- {id: leg_left, type: tile_generator, params: {x_amount: "=get_integer1('stitches')", y_amount: "=mul(get_integer1('stitches'), 2)", pattern: bell, size_mode: scale, pattern_size: [0.55, 1.6], global_offset: "=vector2(div(0.25, tofloat(get_integer1('stitches'))), 0.0)", rotation: "=sub(1.0, get_float1('lean'))", luminance_random: 0.25}}
- {id: leg_right, type: tile_generator, params: {x_amount: "=get_integer1('stitches')", y_amount: "=mul(get_integer1('stitches'), 2)", pattern: bell, size_mode: scale, pattern_size: [0.55, 1.6], global_offset: "=vector2(div(0.75, tofloat(get_integer1('stitches'))), 0.0)", rotation: "=get_float1('lean')", luminance_random: 0.25}}
- {id: stitches_vs, type: blend, in: {source: leg_left, destination: leg_right}, params: {blendingmode: max}}
- {id: ply, type: anisotropic_noise, params: {X_Amount: 64, Y_Amount: 16, rotate: true}}
- {id: ply_warped, type: warp, in: {input1: ply, inputgradient: stitches_vs}, params: {intensity: 2}}
- {id: yarn, type: blend, in: {source: ply_warped, destination: stitches_vs}, params: {blendingmode: multiply, opacitymult: 0.35}}
- {id: fibres, type: fur_2}
- {id: fuzz_layer, type: blend, in: {source: fibres, destination: yarn}, params: {blendingmode: screen, opacitymult: "=mul(get_float1('fuzz'), 0.4)"}}
- {id: height_map, type: blur, in: {input1: fuzz_layer}, params: {intensity: 0.5}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 5}}
- {id: yarn_base, type: uniform, params: {outputcolor: "=get_float4('yarn_color')"}}
- {id: shading, type: gradient, in: {input1: height_map}, params: {gradientrgba: [[0, 0.3], [0.6, 0.85], [1, 1]]}}
- {id: color_mix, type: blend, in: {source: shading, destination: yarn_base}, params: {blendingmode: multiply}}
- {id: rough_map, type: levels, in: {input1: fuzz_layer}, params: {leveloutlow: [0.95, 0.95, 0.95, 0.95], levelouthigh: [0.8, 0.8, 0.8, 0.8]}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
