# Old brick wall with thick lime grout: weathered, rounded bricks of mixed reds sunk deep into a
# wide, crumbling off-white lime mortar that bulges out of the joints (a height blend of bricks
# and grout), efflorescence salts on the bricks.
# Exposed parameters: `grout` (how far the grout covers the bricks), `erosion` (rounding and
# crumbling of the bricks), `salts` (white efflorescence).
graph: brick_old_grout
params:
  grout: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Grout}
  erosion: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Erosion}
  salts: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: Salts}
nodes:
- {id: bricks, type: brick_3}
- {id: crumble, type: grunge_map_004, params: {contrast: 0.3}}
- {id: eroded, type: blend, in: {source: crumble, destination: bricks}, params: {blendingmode: multiply, opacitymult: "=mul(get_float1('erosion'), 0.5)"}}
- {id: grout_noise, type: clouds_2, params: {scale: 8}}
- {id: grout_h, type: levels, in: {input1: grout_noise}, params: {leveloutlow: "=add(0.2, mul(get_float1('grout'), 0.35))", levelouthigh: "=add(0.4, mul(get_float1('grout'), 0.35))"}}
- {id: wall, type: height_blend, in: {height_top: grout_h, height_bottom: eroded}, params: {contrast: 0.8}}
- {id: brick_col, type: gradient, in: {input1: bricks}, params: {gradientrgba: [[0, [0.3, 0.14, 0.1]], [0.5, [0.5, 0.24, 0.16]], [1, [0.62, 0.34, 0.24]]]}}
- {id: salt_map, type: dirt_5}
- {id: salt_col, type: uniform, params: {outputcolor: [0.85, 0.84, 0.8, 1]}}
- {id: salted, type: blend, in: {source: salt_col, destination: brick_col, opacity: salt_map}, params: {opacitymult: "=get_float1('salts')"}}
- {id: grout_col, type: gradient, in: {input1: grout_noise}, params: {gradientrgba: [[0, [0.62, 0.6, 0.55]], [1, [0.82, 0.8, 0.75]]]}}
- {id: base_color, type: blend, in: {source: grout_col, destination: salted, opacity: wall.height_mask}}
- {id: rough_map, type: levels, in: {input1: grout_noise}, params: {leveloutlow: [0.75, 0.75, 0.75, 0.75], levelouthigh: [0.95, 0.95, 0.95, 0.95]}}
- {id: normal_map, type: normal, in: {input1: wall.blended_height}, params: {intensity: 5}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: wall.blended_height}}
