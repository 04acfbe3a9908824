# Tree bark: deep vertical furrows between rough plates (vertically stretched cells warped by
# noise), lichen-grey ridges over dark brown crevices, coarse fibrous detail.
# Exposed parameters: `furrows` (plates across the tile), `depth` (furrow depth and contrast),
# `lichen` (grey-green lichen on the ridges).
graph: wood_bark
params:
  furrows: {type: int, default: 6, min: 3, max: 12, widget: slider, label: Furrows}
  depth: {type: float, default: 0.6, min: 0, max: 1, widget: slider, label: Depth}
  lichen: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: Lichen}
nodes:
- {id: plates, type: cells_1, params: {scale: "=get_integer1('furrows')", disorder: 0.2}}
- {id: stretched, type: transformation, in: {input1: plates}, params: {matrix22: [2, 0, 0, 1]}}
- {id: streaks, type: directional_noise, params: {scale: 12, angle: 0.25, angle_random: 0.03}}
- {id: warped, type: warp, in: {input1: stretched, inputgradient: streaks}, params: {intensity: 0.08}}
- {id: ridges, type: levels, in: {input1: warped}, params: {levelinlow: "=mul(get_float1('depth'), 0.3)", levelinmid: [0.4, 0.4, 0.4, 0.4]}}
- {id: fibres, type: wood_fibers_2}
- {id: height_map, type: blend, in: {source: fibres, destination: ridges}, params: {blendingmode: multiply, opacitymult: 0.35}}
- {id: bark_col, type: gradient, in: {input1: height_map}, params: {gradientrgba: [[0, [0.07, 0.05, 0.04]], [0.4, [0.24, 0.17, 0.12]], [0.8, [0.42, 0.35, 0.28]], [1, [0.52, 0.48, 0.42]]]}}
- {id: lichen_spots, type: bnw_spots_2, params: {scale: 4}}
- {id: lichen_mask, type: blend, in: {source: lichen_spots, destination: ridges}, params: {blendingmode: multiply}}
- {id: lichen_col, type: uniform, params: {outputcolor: [0.55, 0.6, 0.48, 1]}}
- {id: base_color, type: blend, in: {source: lichen_col, destination: bark_col, opacity: lichen_mask}, params: {opacitymult: "=get_float1('lichen')"}}
- {id: rough_map, type: levels, in: {input1: fibres}, params: {leveloutlow: [0.75, 0.75, 0.75, 0.75], levelouthigh: [0.95, 0.95, 0.95, 0.95]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 7}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
