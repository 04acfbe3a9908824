# Checkerboard floor: polished black and white stone tiles in a checker, each tile with faint
# veining (warped noise bands), thin grey grout and a few scuff marks.
# Exposed parameters: `tiles` (checker pairs across the tile), `veining` (strength of the
# veins), `scuffs` (dull scuff marks on the polish).
graph: tiles_checkerboard
params:
  tiles: {type: int, default: 4, min: 2, max: 8, widget: slider, label: Tiles}
  veining: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Veining}
  scuffs: {type: float, default: 0.3, min: 0, max: 1, widget: slider, label: Scuffs}
nodes:
- {id: board, type: checker, params: {Tiling: "=get_integer1('tiles')"}}
- {id: grout_grid, type: tile_generator, params: {x_amount: "=mul(get_integer1('tiles'), 2)", y_amount: "=mul(get_integer1('tiles'), 2)", pattern: square, interstice: [0.03, 0, 0.03, 0]}}
- {id: vein_src, type: fractal_sum_base, params: {min_level: 2, max_level: 6}}
- {id: veins, type: histogram_select, in: {input: vein_src}, params: {range: "=add(0.015, mul(get_float1('veining'), 0.05))"}}
- {id: tile_col, type: gradient, in: {input1: board}, params: {gradientrgba: [[0, [0.06, 0.06, 0.07]], [1, [0.88, 0.87, 0.85]]]}}
- {id: vein_col, type: uniform, params: {outputcolor: [0.5, 0.5, 0.5, 1]}}
- {id: veined, type: blend, in: {source: vein_col, destination: tile_col, opacity: veins}, params: {opacitymult: "=mul(get_float1('veining'), 0.6)"}}
- {id: grout_col, type: uniform, params: {outputcolor: [0.45, 0.45, 0.44, 1]}}
- {id: base_color, type: blend, in: {source: veined, destination: grout_col, opacity: grout_grid}}
- {id: height_map, type: levels, in: {input1: grout_grid}, params: {leveloutlow: [0.3, 0.3, 0.3, 0.3], levelouthigh: [0.6, 0.6, 0.6, 0.6]}}
- {id: scuff_map, type: scratches_1, params: {Pattern_size_width: 300, Pattern_size_height: 500}}
- {id: polish, type: levels, in: {input1: grout_grid}, params: {levelinlow: [1, 1, 1, 1], levelinhigh: [0, 0, 0, 0], leveloutlow: [0.08, 0.08, 0.08, 0.08], levelouthigh: [0.8, 0.8, 0.8, 0.8]}}
- {id: rough_map, type: blend, in: {source: scuff_map, destination: polish}, params: {blendingmode: add, opacitymult: "=mul(get_float1('scuffs'), 0.5)"}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 3}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
