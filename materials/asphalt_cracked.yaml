# Old cracked asphalt: grey, sun-bleached pavement with a network of alligator cracks (a warped
# cell-edge noise), dark tar sealant poured into some cracks and over repair patches, loose grit.
# Exposed parameters: `cracks` (width and depth of the crack network), `crack_scale` (cells of
# the network across), `patches` (tar-sealed repair patches).
graph: asphalt_cracked
params:
  cracks: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Cracks}
  crack_scale: {type: int, default: 6, min: 2, max: 16, widget: slider, label: "Crack Scale"}
  patches: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: Patches}
nodes:
- {id: network, type: cells_2, params: {scale: "=get_integer1('crack_scale')", disorder: 0.3, edge_width: "=add(0.02, mul(get_float1('cracks'), 0.08))"}}
- {id: wobble, type: perlin_noise, params: {scale: 16}}
- {id: network_warped, type: warp, in: {input1: network, inputgradient: wobble}, params: {intensity: 0.3}}
- {id: fine_cracks, type: grunge_map_003}
- {id: crack_map, type: blend, in: {source: fine_cracks, destination: network_warped}, params: {blendingmode: multiply, opacitymult: "=mul(get_float1('cracks'), 0.6)"}}
- {id: grit, type: perlin_noise, params: {scale: 64}}
- {id: grain, type: white_noise}
- {id: pavement, type: blend, in: {source: grain, destination: grit}, params: {blendingmode: overlay, opacitymult: 0.7}}
- {id: cracked, type: blend, in: {source: crack_map, destination: pavement}, params: {blendingmode: multiply}}
- {id: patch_noise, type: clouds_2, params: {scale: 2}}
- {id: patch_mask, type: levels, in: {input1: patch_noise}, params: {levelinlow: "=sub(0.9, mul(get_float1('patches'), 0.4))", levelinhigh: "=sub(0.92, mul(get_float1('patches'), 0.4))"}}
- {id: sealant, type: levels, in: {input1: network_warped}, params: {levelinlow: [0.5, 0.5, 0.5, 0.5], levelinhigh: [0, 0, 0, 0]}}
- {id: sealed_zone, type: levels, in: {input1: patch_noise}, params: {levelinlow: [0.45, 0.45, 0.45, 0.45], levelinhigh: [0.5, 0.5, 0.5, 0.5]}}
- {id: sealed_cracks, type: blend, in: {source: sealed_zone, destination: sealant}, params: {blendingmode: multiply}}
- {id: tar_mask, type: blend, in: {source: patch_mask, destination: sealed_cracks}, params: {blendingmode: max}}
- {id: height_raw, type: levels, in: {input1: cracked}, params: {leveloutlow: [0.1, 0.1, 0.1, 0.1], levelouthigh: [0.7, 0.7, 0.7, 0.7]}}
- {id: tar_level, type: uniform, params: {colorswitch: false, outputcolor: [0.6, 0.6, 0.6, 1]}}
- {id: height_map, type: blend, in: {source: tar_level, destination: height_raw, opacity: tar_mask}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: bleached, type: gradient, in: {input1: pavement}, params: {gradientrgba: [[0, 0.16], [0.6, [0.36, 0.35, 0.34]], [1, [0.52, 0.5, 0.47]]]}}
- {id: crack_dark, type: gradient, in: {input1: crack_map}, params: {gradientrgba: [[0, 0.08], [0.6, 0.7], [1, 1]]}}
- {id: pavement_color, type: blend, in: {source: crack_dark, destination: bleached}, params: {blendingmode: multiply}}
- {id: tar_color, type: uniform, params: {outputcolor: [0.04, 0.04, 0.045, 1]}}
- {id: color_mix, type: blend, in: {source: tar_color, destination: pavement_color, opacity: tar_mask}}
- {id: rough_base, type: uniform, params: {colorswitch: false, outputcolor: [0.92, 0.92, 0.92, 1]}}
- {id: rough_map, type: blend, in: {source: tar_mask, destination: rough_base}, params: {blendingmode: subtract, opacitymult: 0.35}}
- {id: metal_map, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: color_mix}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal_map}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
