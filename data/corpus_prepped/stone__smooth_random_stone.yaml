graph: smooth_random_stone
base_params: {outputsize: {absolute: [7, 7]}}
nodes:
- {id: concrete_044_1, type: "sbs://materials/pbr/concrete_044.sbs/concrete_044", interface: {package: "sbs://materials/pbr/concrete_044.sbs", graph: concrete_044, outputs: {diffuse: color, basecolor: color, normal: color, specular: color, glossiness: gray, roughness: gray, metallic: gray, ambient_occlusion: gray, height: gray}}, params: {outputsize: {relative_to_parent: [-1, -1]}, randomseed: 2}}
- {id: concrete_044_2, type: "sbs://materials/pbr/concrete_044.sbs/concrete_044", params: {outputsize: {relative_to_parent: [-1, -1]}, randomseed: 3}}
- {id: shape_1, type: shape, params: {Size_xy: [0.85, 0.85]}}
- {id: grunge_map_001_1, type: grunge_map_001}
- {id: blur_hq_grayscale_1, type: blur_hq_grayscale, in: {Source: shape_1}, params: {Intensity: 27.01}}
- {id: blend_2, type: blend, in: {source: grunge_map_001_1, destination: blur_hq_grayscale_1}, params: {blendingmode: multiply}}
- {id: blend_3, type: blend, in: {source: blend_2, destination: blur_hq_grayscale_1}, params: {blendingmode: add}}
- {id: blend_4, type: blend, in: {source: concrete_044_2.basecolor, destination: concrete_044_1.basecolor, opacity: blend_3}}
- {id: tile_generator_color_1, type: "sbs://tile_generator_color.sbs/tile_generator_color", interface: {package: "sbs://tile_generator_color.sbs", graph: tile_generator_color, inputs: {Source: variant}, outputs: {TileGenerator_Color: color}, params: {Middle_Size: float2, Nb_X: int, Nb_Y: int, Pattern_Type: int}}, in: {Source: concrete_044_1.basecolor}, params: {Middle_Size: [0, 0], Nb_X: 4, Nb_Y: 4, Pattern_Type: 1, outputsize: [1, 1]}}
- {id: blend_1, type: blend, in: {source: tile_generator_color_1}, params: {maskrectangle: [0, 0.5, 0, 0.5]}}
- {id: tile_generator_color_2, type: "sbs://tile_generator_color.sbs/tile_generator_color", in: {Source: blend_4}, params: {Middle_Size: [0, 0], Nb_X: 4, Nb_Y: 4, Pattern_Type: 1, outputsize: [1, 1]}}
- {id: concrete_044_3, type: "sbs://materials/pbr/concrete_044.sbs/concrete_044", params: {outputsize: {relative_to_parent: [-1, -1]}, randomseed: 4}}
- {id: blend_5, type: blend, in: {source: concrete_044_3.basecolor, destination: concrete_044_1.basecolor, opacity: blend_3}}
- {id: concrete_044_4, type: "sbs://materials/pbr/concrete_044.sbs/concrete_044", params: {outputsize: {relative_to_parent: [-1, -1]}, randomseed: 10}}
- {id: blend_6, type: blend, in: {source: concrete_044_4.basecolor, destination: concrete_044_1.basecolor, opacity: blend_3}}
- {id: tile_generator_color_3, type: "sbs://tile_generator_color.sbs/tile_generator_color", in: {Source: blend_5}, params: {Middle_Size: [0, 0], Nb_X: 4, Nb_Y: 4, Pattern_Type: 1, outputsize: [1, 1]}}
- {id: tile_generator_color_4, type: "sbs://tile_generator_color.sbs/tile_generator_color", in: {Source: blend_6}, params: {Middle_Size: [0, 0], Nb_X: 4, Nb_Y: 4, Pattern_Type: 1, outputsize: [1, 1]}}
- {id: blend_7, type: blend, in: {source: tile_generator_color_2, destination: blend_1}, params: {maskrectangle: [0.5, 1, 0, 0.5]}}
- {id: blend_8, type: blend, in: {source: tile_generator_color_3, destination: blend_7}, params: {maskrectangle: [0.5, 1, 0.5, 1]}}
- {id: blend_9, type: blend, in: {source: tile_generator_color_4, destination: blend_8}, params: {maskrectangle: [0, 0.5, 0.5, 1]}}
- {id: output_1, type: output, usage: baseColor, identifier: diffuse, in: {inputNodeOutput: blend_9}, params: {label: Diffuse, group: Material}}
