# Hexagonal floor tiles: a honeycomb of matte stone-coloured hexagons (each cell its own shade
# from a flood fill) in dark grout, with a soft chamfer and a light speckled surface.
# Exposed parameters: `cells` (hexagons across the tile), `grout` (grout width),
# `contrast` (how different neighbouring tiles are).
graph: tiles_hexagonal
params:
  cells: {type: int, default: 8, min: 4, max: 16, widget: slider, label: Cells}
  grout: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Grout}
  contrast: {type: float, default: 0.5, min: 0, max: 1, widget: slider, label: Contrast}
nodes:
- {id: honeycomb, type: alveolus, params: {Tiling: "=get_integer1('cells')", Interstice_Width: 0.1}}
- {id: mask, type: histogram_scan, in: {Input_1: honeycomb}, params: {Position: "=add(0.3, mul(get_float1('grout'), 0.4))", Contrast: 0.9}}
- {id: fill, type: flood_fill, in: {mask: mask}}
- {id: shade, type: flood_fill_to_random_grayscale, in: {input: fill.output}}
- {id: chamfer, type: blur_hq_grayscale, in: {Source: mask}, params: {Intensity: 1.2}}
- {id: speckle, type: white_noise}
- {id: speckle_soft, type: blur, in: {input1: speckle}, params: {intensity: 0.4}}
- {id: height_map, type: blend, in: {source: speckle_soft, destination: chamfer, opacity: mask}, params: {blendingmode: add_sub, opacitymult: 0.05}}
- {id: shade_mix, type: histogram_range, in: {input: shade}, params: {range: "=get_float1('contrast')"}}
- {id: tile_col, type: gradient, in: {input1: shade_mix}, params: {gradientrgba: [[0, [0.5, 0.46, 0.4]], [0.5, [0.72, 0.68, 0.6]], [1, [0.86, 0.83, 0.76]]]}}
- {id: speck_col, type: gradient, in: {input1: speckle_soft}, params: {gradientrgba: [[0, 0.42], [0.5, 0.5], [1, 0.58]]}}
- {id: tile_tex, type: blend, in: {source: speck_col, destination: tile_col}, params: {blendingmode: overlay, opacitymult: 0.5}}
- {id: grout_col, type: uniform, params: {outputcolor: [0.16, 0.15, 0.14, 1]}}
- {id: base_color, type: blend, in: {source: tile_tex, destination: grout_col, opacity: chamfer}}
- {id: rough_map, type: levels, in: {input1: speckle_soft}, params: {leveloutlow: [0.55, 0.55, 0.55, 0.55], levelouthigh: [0.75, 0.75, 0.75, 0.75]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 4}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
