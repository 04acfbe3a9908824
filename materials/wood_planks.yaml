# Wood planks: staggered floor boards of random length offset, each with its own tone and
# grain phase (a pixel processor draws the growth lines per board), fine fibres, dark gaps and
# wear scratches.
# Exposed parameters: `rows` (boards across the tile), `grain` (depth and contrast of the grain),
# `wear` (scratches and lighter worn varnish).
graph: wood_planks
params:
  rows: {type: int, default: 6, min: 2, max: 16, widget: slider, label: Rows}
  grain: {type: float, default: 0.6, min: 0, max: 1, widget: slider, label: Grain}
  wear: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: Wear}
nodes:
- {id: planks, type: tile_generator, params: {x_amount: 2, y_amount: "=get_integer1('rows')", pattern: square, interstice: [0.006, 0, 0.035, 0], position_offset_random: 1, luminance_random: 0.85}}
- {id: plank_mask, type: levels, in: {input1: planks}, params: {levelinhigh: [0.02, 0.02, 0.02, 0.02]}}
- {id: plank_soft, type: blur, in: {input1: plank_mask}, params: {intensity: 0.6}}
- {id: warp_noise, type: fractal_sum_base, params: {roughness: 0.35, min_level: 1, max_level: 5}}
- {id: fibers, type: anisotropic_noise, params: {X_Amount: 6, Y_Amount: 384, Smoothness_Interpolation: 1}}
- {id: grain_lines, type: pixelprocessor, in: {input: planks, "input:1": warp_noise}, params: {colorswitch: false, perpixel: "=v1 = get_float2('$pos'); v2 = samplelum(v1; [0, 0]); min(mul(abs(sub(mul(mod(add(mul(add(swizzle1(v1; 1), add(mul(samplelum(v1; [1, 1]), 0.09), mul(sin(add(mul(swizzle1(v1; 0), 12.566371), mul(v2, 40.0))), 0.005))), mul(get_float1('rows'), 4.0)), mul(v2, 17.0)), 1.0), 2.0), 1.0)), 2.5), 1.0)"}}
- {id: grain_fibers, type: blend, in: {source: fibers, destination: grain_lines}, params: {blendingmode: overlay, opacitymult: 0.7}}
- {id: scratches, type: scratches_1, params: {Pattern_size_width: 60, Pattern_size_height: 900, Grid_Number: 4}}
- {id: height_grain, type: blend, in: {source: grain_fibers, destination: plank_soft}, params: {blendingmode: multiply, opacitymult: "=mul(get_float1('grain'), 0.3)"}}
- {id: height_map, type: blend, in: {source: scratches, destination: height_grain}, params: {blendingmode: subtract, opacitymult: "=mul(get_float1('wear'), 0.15)"}}
- {id: wood_colors, type: gradient, in: {input1: grain_fibers}, params: {gradientrgba: [[0, [0.36, 0.2, 0.1]], [0.55, [0.55, 0.34, 0.18]], [1, [0.66, 0.45, 0.26]]]}}
- {id: board_tint, type: gradient, in: {input1: planks}, params: {gradientrgba: [[0, 0.5], [0.2, [0.34, 0.3, 0.28]], [1, [0.72, 0.62, 0.52]]]}}
- {id: tinted, type: blend, in: {source: board_tint, destination: wood_colors, opacity: plank_mask}, params: {blendingmode: overlay, opacitymult: "=add(0.35, mul(get_float1('grain'), 0.3))"}}
- {id: worn_color, type: uniform, params: {outputcolor: [0.78, 0.62, 0.44, 1]}}
- {id: worn, type: blend, in: {source: worn_color, destination: tinted, opacity: scratches}, params: {opacitymult: "=mul(get_float1('wear'), 0.8)"}}
- {id: gap_color, type: uniform, params: {outputcolor: [0.07, 0.04, 0.02, 1]}}
- {id: base_color, type: blend, in: {source: worn, destination: gap_color, opacity: plank_soft}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 3}}
- {id: rough_base, type: levels, in: {input1: grain_fibers}, params: {leveloutlow: [0.42, 0.42, 0.42, 0.42], levelouthigh: [0.62, 0.62, 0.62, 0.62]}}
- {id: roughness_map, type: blend, in: {source: scratches, destination: rough_base}, params: {blendingmode: add, opacitymult: "=mul(get_float1('wear'), 0.35)"}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: roughness_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
