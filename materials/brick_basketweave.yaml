# Basketweave brick paving: square blocks of two bricks, alternately horizontal and vertical like
# a woven basket, set in sand joints; worn tops and moss in the joints.
# Exposed parameters: `blocks` (weave blocks across the tile), `moss` (green growth in the
# joints), `wear` (rounded, polished tops).
graph: brick_basketweave
params:
  blocks: {type: int, default: 4, min: 2, max: 8, widget: slider, label: Blocks}
  moss: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: Moss}
  wear: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Wear}
nodes:
- {id: horizontal, type: tile_generator, params: {x_amount: "=get_integer1('blocks')", y_amount: "=mul(get_integer1('blocks'), 2)", pattern: square, interstice: [0.04, 0, 0.08, 0], luminance_random: 0.4}}
- {id: vertical, type: tile_generator, params: {x_amount: "=mul(get_integer1('blocks'), 2)", y_amount: "=get_integer1('blocks')", pattern: square, interstice: [0.08, 0, 0.04, 0], luminance_random: 0.4}}
- {id: weave, type: checker, params: {Tiling: "=div(get_integer1('blocks'), 2)"}}
- {id: bricks, type: blend, in: {source: vertical, destination: horizontal, opacity: weave}}
- {id: mask, type: levels, in: {input1: bricks}, params: {levelinhigh: [0.02, 0.02, 0.02, 0.02]}}
- {id: rounded, type: blur_hq_grayscale, in: {Source: mask}, params: {Intensity: "=add(1.0, mul(get_float1('wear'), 3.0))"}}
- {id: tops, type: levels, in: {input1: rounded}, params: {levelinmid: [0.35, 0.35, 0.35, 0.35], levelinhigh: [0.7, 0.7, 0.7, 0.7]}}
- {id: noise, type: fractal_sum_base, params: {roughness: 0.55, min_level: 2, max_level: 7}}
- {id: height_map, type: blend, in: {source: noise, destination: tops}, params: {blendingmode: add_sub, opacitymult: 0.15}}
- {id: brick_col, type: gradient, in: {input1: bricks}, params: {gradientrgba: [[0, [0.4, 0.34, 0.3]], [0.6, [0.55, 0.3, 0.2]], [1, [0.66, 0.4, 0.28]]]}}
- {id: noise_col, type: gradient, in: {input1: noise}, params: {gradientrgba: [[0, 0.3], [0.5, 0.5], [1, 0.7]]}}
- {id: brick_tex, type: blend, in: {source: noise_col, destination: brick_col}, params: {blendingmode: overlay, opacitymult: 0.5}}
- {id: joint_col, type: gradient, in: {input1: noise}, params: {gradientrgba: [[0, [0.35, 0.3, 0.24]], [1, [0.6, 0.54, 0.44]]]}}
- {id: moss_col, type: gradient, in: {input1: noise}, params: {gradientrgba: [[0, [0.12, 0.2, 0.05]], [1, [0.3, 0.42, 0.12]]]}}
- {id: moss_edge, type: invert_grayscale, in: {Source: rounded}}
- {id: moss_amount, type: levels, in: {input1: moss_edge}, params: {levelinhigh: [0.45, 0.45, 0.45, 0.45]}}
- {id: dry_color, type: blend, in: {source: brick_tex, destination: joint_col, opacity: tops}}
- {id: base_color, type: blend, in: {source: moss_col, destination: dry_color, opacity: moss_amount}, params: {opacitymult: "=get_float1('moss')"}}
- {id: rough_map, type: levels, in: {input1: tops}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: "=sub(0.8, mul(get_float1('wear'), 0.35))", levelouthigh: [0.95, 0.95, 0.95, 0.95]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
