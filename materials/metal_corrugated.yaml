# Corrugated galvanised sheet: sine corrugations from a pixel processor (an integer number of
# ridges so it tiles), a zinc spangle of large crystals, and grime and rust run-off collecting in
# the troughs.
# Exposed parameters: `ridges` (corrugations across the sheet), `grime` (dirt and rust in the
# troughs), `spangle` (visibility of the zinc crystals).
graph: metal_corrugated
params:
  ridges: {type: int, default: 8, min: 2, max: 32, widget: slider, label: Ridges}
  grime: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Grime}
  spangle: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Spangle}
nodes:
- {id: waves, type: pixelprocessor, params: {colorswitch: false, perpixel: "=add(mul(sin(mul(swizzle1(get_float2('$pos'); 0), mul(tofloat(get_integer1('ridges')), 6.2831855))), 0.5), 0.5)"}}
- {id: dents, type: clouds_2, params: {scale: 2}}
- {id: sheet, type: blend, in: {source: dents, destination: waves}, params: {blendingmode: add_sub, opacitymult: 0.08}}
- {id: crystals, type: cells_4, params: {scale: 20}}
- {id: runoff, type: dirt_5}
- {id: trough, type: levels, in: {input1: waves}, params: {levelinlow: [0.6, 0.6, 0.6, 0.6], levelinhigh: [0, 0, 0, 0]}}
- {id: grime_noise, type: blend, in: {source: runoff, destination: dents}, params: {blendingmode: multiply}}
- {id: grime_levels, type: levels, in: {input1: grime_noise}, params: {levelinhigh: "=sub(1.0, mul(get_float1('grime'), 0.8))"}}
- {id: grime_mask, type: blend, in: {source: trough, destination: grime_levels}, params: {blendingmode: multiply, opacitymult: "=get_float1('grime')"}}
- {id: height_map, type: blend, in: {source: grime_mask, destination: sheet}, params: {blendingmode: add, opacitymult: 0.04}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 8}}
- {id: zinc, type: gradient, in: {input1: crystals}, params: {gradientrgba: [[0, [0.6, 0.62, 0.64]], [1, [0.78, 0.8, 0.82]]]}}
- {id: zinc_flat, type: uniform, params: {outputcolor: [0.7, 0.72, 0.74, 1]}}
- {id: zinc_mix, type: blend, in: {source: zinc, destination: zinc_flat}, params: {opacitymult: "=get_float1('spangle')"}}
- {id: grime_color, type: gradient, in: {input1: runoff}, params: {gradientrgba: [[0, [0.18, 0.14, 0.1]], [1, [0.45, 0.25, 0.12]]]}}
- {id: color_mix, type: blend, in: {source: grime_color, destination: zinc_mix, opacity: grime_mask}}
- {id: spangle_rough, type: levels, in: {input1: crystals}, params: {leveloutlow: [0.25, 0.25, 0.25, 0.25], levelouthigh: [0.4, 0.4, 0.4, 0.4]}}
- {id: rough_map, type: blend, in: {source: grime_mask, destination: spangle_rough}, params: {blendingmode: add, opacitymult: 0.6}}
- {id: metal_map, type: invert_grayscale, in: {Source: grime_mask}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
