# Stylized lava: dark basalt crust plates (a warped cell noise) floating on molten rock; the
# cracks between plates glow from white-yellow at their core to deep red at the crust edge
# (a blurred crack mask through a heat gradient), cool purple highlights on the crust.
# Exposed parameters: `crust_scale` (plates across), `crack_width`, `heat` (how far the glow
# spreads onto the crust).
graph: stylized_lava
params:
  crust_scale: {type: int, default: 5, min: 2, max: 12, widget: slider, label: "Crust Scale"}
  crack_width: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: "Crack Width"}
  heat: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Heat}
nodes:
- {id: plates, type: cells_2, params: {scale: "=get_integer1('crust_scale')", disorder: 0.5, edge_width: "=add(0.04, mul(get_float1('crack_width'), 0.12))"}}
- {id: flow, type: fluid}
- {id: plates_warped, type: warp, in: {input1: plates, inputgradient: flow}, params: {intensity: 0.4}}
- {id: crust_mask, type: levels, in: {input1: plates_warped}, params: {levelinlow: [0.2, 0.2, 0.2, 0.2], levelinhigh: [0.35, 0.35, 0.35, 0.35]}}
- {id: crust_bumps, type: crystal_2, params: {scale: 3}}
- {id: crust_relief, type: blend, in: {source: crust_bumps, destination: crust_mask}, params: {blendingmode: multiply, opacitymult: 0.4}}
- {id: height_map, type: blur, in: {input1: crust_relief}, params: {intensity: 1}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: cracks, type: invert_grayscale, in: {Source: crust_mask}}
- {id: glow_spread, type: blur, in: {input1: cracks}, params: {intensity: "=add(2.0, mul(get_float1('heat'), 14.0))"}}
- {id: heat_field, type: levels, in: {input1: glow_spread}, params: {levelinhigh: [0.8, 0.8, 0.8, 0.8]}}
- {id: molten, type: gradient, in: {input1: heat_field}, params: {gradientrgba: [[0, [0.08, 0.05, 0.09]], [0.25, [0.45, 0.04, 0.02]], [0.6, [0.95, 0.35, 0.02]], [0.85, [1, 0.75, 0.15]], [1, [1, 0.95, 0.6]]]}}
- {id: crust_paint, type: gradient, in: {input1: crust_bumps}, params: {gradientrgba: [[0, [0.06, 0.05, 0.08]], [0.7, [0.14, 0.12, 0.18]], [1, [0.3, 0.24, 0.36]]]}}
- {id: crust_glow, type: blend, in: {source: molten, destination: crust_paint}, params: {blendingmode: screen, opacitymult: "=mul(get_float1('heat'), 0.8)"}}
- {id: color_mix, type: blend, in: {source: molten, destination: crust_glow, opacity: cracks}}
- {id: rough_map, type: levels, in: {input1: crust_mask}, params: {leveloutlow: [0.3, 0.3, 0.3, 0.3], levelouthigh: [0.9, 0.9, 0.9, 0.9]}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
