# Flagstone paving: large irregular slabs (Voronoi cells) with broken edges, each slightly tilted
# (per-slab gradient from a flood fill) and coloured in sandstone tones, mortar joints between.
# Exposed parameters: `slabs` (slabs across the tile), `tilt` (how uneven the slabs sit),
# `joint` (mortar joint width).
graph: stone_flagstone
params:
  slabs: {type: int, default: 4, min: 2, max: 10, widget: slider, label: Slabs}
  tilt: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Tilt}
  joint: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Joint}
nodes:
- {id: cells, type: cells_2, params: {scale: "=get_integer1('slabs')", disorder: 0.2, edge_width: "=add(0.03, mul(get_float1('joint'), 0.1))"}}
- {id: breakup, type: clouds_2, params: {scale: 6}}
- {id: broken, type: warp, in: {input1: cells, inputgradient: breakup}, params: {intensity: 0.05}}
- {id: mask, type: histogram_scan, in: {Input_1: broken}, params: {Position: 0.5, Contrast: 0.9}}
- {id: fill, type: flood_fill, in: {mask: mask}}
- {id: slope, type: flood_fill_to_gradient_2, in: {input: fill.output}, params: {angle_variation: 1}}
- {id: tone, type: flood_fill_to_random_grayscale, in: {input: fill.output}}
- {id: tilted, type: blend, in: {source: slope, destination: mask, opacity: mask}, params: {blendingmode: multiply, opacitymult: "=mul(get_float1('tilt'), 0.5)"}}
- {id: edges, type: blur_hq_grayscale, in: {Source: tilted}, params: {Intensity: 1}}
- {id: surface, type: fractal_sum_base, params: {roughness: 0.6, min_level: 3}}
- {id: height_map, type: blend, in: {source: surface, destination: edges, opacity: mask}, params: {blendingmode: add_sub, opacitymult: 0.12}}
- {id: slab_col, type: gradient, in: {input1: tone}, params: {gradientrgba: [[0, [0.5, 0.42, 0.34]], [0.35, [0.62, 0.55, 0.45]], [0.7, [0.55, 0.52, 0.5]], [1, [0.7, 0.6, 0.48]]]}}
- {id: surf_col, type: gradient, in: {input1: surface}, params: {gradientrgba: [[0, 0.35], [0.5, 0.5], [1, 0.65]]}}
- {id: slabs_col, type: blend, in: {source: surf_col, destination: slab_col}, params: {blendingmode: overlay, opacitymult: 0.6}}
- {id: mortar_col, type: uniform, params: {outputcolor: [0.42, 0.4, 0.37, 1]}}
- {id: base_color, type: blend, in: {source: slabs_col, destination: mortar_col, opacity: edges}}
- {id: rough_map, type: levels, in: {input1: surface}, params: {leveloutlow: [0.65, 0.65, 0.65, 0.65], levelouthigh: [0.9, 0.9, 0.9, 0.9]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 5}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
