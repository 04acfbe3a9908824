# Flemish-bond brick wall: every course alternates long stretchers and short headers, the headers
# centred on the stretchers below and fired darker; rough sandy faces and slightly sunken mortar.
# Exposed parameters: `courses` (brick courses across the tile), `header_tone` (how much darker the
# headers are), `wear` (chipped edges and sand erosion).
graph: brick_flemish
params:
  courses: {type: int, default: 10, min: 4, max: 20, widget: slider, label: Courses}
  header_tone: {type: float, default: 0.6, min: 0, max: 1, widget: slider, label: "Header tone"}
  wear: {type: float, default: 0.4, min: 0, max: 1, widget: slider, label: Wear}
nodes:
- {id: courses_map, type: tile_generator, params: {x_amount: "=mul(div(get_integer1('courses'), 2), 2)", y_amount: "=get_integer1('courses')", pattern: square, middle_size: [0.667, 0.5], interstice: [0.05, 0, 0.08, 0], position_offset: 1, luminance_random: 0.5}}
- {id: headers, type: tile_generator, params: {x_amount: "=mul(div(get_integer1('courses'), 2), 2)", y_amount: "=get_integer1('courses')", pattern: square, middle_size: [0.667, 0.5], interstice: [0.05, 0, 0.08, 0], position_offset: 1, vertical_mask: true, invert_mask: true}}
- {id: mask, type: levels, in: {input1: courses_map}, params: {levelinhigh: [0.02, 0.02, 0.02, 0.02]}}
- {id: sand, type: bnw_spots_1, params: {scale: 32, roughness: 0.9}}
- {id: chips, type: grunge_map_004, params: {contrast: 0.4}}
- {id: edges, type: blur_hq_grayscale, in: {Source: mask}, params: {Intensity: 1.5}}
- {id: chipped, type: blend, in: {source: chips, destination: edges}, params: {blendingmode: multiply, opacitymult: "=mul(get_float1('wear'), 0.6)"}}
- {id: bevel, type: levels, in: {input1: chipped}, params: {levelinlow: [0.3, 0.3, 0.3, 0.3], levelinhigh: [0.8, 0.8, 0.8, 0.8], leveloutlow: [0.1, 0.1, 0.1, 0.1]}}
- {id: height_map, type: blend, in: {source: sand, destination: bevel, opacity: mask}, params: {blendingmode: add_sub, opacitymult: "=add(0.06, mul(get_float1('wear'), 0.12))"}}
- {id: stretcher_col, type: gradient, in: {input1: courses_map}, params: {gradientrgba: [[0, [0.45, 0.2, 0.12]], [0.6, [0.62, 0.3, 0.18]], [1, [0.72, 0.42, 0.28]]]}}
- {id: header_col, type: uniform, params: {outputcolor: [0.2, 0.1, 0.08, 1]}}
- {id: brick_col, type: blend, in: {source: header_col, destination: stretcher_col, opacity: headers}, params: {blendingmode: multiply, opacitymult: "=get_float1('header_tone')"}}
- {id: sand_col, type: gradient, in: {input1: sand}, params: {gradientrgba: [[0, [0.3, 0.2, 0.16]], [0.5, 0.5], [1, [0.8, 0.7, 0.6]]]}}
- {id: faces_col, type: blend, in: {source: sand_col, destination: brick_col}, params: {blendingmode: overlay, opacitymult: 0.3}}
- {id: mortar_col, type: uniform, params: {outputcolor: [0.62, 0.6, 0.55, 1]}}
- {id: base_color, type: blend, in: {source: faces_col, destination: mortar_col, opacity: bevel}}
- {id: rough_map, type: levels, in: {input1: sand}, params: {leveloutlow: [0.72, 0.72, 0.72, 0.72], levelouthigh: [0.92, 0.92, 0.92, 0.92]}}
- {id: normal_map, type: normal, in: {input1: height_map}, params: {intensity: 5}}
- {id: metal, type: uniform, params: {colorswitch: false}}
- {id: basecolor, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: base_color}}
- {id: normal, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_map}}
- {id: roughness, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: rough_map}}
- {id: metallic, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: metal}}
- {id: height, type: output, usage: height, identifier: height, in: {inputNodeOutput: height_map}}
