# Cushion moss: soft clumps (low-frequency clouds) covered in fine fronds (fur noise), deep dark
# crevices between the clumps, bright yellow-green tips and drier brown patches.
# Exposed parameters: `clump_scale` (clumps across), `dryness` (brown, dried-out patches),
# `frond_detail` (strength of the fine frond texture).
graph: organic_moss
params:
  clump_scale: {type: int, default: 14, min: 4, max: 32, widget: slider, label: "Clump Scale"}
  dryness: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: Dryness}
  frond_detail: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: "Frond Detail"}
nodes:
- {id: clumps, type: gaussian_noise, params: {scale: "=get_integer1('clump_scale')", disorder: 0.4}}
- {id: lumps, type: clouds_3, params: {scale: 4}}
- {id: body, type: blend, in: {source: lumps, destination: clumps}, params: {blendingmode: overlay, opacitymult: 0.6}}
- {id: fronds, type: fur_1}
- {id: fronds_soft, type: blur, in: {input1: fronds}, params: {intensity: 0.5}}
- {id: fuzz, type: white_noise}
- {id: fronded, type: blend, in: {source: fronds_soft, destination: body}, params: {blendingmode: add_sub, opacitymult: "=mul(get_float1('frond_detail'), 0.5)"}}
- {id: height_map, type: blend, in: {source: fuzz, destination: fronded}, params: {blendingmode: add_sub, opacitymult: 0.08}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: green, type: gradient, in: {input1: height_map}, params: {gradientrgba: [[0, [0.02, 0.03, 0.01]], [0.2, [0.08, 0.16, 0.03]], [0.55, [0.25, 0.4, 0.08]], [1, [0.5, 0.6, 0.18]]]}}
- {id: dry, type: gradient, in: {input1: height_map}, params: {gradientrgba: [[0, [0.04, 0.03, 0.02]], [0.4, [0.22, 0.17, 0.08]], [1, [0.52, 0.44, 0.24]]]}}
- {id: dry_patches, type: clouds_2, params: {scale: 2}}
- {id: dry_mask, type: levels, in: {input1: dry_patches}, params: {levelinlow: "=sub(0.9, mul(get_float1('dryness'), 0.6))", levelinhigh: "=sub(1.0, mul(get_float1('dryness'), 0.5))"}}
- {id: color_mix, type: blend, in: {source: dry, destination: green, opacity: dry_mask}}
- {id: rough_map, type: levels, in: {input1: height_map}, params: {leveloutlow: [0.98, 0.98, 0.98, 0.98], levelouthigh: [0.82, 0.82, 0.82, 0.82]}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
