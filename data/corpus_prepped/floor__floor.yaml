graph: Floor
params:
  Rotate_45_Degrees: {type: bool, default: true, widget: buttons, label: "Rotate 45 Degrees"}
base_params: {randomseed: 2}
nodes:
- {id: pbr_metal_reflectance_1, type: pbr_metal_reflectance, params: {outputsize: {relative_to_parent: [-4, -4]}}}
- {id: output_1, type: output, usage: baseColor, identifier: basecolor, in: {inputNodeOutput: pbr_metal_reflectance_1}, params: {label: "Base Color", group: Material}}
- {id: grunge_map_004_1, type: grunge_map_004}
- {id: uniform_1, type: uniform, params: {colorswitch: false, outputcolor: [1, 1, 1, 1], outputsize: {relative_to_parent: [-7, -7]}, format: {absolute: uint8}}}
- {id: output_4, type: output, usage: metallic, identifier: metallic, in: {inputNodeOutput: uniform_1}, params: {label: Metallic, group: Material}}
- {id: levels_1, type: levels, in: {input1: grunge_map_004_1}, params: {leveloutlow: [0.46052632, 0.46052632, 0.46052632, 0], levelouthigh: [0.6652047, 0.6652047, 0.6652047, 1], outputsize: [-1, -1], format: {absolute: uint8}}}
- {id: output_3, type: output, usage: roughness, identifier: roughness, in: {inputNodeOutput: levels_1}, params: {label: Roughness, group: Material}}
- {id: mesh_1_1, type: mesh_1, params: {Tiling: 1, Rotate_45_Degrees: "=get_bool('Rotate_45_Degrees')"}}
- {id: histogram_scan_1, type: histogram_scan, in: {Input_1: mesh_1_1}, params: {Position: 0.68, Contrast: 0.64}}
- {id: normal_1, type: normal, in: {input1: histogram_scan_1}, params: {intensity: 3, input2alpha: false, outputsize: [-4, -4]}}
- {id: output_2, type: output, usage: normal, identifier: normal, in: {inputNodeOutput: normal_1}, params: {label: Normal, group: Material}}
