# Burlap (hessian): a coarse, loose plain weave of jute (the mesh pattern warped by clouds so the
# threads wander), hairy fibres, dark gaps between threads and uneven natural colour.
# Exposed parameters: `threads` (weave tiling), `looseness` (how much the threads wander and the
# gaps open), `hairiness` (stray fibres).
graph: fabric_burlap
params:
  threads: {type: int, default: 16, min: 4, max: 40, widget: slider, label: Threads}
  looseness: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Looseness}
  hairiness: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Hairiness}
nodes:
- {id: weave, type: mesh_1, params: {Tiling: "=get_integer1('threads')"}}
- {id: wander, type: clouds_3, params: {scale: 4}}
- {id: wander_soft, type: blur, in: {input1: wander}, params: {intensity: 8}}
- {id: weave_warped, type: warp, in: {input1: weave, inputgradient: wander_soft}, params: {intensity: "=mul(get_float1('looseness'), 0.25)"}}
- {id: gaps, type: levels, in: {input1: weave_warped}, params: {levelinlow: "=mul(get_float1('looseness'), 0.35)"}}
- {id: jute_fibres, type: fibers_1}
- {id: threads_fibrous, type: blend, in: {source: jute_fibres, destination: gaps}, params: {blendingmode: overlay, opacitymult: 0.12}}
- {id: hairs, type: blend, in: {source: jute_fibres, destination: threads_fibrous}, params: {blendingmode: screen, opacitymult: "=mul(get_float1('hairiness'), 0.2)"}}
- {id: height_map, type: blur, in: {input1: hairs}, params: {intensity: 0.5}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: tone, type: clouds_2, params: {scale: 3}}
- {id: jute_color, type: gradient, in: {input1: height_map}, params: {gradientrgba: [[0, [0.08, 0.06, 0.04]], [0.3, [0.36, 0.26, 0.15]], [0.7, [0.56, 0.43, 0.27]], [1, [0.66, 0.54, 0.36]]]}}
- {id: tone_color, type: gradient, in: {input1: tone}, params: {gradientrgba: [[0, [0.4, 0.36, 0.3]], [1, [0.6, 0.52, 0.42]]]}}
- {id: color_mix, type: blend, in: {source: tone_color, destination: jute_color}, params: {blendingmode: overlay, opacitymult: 0.5}}
- {id: rough_map, type: levels, in: {input1: height_map}, params: {leveloutlow: [1, 1, 1, 1], levelouthigh: [0.85, 0.85, 0.85, 0.85]}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
