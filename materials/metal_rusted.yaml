# Rusted steel: bare steel eaten by rust; a pixel processor builds the rust mask from large
# clouds, pitting and downward drip streaks thresholded by the rust amount; rust is raised,
# flaky, rough and non-metallic, the steel stays smooth and metallic.
# Exposed parameters: `rust` (coverage), `drips` (vertical run-off streaks), `flakiness` (bumpy
# relief of the rust crust).
graph: metal_rusted
params:
  rust: {type: float, default: 0.55, min: 0, max: 1, widget: slider, label: Rust}
  drips: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Drips}
  flakiness: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Flakiness}
nodes:
- {id: patches, type: clouds_2, params: {scale: 3}}
- {id: pitting, type: dirt_4, params: {scale: 2}}
- {id: streaks, type: dirt_5}
- {id: rust_mask, type: pixelprocessor, in: {input: patches, "input:1": pitting, "input:2": streaks}, params: {colorswitch: false, perpixel: "=v1 = get_float2('$pos'); min(max(div(sub(add(add(samplelum(v1; [0, 1]), mul(samplelum(v1; [1, 1]), 0.3)), mul(samplelum(v1; [2, 1]), mul(get_float1('drips'), 0.5))), sub(1.25, mul(get_float1('rust'), 1.1))), 0.12), 0.0), 1.0)"}}
- {id: mask_soft, type: blur, in: {input1: rust_mask}, params: {intensity: 0.8}}
- {id: flakes, type: cells_4, params: {scale: 48}}
- {id: grain, type: perlin_noise, params: {scale: 40}}
- {id: crust, type: blend, in: {source: flakes, destination: grain}, params: {blendingmode: overlay, opacitymult: 0.6}}
- {id: crust_relief, type: blend, in: {source: crust, destination: mask_soft}, params: {blendingmode: multiply, opacitymult: "=get_float1('flakiness')"}}
- {id: steel_noise, type: clouds_1, params: {scale: 6}}
- {id: height_base, type: levels, in: {input1: steel_noise}, params: {leveloutlow: [0.28, 0.28, 0.28, 0.28], levelouthigh: [0.32, 0.32, 0.32, 0.32]}}
- {id: rust_raise, type: blend, in: {source: crust_relief, destination: height_base, opacity: mask_soft}, params: {blendingmode: add, opacitymult: 0.5}}
- {id: height_map, type: blend, in: {source: mask_soft, destination: rust_raise}, params: {blendingmode: add, opacitymult: 0.15}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: rust_color, type: gradient, in: {input1: crust}, params: {gradientrgba: [[0, [0.16, 0.06, 0.03]], [0.45, [0.42, 0.16, 0.05]], [0.75, [0.62, 0.3, 0.1]], [1, [0.72, 0.45, 0.2]]]}}
- {id: steel_color, type: gradient, in: {input1: steel_noise}, params: {gradientrgba: [[0, [0.4, 0.4, 0.41]], [1, [0.5, 0.5, 0.52]]]}}
- {id: color_mix, type: blend, in: {source: rust_color, destination: steel_color, opacity: mask_soft}}
- {id: rough_map, type: levels, in: {input1: mask_soft}, params: {leveloutlow: [0.42, 0.42, 0.42, 0.42], levelouthigh: [0.92, 0.92, 0.92, 0.92]}}
- {id: metal_map, type: invert_grayscale, in: {Source: mask_soft}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
